// Output - the gnuplot script of the tracking-error figure.
#include "runtime/output/tracking_figure.h"

#include <algorithm>

#include <fmt/format.h>

#include "runtime/output/trajectory_csv.h"

namespace flightsim {

std::string tracking_error_script(const FigureLabels& labels, double duration, double transient, const CsvLayout& csv) {
  const double window = std::min(duration, transient);
  return fmt::format(
      "# flightsim simulate --dynamics forward: tracking errors e = q_ref - q over time.\n"
      "# Re-plot from this directory with: gnuplot tracking_error.gp\n"
      "set terminal pngcairo size 1280,1000 noenhanced font 'Sans,12'\nset output 'tracking_error.png'\n"
      "set datafile separator comma\nset grid\nset border lw 1.2\nset key outside right top vertical\n"
      // Nine distinct colours: gnuplot's default cycle has eight, so e9 would repeat e1's.
      "set linetype 1 lc rgb '#1f77b4'\nset linetype 2 lc rgb '#ff7f0e'\nset linetype 3 lc rgb '#2ca02c'\n"
      "set linetype 4 lc rgb '#d62728'\nset linetype 5 lc rgb '#9467bd'\nset linetype 6 lc rgb '#8c564b'\n"
      "set linetype 7 lc rgb '#e377c2'\nset linetype 8 lc rgb '#7f7f7f'\nset linetype 9 lc rgb '#17becf'\n"
      "set multiplot layout 2,1 title {0}\n"
      "set title 'e over the first {1:.6g} s (m for q1-q3, rad for q4-q{5})'\n"
      "set xlabel 'time t (s)'\nset ylabel 'e = q_ref - q'\nset xrange [0:{1:.17g}]\n"
      "plot for [i=1:{5}] 'trajectory.csv' skip 1 using 1:(column({2}+i-1)) with lines lw 1.6 title sprintf('e%d', i)\n"
      "set title 'abs(e) over the whole run, log scale (values below {3:.0e} drawn at it)'\n"
      "set xrange [0:{4:.17g}]\nset logscale y\nset format y '1e%T'\nset yrange [{3:.17g}:*]\n"
      "set ylabel 'abs(e)'\n"
      "plot for [i=1:{5}] 'trajectory.csv' skip 1 using 1:(abs(column({2}+i-1)) > {3:.17g} ? abs(column({2}+i-1)) : "
      "{3:.17g}) with lines lw 1.6 title sprintf('|e%d|', i)\n"
      "unset multiplot\n",
      gnuplot_quoted(fmt::format("Tracking errors - {} (parameters: {})", labels.motion, labels.params)), window,
      csv.error, kErrorPlotFloor, duration, csv.coordinates);
}

}  // namespace flightsim

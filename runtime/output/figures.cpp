// Output - gnuplot scripts for the figures and running them.
#include "runtime/output/figures.h"

#include <cstdlib>
#include <iterator>

#include <fmt/format.h>

#include "runtime/io/output_file.h"
#include "runtime/io/run_program.h"
#include "runtime/output/mechanism_view.h"
#include "runtime/output/tracking_figure.h"
#include "runtime/output/trajectory_csv.h"

namespace flightsim {
namespace {

constexpr std::size_t kMaxQuotedOutput = 800;  // characters of gnuplot's complaint shown on failure

std::string preamble(std::string_view name, std::string_view what, int width, int height) {
  return fmt::format(
      "# flightsim simulate: {1}.\n# Re-plot from this directory with: gnuplot {0}.gp\n"
      "set terminal pngcairo size {2},{3} noenhanced font 'Sans,12'\nset output '{0}.png'\n",
      name, what, width, height);
}

std::string title(std::string_view what, const FigureLabels& labels) {
  return gnuplot_quoted(fmt::format("{} - {} (parameters: {})", what, labels.motion, labels.params));
}

// One curve per column first_column .. first_column+count-1 of trajectory.csv against t.
std::string time_series(std::string_view ylabel, int first_column, int count, std::string_view curve_prefix) {
  return fmt::format(
      "set datafile separator comma\nset xlabel 'time t (s)'\nset ylabel {}\nset grid\n"
      "set key outside right top vertical\nset border lw 1.2\n"
      "plot for [i=1:{}] 'trajectory.csv' skip 1 using 1:(column({}+i-1)) with lines lw 1.6 title sprintf('{}%d', i)",
      gnuplot_quoted(ylabel), count, first_column, curve_prefix);
}

std::string mechanism_script(const FigureLabels& labels, std::span<const Sample> samples,
                             std::span<const std::size_t> instants, const ViewBox& box) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out, "{}", preamble("mechanism", "the mechanism at a few instants (cf. paper Fig. 7)", 1400, 1150));
  const double margin = 0.05;  // m, so that nothing touches the box
  fmt::format_to(
      out,
      "set multiplot layout 2,2 title {}\nset view equal xyz\nset view 62, 32, 1.25\nset xyplane at 0\n"
      "set xrange [{:.3f}:{:.3f}]\nset yrange [{:.3f}:{:.3f}]\nset zrange [{:.3f}:{:.3f}]\n"
      "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset zlabel 'z (m)' rotate parallel\n"
      "set xtics 0.5\nset ytics 0.5\nset ztics 0.5\nset key at screen 0.02, 0.95 left top font ',11' samplen 3\n",
      title("Base, legs, platform and rings", labels), box.x_min - margin, box.x_max + margin, box.y_min - margin,
      box.y_max + margin, std::min(0.0, box.z_min) - margin, box.z_max + margin);
  // Legs are "x y z dx dy dz" lines (mechanism_view.h); every other part is a polyline.
  constexpr std::array<const char*, kMechanismParts> kStyle{
      "using 1:2:3 with lines lw 2.5 lc rgb '#7f7f7f' title 'base'",
      "using 1:2:3:4:5:6 with vectors nohead lw 2 lc rgb '#1f77b4' title 'legs'",
      "using 1:2:3 with lines lw 2.5 lc rgb '#2ca02c' title 'platform'",
      "using 1:2:3 with lines lw 2 lc rgb '#d62728' title 'outer ring'",
      "using 1:2:3 with lines lw 2 lc rgb '#ff7f0e' title 'middle ring'",
      "using 1:2:3 with lines lw 2 lc rgb '#9467bd' title 'inner ring'"};
  for (std::size_t n = 0; n < instants.size(); ++n) {
    if (n == 1) fmt::format_to(out, "unset key\n");  // one legend, in the first view, is enough
    fmt::format_to(out, "set title 't = {:.6g} s'\nsplot", samples[instants[n]].t);
    for (std::size_t part = 0; part < kStyle.size(); ++part)
      fmt::format_to(out, "{} 'mechanism.dat' index {} {}", part == 0 ? "" : ", \\\n     ", n * kMechanismParts + part,
                     kStyle[part]);
    fmt::format_to(out, "\n");
  }
  fmt::format_to(out, "unset multiplot\n");
  return fmt::to_string(b);
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  write_file_atomically(path, [&text](std::ostream& out) { out << text; });
}

std::string excerpt(const std::string& output) {
  return output.size() <= kMaxQuotedOutput ? output : output.substr(0, kMaxQuotedOutput) + "...";
}

}  // namespace

std::string gnuplot_quoted(std::string_view text) {
  std::string q = "'";
  for (const char c : text) q += (c == '\'') ? std::string("''") : std::string(1, c);
  return q + "'";
}

FigureRun draw_figure(const std::filesystem::path& dir, const std::string& name, const std::string& gnuplot) {
  const std::filesystem::path png = dir / (name + ".png");
  std::error_code ignored;
  std::filesystem::remove(png, ignored);
  const ProgramResult run = run_program(gnuplot, {name + ".gp"}, dir.string());
  const bool drawn = run.started && run.exit_code == 0 && std::filesystem::exists(png);
  return {run.started, drawn, drawn ? std::string() : run.started ? excerpt(run.output) : run.output, run.exit_code};
}

std::string gnuplot_program() {
  const char* configured = std::getenv("FLIGHTSIM_GNUPLOT");
  return (configured != nullptr && *configured != '\0') ? std::string(configured) : std::string("gnuplot");
}

std::string leg_forces_script(const FigureLabels& labels, const CsvLayout& csv) {
  return preamble("leg_forces", "leg forces F1-F6 over time (cf. paper Fig. 8)", 1280, 720) +
         fmt::format("set title {}\n", title("Leg forces", labels)) +
         time_series("leg force F (N), > 0 pushes the platform away", csv.F, 6, "F") + "\n";
}

std::string ring_torques_script(const FigureLabels& labels, const CsvLayout& csv) {
  const int rings = csv.coordinates - 6;
  return preamble("ring_torques", fmt::format("ring torques M1-M{} over time (cf. paper Fig. 9)", rings), 1280, 720) +
         fmt::format("set title {}\n", title("Ring torques (M1 outermost ring first)", labels)) +
         time_series("ring torque M (N·m)", csv.M, rings, "M") + "\n";
}

std::string leg_lengths_script(const FigureLabels& labels, const std::optional<params::LegLimits>& limits,
                               const CsvLayout& csv) {
  std::string script = preamble("leg_lengths", "leg lengths L1-L6 over time, with the limits", 1280, 720) +
                       fmt::format("set title {}\n", title("Leg lengths", labels)) +
                       "set offsets 0, 0, graph 0.05, graph 0.05\n" + time_series("leg length L (m)", csv.L, 6, "L");
  if (limits)
    script += fmt::format(
        ", \\\n     {} with lines dt 2 lw 2 lc rgb 'black' title 'leg_min {} m', \\\n"
        "     {} with lines dt 4 lw 2 lc rgb 'black' title 'leg_max {} m'",
        limits->leg_min, limits->leg_min, limits->leg_max, limits->leg_max);
  return script + "\n";
}

FigureResult make_figures(const params::Params& params, const Run& run, const std::filesystem::path& dir,
                          const FigureLabels& labels, double tracking_window, const std::string& gnuplot,
                          std::ostream& err) {
  const std::span<const Sample> samples = run.samples;
  const std::vector<std::size_t> instants = mechanism_instants(samples.size());
  const MechanismData mechanism = mechanism_data(params, samples, instants);
  write_text(dir / "mechanism.dat", mechanism.text);
  const CsvLayout csv = CsvLayout::of(static_cast<int>(params.rings.size()));
  std::vector<std::pair<std::string, std::string>> scripts{{"leg_forces", leg_forces_script(labels, csv)}};
  if (!params.rings.empty()) scripts.emplace_back("ring_torques", ring_torques_script(labels, csv));
  scripts.emplace_back("leg_lengths", leg_lengths_script(labels, params.limits, csv));
  scripts.emplace_back("mechanism", mechanism_script(labels, samples, instants, mechanism.box));
  if (run.has_tracking())
    scripts.emplace_back("tracking_error", tracking_error_script(labels, samples.back().t, tracking_window, csv));
  std::vector<std::string> names;
  for (const auto& [name, text] : scripts) {
    write_text(dir / (name + ".gp"), text);
    names.push_back(name);
  }
  return draw_figures(dir, names, gnuplot, {"flightsim simulate", "trajectory.csv and report.md"}, err);
}

FigureResult draw_figures(const std::filesystem::path& dir, std::span<const std::string> names,
                          const std::string& gnuplot, const FigureCommand& command, std::ostream& err) {
  FigureResult result;
  for (const std::string& name : names) {
    const FigureRun drawing = draw_figure(dir, name, gnuplot);
    if (!drawing.started) {
      result.gnuplot_missing = true;
      err << fmt::format(
          "{}: figures skipped: {}.\n  {} are written; the "
          "gnuplot scripts are in {}.\n  Install gnuplot with `apt-get install gnuplot-nox`, or set "
          "FLIGHTSIM_GNUPLOT to the gnuplot executable.\n",
          command.name, drawing.message, command.kept, dir.string());
      return result;
    }
    if (!drawing.drawn) {
      result.failures.push_back(name + ".png");
      err << fmt::format("{}: gnuplot ('{}') failed on {}.gp (exit status {}):\n{}\n", command.name, gnuplot, name,
                         drawing.exit_code, drawing.message);
      continue;
    }
    result.written.push_back(name + ".png");
  }
  if (!result.failures.empty())
    err << fmt::format(
        "{}: some figures are missing; {} are written. A working "
        "gnuplot with the pngcairo terminal comes with `apt-get install gnuplot-nox`.\n",
        command.name, command.kept);
  return result;
}

}  // namespace flightsim

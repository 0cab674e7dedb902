// Output - the figures of a run, the one place that runs gnuplot, on scripts written next to trajectory.csv.
//
// DIR receives leg_forces.gp, ring_torques.gp, leg_lengths.gp, mechanism.gp and mechanism.dat, and for a
// run with tracking errors tracking_error.gp (tracking_figure.h); they are
// kept on purpose so that users can edit and re-plot (`cd DIR && gnuplot leg_forces.gp`). Each script
// reads trajectory.csv (or mechanism.dat) by relative path and writes the PNG of the same name.
// Missing or failing gnuplot is not an error of the run: the caller still has its CSV and report.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "params/params.h"
#include "runtime/motion/run.h"
#include "runtime/motion/sampling.h"
#include "runtime/output/trajectory_csv.h"

namespace flightsim {

/// What the figures' titles name.
struct FigureLabels {
  std::string motion;  ///< e.g. "paper scenario"
  std::string params;  ///< e.g. "built-in defaults" or the parameter file name
};

/// The gnuplot executable: $FLIGHTSIM_GNUPLOT when set and non-empty, else "gnuplot" (looked up on PATH).
std::string gnuplot_program();

/// Script texts (exposed for tests; each begins with a comment saying how to re-run it).
/// `csv`: the columns of the machine's trajectory.csv (CsvLayout::of its ring count).
std::string leg_forces_script(const FigureLabels& labels, const CsvLayout& csv);
/// Precondition: the machine has rings (make_figures draws no ring torques without them).
std::string ring_torques_script(const FigureLabels& labels, const CsvLayout& csv);
/// Draws leg_min and leg_max as dashed lines when `limits` is set.
std::string leg_lengths_script(const FigureLabels& labels, const std::optional<params::LegLimits>& limits,
                               const CsvLayout& csv);

/// Outcome of make_figures.
struct FigureResult {
  std::vector<std::string> written;   ///< PNG file names produced
  bool gnuplot_missing = false;       ///< the program could not be started at all
  std::vector<std::string> failures;  ///< one message per figure that gnuplot failed to draw
  bool ok() const { return !gnuplot_missing && failures.empty(); }
};

/// gnuplot single-quoted string: no escapes except '' for a quote, so any label is safe.
std::string gnuplot_quoted(std::string_view text);

/// One figure drawn: DIR/NAME.gp already written; a stale DIR/NAME.png is removed first, so that only
/// a PNG of this run counts as drawn.
struct FigureRun {
  bool started = false;  ///< gnuplot could be executed
  bool drawn = false;    ///< it exited 0 and wrote DIR/NAME.png
  std::string message;   ///< when not drawn: why it could not start, or the start of gnuplot's output
  int exit_code = -1;
};
FigureRun draw_figure(const std::filesystem::path& dir, const std::string& name, const std::string& gnuplot);

/// Who draws figures, for the messages of draw_figures.
struct FigureCommand {
  std::string_view name;  ///< e.g. "flightsim simulate"
  std::string_view kept;  ///< the outputs written whatever gnuplot does, e.g. "trajectory.csv and report.md"
};

/// draw_figure for each of `names` (their DIR/NAME.gp already written), stopping at the first one
/// gnuplot cannot even start for. Messages about a missing or failing gnuplot, with the install hint
/// `apt-get install gnuplot-nox`, go to `err`.
FigureResult draw_figures(const std::filesystem::path& dir, std::span<const std::string> names,
                          const std::string& gnuplot, const FigureCommand& command, std::ostream& err);

/// Writes the scripts and mechanism.dat into `dir` (which already holds trajectory.csv of `run`) and
/// runs `gnuplot` on each; a run with tracking errors adds tracking_error.png, whose top panel spans
/// the first `tracking_window` s. Messages about a missing or failing gnuplot, with the install hint
/// `apt-get install gnuplot-nox`, go to `err`. Throws params::InputError only when a script cannot be written.
FigureResult make_figures(const params::Params& params, const Run& run, const std::filesystem::path& dir,
                          const FigureLabels& labels, double tracking_window, const std::string& gnuplot,
                          std::ostream& err);

}  // namespace flightsim

// A progress bar for long runs on a terminal: one line on stderr, redrawn in place.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>

namespace flightsim::cli {

/// Draws "\r<stage> [#####.....]  45%" on `err` as work advances, at most once per percent.
class ProgressBar {
 public:
  explicit ProgressBar(std::ostream& err) : err_(err) {}
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  /// Ends the line of an unfinished bar.
  ~ProgressBar();

  void update(std::string_view stage, std::size_t done, std::size_t total);

 private:
  std::ostream& err_;
  std::string stage_;
  int percent_ = -1;
};

/// Whether `err` is the process's stderr and that is a terminal.
bool is_terminal(const std::ostream& err);

}  // namespace flightsim::cli

// The progress bar (see progress_bar.h).
#include "runtime/cli/progress_bar.h"

#include <iostream>

#include <fmt/format.h>
#include <unistd.h>

namespace flightsim::cli {
namespace {

constexpr int kBarWidth = 40;

}  // namespace

ProgressBar::~ProgressBar() {
  if (percent_ >= 0 && percent_ < 100) err_ << '\n';
}

void ProgressBar::update(std::string_view stage, std::size_t done, std::size_t total) {
  const int percent = total == 0 ? 100 : static_cast<int>(100 * done / total);
  if (stage == stage_ && percent == percent_) return;
  if (stage != stage_ && percent_ >= 0 && percent_ < 100) err_ << '\n';
  stage_ = stage;
  percent_ = percent;
  const int filled = percent * kBarWidth / 100;
  err_ << fmt::format("\r{:<22} [{}{}] {:3d}%", stage, std::string(filled, '#'), std::string(kBarWidth - filled, '.'),
                      percent);
  if (percent == 100) err_ << '\n';
  err_.flush();
}

bool is_terminal(const std::ostream& err) { return &err == &std::cerr && isatty(STDERR_FILENO) == 1; }

}  // namespace flightsim::cli

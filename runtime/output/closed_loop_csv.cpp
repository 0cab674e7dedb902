// Simulation - writing a closed-loop run as trajectory.csv with the error columns appended.
#include "runtime/output/closed_loop_csv.h"

#include "runtime/io/output_file.h"
#include "runtime/output/trajectory_csv.h"

namespace flightsim {
namespace {

static_assert(kClosedLoopCsvColumns == kCsvColumns + 9 && kCsvColumnError == kCsvColumns + 1);

std::string error_columns() {
  std::string header;
  for (int i = 1; i <= 9; ++i) header += ",e" + std::to_string(i);
  return header;
}

}  // namespace

std::string closed_loop_csv_header() { return trajectory_csv_header() + error_columns(); }

void write_closed_loop_csv(std::ostream& out, std::span<const Sample> samples, std::span<const ref::Vec9> errors) {
  write_trajectory_csv_with(out, samples, error_columns(), errors);
}

void write_closed_loop_csv_file(const std::filesystem::path& path, std::span<const Sample> samples,
                                std::span<const ref::Vec9> errors) {
  write_file_atomically(path, [samples, errors](std::ostream& out) { write_closed_loop_csv(out, samples, errors); });
}

}  // namespace flightsim

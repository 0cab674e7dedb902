// Simulation - writing a closed-loop run as trajectory.csv with the error columns appended.
#include "runtime/simulation/closed_loop_csv.h"

#include <array>
#include <charconv>

#include "runtime/simulation/output_file.h"
#include "runtime/simulation/trajectory_csv.h"

namespace flightsim {
namespace {

static_assert(kClosedLoopCsvColumns == kCsvColumns + 9 && kCsvColumnError == kCsvColumns + 1);

constexpr std::size_t kFlushBytes = std::size_t{1} << 20;  // write in ~1 MB chunks
// The longest shortest-round-trip double ("-2.2250738585072014e-308") has 24 characters, plus a separator.
constexpr std::size_t kMaxNumberChars = 25;
constexpr std::size_t kMaxRowChars = kClosedLoopCsvColumns * kMaxNumberChars + 1;

char* put(char* out, double value) {
  *out++ = ',';
  return std::to_chars(out, out + kMaxNumberChars, value).ptr;
}

template <int N>
char* put(char* out, const Eigen::Matrix<double, N, 1>& values) {
  for (int i = 0; i < N; ++i) out = put(out, values[i]);
  return out;
}

// One CSV line into `row` (kMaxRowChars); returns one past its '\n'. Column order as trajectory_csv.h.
char* format_row(char* row, const Sample& s, const ref::Vec9& error) {
  char* out = std::to_chars(row, row + kMaxNumberChars, s.t).ptr;
  out = put(out, s.q);
  out = put(out, s.qd);
  out = put(out, s.qdd);
  out = put(out, s.L);
  out = put(out, s.Ld);
  out = put(out, s.F);
  out = put(out, s.M);
  out = put(out, error);
  *out++ = '\n';
  return out;
}

}  // namespace

std::string closed_loop_csv_header() {
  std::string header = trajectory_csv_header();
  for (int i = 1; i <= 9; ++i) header += ",e" + std::to_string(i);
  return header;
}

void write_closed_loop_csv(std::ostream& out, std::span<const Sample> samples, std::span<const ref::Vec9> errors) {
  std::string buffer = closed_loop_csv_header() + "\n";
  buffer.reserve(kFlushBytes + kMaxRowChars);
  std::array<char, kMaxRowChars> row{};
  for (std::size_t k = 0; k < samples.size(); ++k) {
    buffer.append(row.data(), format_row(row.data(), samples[k], errors[k]));
    if (buffer.size() >= kFlushBytes) {
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      buffer.clear();
    }
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
}

void write_closed_loop_csv_file(const std::filesystem::path& path, std::span<const Sample> samples,
                                std::span<const ref::Vec9> errors) {
  write_file_atomically(path, [samples, errors](std::ostream& out) { write_closed_loop_csv(out, samples, errors); });
}

}  // namespace flightsim

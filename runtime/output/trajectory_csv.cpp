// Output - writing a run as trajectory.csv.
#include "runtime/output/trajectory_csv.h"

#include <array>
#include <charconv>

#include <fmt/format.h>

#include "runtime/io/output_file.h"

namespace flightsim {
namespace {

constexpr std::size_t kFlushBytes = std::size_t{1} << 20;  // write in ~1 MB chunks
// Longest shortest-round-trip double ("-2.2250738585072014e-308") is 24 characters, plus a separator.
constexpr std::size_t kMaxNumberChars = 25;
constexpr std::size_t kMaxRowChars = kTrackingCsvColumns * kMaxNumberChars + 1;

void append_group(std::string& header, const char* name, int count) {
  for (int i = 1; i <= count; ++i) header += fmt::format(",{}{}", name, i);
}

// std::to_chars without a precision is the shortest round-trip form, like fmt's {} but about
// ten times faster than formatting through an iterator, which dominated the writer's time.
char* put(char* out, double value) {
  *out++ = ',';
  return std::to_chars(out, out + kMaxNumberChars, value).ptr;
}

template <typename Vector>
char* put(char* out, const Eigen::MatrixBase<Vector>& values) {
  for (Eigen::Index i = 0; i < values.size(); ++i) out = put(out, values[i]);
  return out;
}

// One CSV line into `row` (kMaxRowChars), the tracking error `extra` (may be null) after the sample's
// columns; returns one past its '\n'.
char* format_row(char* row, const Sample& s, const params::VecQ* extra) {
  char* out = std::to_chars(row, row + kMaxNumberChars, s.t).ptr;
  out = put(out, s.q);
  out = put(out, s.qd);
  out = put(out, s.qdd);
  out = put(out, s.L);
  out = put(out, s.Ld);
  out = put(out, s.F);
  out = put(out, s.M);
  if (extra != nullptr) out = put(out, *extra);
  *out++ = '\n';
  return out;
}

}  // namespace

std::string trajectory_csv_header(CsvColumns columns, int rings) {
  const int coordinates = 6 + rings;
  std::string header = "t";
  append_group(header, "q", coordinates);
  append_group(header, "qd", coordinates);
  append_group(header, "qdd", coordinates);
  append_group(header, "L", 6);
  append_group(header, "Ld", 6);
  append_group(header, "F", 6);
  append_group(header, "M", rings);
  if (columns == CsvColumns::WithTrackingErrors) append_group(header, "e", coordinates);
  return header;
}

void write_trajectory_csv(std::ostream& out, std::span<const Sample> samples,
                          std::span<const params::VecQ> tracking_errors, const ProgressFunction& progress) {
  const bool tracked = !tracking_errors.empty();
  const int rings = samples.empty() ? 0 : static_cast<int>(samples.front().M.size());
  std::string buffer =
      trajectory_csv_header(tracked ? CsvColumns::WithTrackingErrors : CsvColumns::Trajectory, rings) + "\n";
  buffer.reserve(kFlushBytes + kMaxRowChars);
  std::array<char, kMaxRowChars> row{};
  for (std::size_t k = 0; k < samples.size(); ++k) {
    buffer.append(row.data(), format_row(row.data(), samples[k], tracked ? &tracking_errors[k] : nullptr));
    if (buffer.size() >= kFlushBytes) {
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      buffer.clear();
      if (progress) progress(k, samples.size());
    }
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
}

void write_trajectory_csv_file(const std::filesystem::path& path, const Run& run, const ProgressFunction& progress) {
  write_file_atomically(path, [&run, &progress](std::ostream& out) {
    write_trajectory_csv(out, run.samples, run.tracking_errors, progress);
  });
}

}  // namespace flightsim

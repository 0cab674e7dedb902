// Simulation - writing samples as trajectory.csv.
#include "runtime/simulation/trajectory_csv.h"

#include <iterator>

#include <fmt/format.h>

#include "runtime/simulation/output_file.h"

namespace flightsim {
namespace {

constexpr std::size_t kFlushBytes = std::size_t{1} << 20;  // write in ~1 MB chunks

void append_group(std::string& header, const char* name, int count) {
  for (int i = 1; i <= count; ++i) header += fmt::format(",{}{}", name, i);
}

template <int N>
void append_values(fmt::memory_buffer& buffer, const Eigen::Matrix<double, N, 1>& values) {
  for (int i = 0; i < N; ++i) fmt::format_to(std::back_inserter(buffer), ",{}", values[i]);
}

}  // namespace

std::string trajectory_csv_header() {
  std::string header = "t";
  append_group(header, "q", 9);
  append_group(header, "qd", 9);
  append_group(header, "qdd", 9);
  append_group(header, "L", 6);
  append_group(header, "Ld", 6);
  append_group(header, "F", 6);
  append_group(header, "M", 3);
  return header;
}

void write_trajectory_csv(std::ostream& out, std::span<const Sample> samples) {
  fmt::memory_buffer buffer;
  fmt::format_to(std::back_inserter(buffer), "{}\n", trajectory_csv_header());
  for (const Sample& s : samples) {
    fmt::format_to(std::back_inserter(buffer), "{}", s.t);
    append_values(buffer, s.q);
    append_values(buffer, s.qd);
    append_values(buffer, s.qdd);
    append_values(buffer, s.L);
    append_values(buffer, s.Ld);
    append_values(buffer, s.F);
    append_values(buffer, s.M);
    buffer.push_back('\n');
    if (buffer.size() >= kFlushBytes) {
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      buffer.clear();
    }
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
}

void write_trajectory_csv_file(const std::filesystem::path& path, std::span<const Sample> samples) {
  write_file_atomically(path, [samples](std::ostream& out) { write_trajectory_csv(out, samples); });
}

}  // namespace flightsim

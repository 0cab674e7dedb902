// IO - atomic output files and the output directory.
#include "runtime/io/output_file.h"

#include <fstream>
#include <system_error>

#include <fmt/format.h>
#include <fmt/std.h>
#include <unistd.h>

#include "params/params.h"

namespace flightsim {

void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  // Same directory as the target, so the rename cannot cross file systems; the pid keeps two runs
  // writing into one directory from clobbering each other's temporary file.
  std::filesystem::path temp = path;
  temp += fmt::format(".tmp-{}", ::getpid());
  auto remove_temp = [&temp] {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
  };
  try {
    std::ofstream file(temp, std::ios::binary | std::ios::trunc);
    if (!file) throw params::InputError(fmt::format("--out: cannot create {}", temp));
    write(file);
    file.flush();
    if (!file) throw params::InputError(fmt::format("--out: error while writing {} (disk full?)", temp));
    file.close();
    if (!file) throw params::InputError(fmt::format("--out: error while closing {}", temp));
    std::error_code error;
    std::filesystem::rename(temp, path, error);
    if (error) throw params::InputError(fmt::format("--out: cannot rename {} to {}: {}", temp, path, error.message()));
  } catch (...) {
    remove_temp();
    throw;
  }
}

void ensure_output_directory(const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw params::InputError(fmt::format("--out: cannot create directory {}: {}", dir, error.message()));
  if (!std::filesystem::is_directory(dir, error))
    throw params::InputError(fmt::format("--out: {} exists and is not a directory", dir));
}

}  // namespace flightsim

#include "generator/templates_location.h"

#include <filesystem>
#include <system_error>

namespace flightsim::generator {

std::string default_templates_dir() {
  namespace fs = std::filesystem;
  // Linux names the running binary in /proc/self/exe, whatever path or symlink started it.
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  const fs::path bin = error ? fs::current_path() : executable.parent_path();
  return (bin / ".." / "share" / "flightsim" / "templates").lexically_normal().string();
}

}  // namespace flightsim::generator

// flightsim::codegen - file output and the up-to-date check.
#include "generator/codegen/output.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "generator/codegen/error.h"

namespace flightsim::codegen {
namespace {

namespace fs = std::filesystem;

bool read_file(const fs::path& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return true;
}

std::string first_difference(const std::string& expected, const std::string& actual) {
  std::istringstream e(expected), a(actual);
  std::string le, la;
  for (int line = 1;; ++line) {
    const bool has_e = static_cast<bool>(std::getline(e, le));
    const bool has_a = static_cast<bool>(std::getline(a, la));
    if (!has_e && !has_a) return "files differ only in line endings";
    if (!has_e || !has_a || le != la) {
      return fmt::format("first difference at line {}:\n    committed: {}\n    generated: {}", line,
                         has_a ? la : "<end of file>", has_e ? le : "<end of file>");
    }
  }
}

/// Generated *.hpp files that exist in the folders of `files` but are not among them.
std::vector<std::string> extra_files(const fs::path& root, const std::vector<GeneratedFile>& files) {
  std::set<std::string> produced, folders;
  for (const GeneratedFile& f : files) {
    produced.insert(f.relative_path);
    folders.insert(fs::path(f.relative_path).parent_path().generic_string());
  }
  std::vector<std::string> extra;
  for (const std::string& folder : folders) {
    const fs::path dir = root / folder;
    if (!fs::is_directory(dir)) continue;
    std::set<std::string> sorted;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() != ".hpp") continue;
      const std::string rel = fs::relative(entry.path(), root).generic_string();
      if (!produced.contains(rel)) sorted.insert(rel);
    }
    extra.insert(extra.end(), sorted.begin(), sorted.end());
  }
  return extra;
}

}  // namespace

Templates load_templates(const std::string& directory) {
  const auto load = [&directory](const char* name) {
    std::string text;
    if (!read_file(fs::path(directory) / name, text))
      throw Error(fmt::format("cannot read template {} in {}", name, directory));
    return text;
  };
  return {load(kHeaderTemplate), load(kFunctionTemplate),     load(kStructTemplate),
          load(kSinCosTemplate), load(kSinCosScalarTemplate), load(kSinCosLanesTemplate)};
}

void write_if_changed(const std::string& directory, const std::vector<GeneratedFile>& files) {
  for (const GeneratedFile& f : files) {
    const fs::path target = fs::path(directory) / f.relative_path;
    std::string existing;
    if (read_file(target, existing) && existing == f.text) continue;
    fs::create_directories(target.parent_path());
    const fs::path temporary = target.string() + ".tmp";
    {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      out << f.text;
      if (!out) throw Error(fmt::format("cannot write {}", temporary.string()));
    }
    fs::rename(temporary, target);
  }
}

std::string check_up_to_date(const std::string& directory, const std::vector<GeneratedFile>& files) {
  std::string report;
  for (const GeneratedFile& f : files) {
    std::string committed;
    if (!read_file(fs::path(directory) / f.relative_path, committed)) {
      report += fmt::format("missing: {}\n", f.relative_path);
    } else if (committed != f.text) {
      report += fmt::format("stale: {}: {}\n", f.relative_path, first_difference(f.text, committed));
    }
  }
  for (const std::string& extra : extra_files(directory, files)) report += fmt::format("extra: {}\n", extra);
  return report;
}

void remove_stale(const std::string& directory, const std::vector<GeneratedFile>& files) {
  for (const std::string& extra : extra_files(directory, files)) fs::remove(fs::path(directory) / extra);
}

}  // namespace flightsim::codegen

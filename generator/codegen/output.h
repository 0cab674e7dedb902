// flightsim::codegen - reading templates, writing generated files, and checking committed copies.
#pragma once

#include <string>
#include <vector>

#include "generator/codegen/emit.h"

namespace flightsim::codegen {

/// Reads the kTemplateFiles from `directory`; Error if one is missing.
Templates load_templates(const std::string& directory);

/// Writes each file under `directory` (creating folders), touching only files whose bytes change,
/// so a build does not recompile dependants needlessly. Each write goes to a temporary file that is
/// then renamed over the target, so a reader never sees a half-written header.
void write_if_changed(const std::string& directory, const std::vector<GeneratedFile>& files);

/// Compares `files` with the copies under `directory`. Returns "" when every file exists with
/// identical bytes and no extra *.hpp sits in the folders they occupy; otherwise a readable report
/// naming missing, extra and differing files, with the first differing line of each.
std::string check_up_to_date(const std::string& directory, const std::vector<GeneratedFile>& files);

/// Deletes *.hpp files in the folders of `files` that are not among them (used by update-generated).
void remove_stale(const std::string& directory, const std::vector<GeneratedFile>& files);

}  // namespace flightsim::codegen

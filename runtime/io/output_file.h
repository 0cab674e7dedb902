// IO - writing an output file all at once or not at all (temp file in the same directory + rename).
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

namespace flightsim {

/// Writes `path` by calling `write` on a temporary file next to it and renaming that over `path`
/// when the stream is still good, so readers never see a half-written file. On any failure the
/// temporary file is removed; an I/O failure throws params::InputError naming --out, the path and the
/// reason; an exception from `write` propagates unchanged.
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

/// Creates `dir` (and parents) when missing. Throws params::InputError naming --out when it cannot be
/// created or exists but is not a directory.
void ensure_output_directory(const std::filesystem::path& dir);

}  // namespace flightsim

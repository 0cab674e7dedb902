// Simulation - trajectory.csv of a closed-loop run: INTERFACE.md's columns, then the tracking errors.
#pragma once

#include <filesystem>
#include <ostream>
#include <span>
#include <string>

#include "runtime/motion/sampling.h"

namespace flightsim {

/// Columns per row: the 49 of trajectory_csv.h (t, q, qd, qdd, L, Ld, F, M), then e1..e9.
inline constexpr int kClosedLoopCsvColumns = 58;
/// 1-based column of e1, for scripts that read the CSV (gnuplot).
inline constexpr int kCsvColumnError = 50;

/// trajectory_csv_header() followed by ",e1,...,e9", without the newline.
std::string closed_loop_csv_header();

/// Writes the header and one line per sample: the sample's columns and then errors[k] = q_ref − q (m, rad).
/// Numbers are printed in the shortest form that round-trips. Precondition: errors.size() == samples.size().
void write_closed_loop_csv(std::ostream& out, std::span<const Sample> samples, std::span<const ref::Vec9> errors);

/// write_closed_loop_csv into `path` via write_file_atomically (never a half-written file).
void write_closed_loop_csv_file(const std::filesystem::path& path, std::span<const Sample> samples,
                                std::span<const ref::Vec9> errors);

}  // namespace flightsim

// Simulation - the trajectory.csv format of INTERFACE.md ("simulate"): header and rows of samples.
#pragma once

#include <filesystem>
#include <ostream>
#include <span>
#include <string>

#include "runtime/motion/sampling.h"

namespace flightsim {

/// Columns per row: t, q1..q9, qd1..qd9, qdd1..qdd9, L1..L6, Ld1..Ld6, F1..F6, M1..M3.
inline constexpr int kCsvColumns = 49;

/// The header line of INTERFACE.md, spelled out, without the newline.
std::string trajectory_csv_header();

/// 1-based column of the first entry of each group, for scripts that read the CSV (gnuplot).
inline constexpr int kCsvColumnQ = 2, kCsvColumnQd = 11, kCsvColumnQdd = 20, kCsvColumnL = 29, kCsvColumnLd = 35,
                     kCsvColumnF = 41, kCsvColumnM = 47;

/// Writes the header and one line per sample; numbers are printed in the shortest form that round-trips
/// (std::to_chars), so reading them back gives the same doubles.
/// `progress` (may be empty) is called now and then with (rows written, rows in total).
void write_trajectory_csv(std::ostream& out, std::span<const Sample> samples, const ProgressFunction& progress = {});

/// write_trajectory_csv with nine more columns per row: `extra_header` (",e1,...,e9") after the header
/// and extra[k] after row k. Precondition: extra.size() == samples.size().
void write_trajectory_csv_with(std::ostream& out, std::span<const Sample> samples, const std::string& extra_header,
                               std::span<const ref::Vec9> extra, const ProgressFunction& progress = {});

/// write_trajectory_csv into `path` via write_file_atomically (never a half-written file).
void write_trajectory_csv_file(const std::filesystem::path& path, std::span<const Sample> samples,
                               const ProgressFunction& progress = {});

}  // namespace flightsim

// Output - trajectory.csv, the one CSV writer: INTERFACE.md's columns ("simulate") for every run, then
// the tracking errors e1..e9 when the run has them (closed loop).
#pragma once

#include <filesystem>
#include <ostream>
#include <span>
#include <string>

#include "runtime/motion/run.h"
#include "runtime/motion/sampling.h"

namespace flightsim {

/// Columns per row: t, q1..q9, qd1..qd9, qdd1..qdd9, L1..L6, Ld1..Ld6, F1..F6, M1..M3.
inline constexpr int kCsvColumns = 49;
/// Columns per row of a run with tracking errors: the kCsvColumns, then e1..e9.
inline constexpr int kTrackingCsvColumns = kCsvColumns + 9;

/// 1-based column of the first entry of each group, for scripts that read the CSV (gnuplot).
inline constexpr int kCsvColumnQ = 2, kCsvColumnQd = 11, kCsvColumnQdd = 20, kCsvColumnL = 29, kCsvColumnLd = 35,
                     kCsvColumnF = 41, kCsvColumnM = 47, kCsvColumnError = 50;

/// Whether the tracking-error columns e1..e9 follow M3.
enum class CsvColumns { Trajectory, WithTrackingErrors };

/// The header line, spelled out, without the newline: INTERFACE.md's, then ",e1,...,e9" when asked for.
std::string trajectory_csv_header(CsvColumns columns = CsvColumns::Trajectory);

/// Writes the header and one line per sample, with the tracking-error columns when `tracking_errors` is
/// not empty (then tracking_errors.size() == samples.size(), e = q_ref − q in m and rad). Numbers are
/// printed in the shortest form that round-trips (std::to_chars), so reading them back gives the same
/// doubles. `progress` (may be empty) is called now and then with (rows written, rows in total).
void write_trajectory_csv(std::ostream& out, std::span<const Sample> samples,
                          std::span<const params::Vec9> tracking_errors = {}, const ProgressFunction& progress = {});

/// The run's samples and tracking errors through write_trajectory_csv into `path`, via
/// write_file_atomically (never a half-written file).
void write_trajectory_csv_file(const std::filesystem::path& path, const Run& run,
                               const ProgressFunction& progress = {});

}  // namespace flightsim

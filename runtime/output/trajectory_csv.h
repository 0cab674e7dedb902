// Output - trajectory.csv, the one CSV writer: INTERFACE.md's columns ("simulate") for every run, then
// the tracking errors e1..e(6+n) when the run has them (closed loop).
#pragma once

#include <filesystem>
#include <ostream>
#include <span>
#include <string>

#include "runtime/motion/run.h"
#include "runtime/motion/sampling.h"

namespace flightsim {

/// Where each group of a row starts (1-based columns, for scripts that read the CSV: gnuplot) for a
/// machine with n rings: t, q1..q(6+n), qd.., qdd.., L1..L6, Ld1..Ld6, F1..F6, M1..Mn, then e1..e(6+n)
/// in a run with tracking errors.
struct CsvLayout {
  int coordinates, q, qd, qdd, L, Ld, F, M, error;
  int columns;           ///< per row without tracking errors
  int tracking_columns;  ///< per row with them
  static constexpr CsvLayout of(int rings) {
    const int n = 6 + rings;
    return {n,
            2,
            2 + n,
            2 + 2 * n,
            2 + 3 * n,
            8 + 3 * n,
            14 + 3 * n,
            20 + 3 * n,
            20 + 3 * n + rings,
            19 + 3 * n + rings,
            19 + 4 * n + rings};
  }
};

/// The three-ring machine's (the default machine's) layout, as the named columns scripts and tests use.
inline constexpr CsvLayout kThreeRingCsv = CsvLayout::of(3);
inline constexpr int kCsvColumns = kThreeRingCsv.columns, kTrackingCsvColumns = kThreeRingCsv.tracking_columns;
inline constexpr int kCsvColumnQ = kThreeRingCsv.q, kCsvColumnQd = kThreeRingCsv.qd, kCsvColumnQdd = kThreeRingCsv.qdd,
                     kCsvColumnL = kThreeRingCsv.L, kCsvColumnLd = kThreeRingCsv.Ld, kCsvColumnF = kThreeRingCsv.F,
                     kCsvColumnM = kThreeRingCsv.M, kCsvColumnError = kThreeRingCsv.error;
static_assert(kCsvColumns == 49 && kCsvColumnM == 47 && kCsvColumnError == 50);  // INTERFACE.md's header

/// Whether the tracking-error columns e1..e(6+n) follow Mn.
enum class CsvColumns { Trajectory, WithTrackingErrors };

/// The header line for a machine with `rings` rings, spelled out, without the newline: INTERFACE.md's,
/// then ",e1,...,e(6+n)" when asked for.
std::string trajectory_csv_header(CsvColumns columns = CsvColumns::Trajectory, int rings = 3);

/// Writes the header (for the samples' ring count) and one line per sample, with the tracking-error columns when
/// `tracking_errors` is not empty (then tracking_errors.size() == samples.size(), e = q_ref − q in m and rad). Numbers
/// are printed in the shortest form that round-trips (std::to_chars), so reading them back gives the same doubles.
/// `progress` (may be empty) is called now and then with (rows written, rows in total).
void write_trajectory_csv(std::ostream& out, std::span<const Sample> samples,
                          std::span<const params::VecQ> tracking_errors = {}, const ProgressFunction& progress = {});

/// The run's samples and tracking errors through write_trajectory_csv into `path`, via
/// write_file_atomically (never a half-written file).
void write_trajectory_csv_file(const std::filesystem::path& path, const Run& run,
                               const ProgressFunction& progress = {});

}  // namespace flightsim

// SPDX-License-Identifier: MIT
// Probe time series (probes.csv): one row per sample time, one column per probe.
//
// File format (chosen so that column names are stable identifiers for scripts):
//
//   # units: s,Pa,m/s,m
//   time_s,p_A,u_B,w_C
//   0,0,0,0
//   0.001,98.1,0.0125,-3.2e-06
//
// * Line 1 is a comment holding the SI unit of every column, in column order.
// * Line 2 is the header: `time_s`, then the probe names exactly as given in the scene.
// * Data rows: plain decimal numbers in the shortest form that reads back to the same double;
//   a non-finite value is written as `nan`, `inf` or `-inf`.
// Read with pandas: pd.read_csv("probes.csv", comment="#"). Units: the first line.
// The whole file is rewritten atomically at each output, so a crash never leaves a torn line.
#pragma once

#include "core/types.hpp"

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace mpsfsi {

class ProbeTable {
 public:
  struct Column {
    std::string name;  ///< header name (no comma, quote, '#', whitespace or line break)
    std::string unit;  ///< SI unit, e.g. "Pa"
  };

  ProbeTable() = default;
  /// Columns after `time_s`, one per probe. Throws std::invalid_argument on a bad or duplicate name.
  explicit ProbeTable(std::vector<Column> probe_columns);

  /// Append one sample. values.size() must equal the number of probe columns, and time_s must not
  /// decrease (std::invalid_argument otherwise).
  void add_row(Real time_s, std::span<const Real> values);

  /// Drop every row with time > time_s (restart from a checkpoint at time_s).
  void drop_rows_after(Real time_s);

  [[nodiscard]] const std::vector<Column>& columns() const { return columns_; }
  [[nodiscard]] std::size_t row_count() const { return times_.size(); }
  [[nodiscard]] Real time(std::size_t row) const { return times_[row]; }
  /// Probe values of one row (columns().size() entries).
  [[nodiscard]] std::span<const Real> row(std::size_t r) const;

  /// The whole table as CSV text in the format above.
  [[nodiscard]] std::string to_csv() const;
  /// Rewrite `path` atomically with to_csv().
  void write_atomically(const std::filesystem::path& path) const;

  /// Read a file written by write_atomically() (to continue it after a restart). Throws
  /// std::runtime_error naming the file and line on any format error.
  [[nodiscard]] static ProbeTable read(const std::filesystem::path& path);

 private:
  std::vector<Column> columns_;
  std::vector<Real> times_;
  std::vector<Real> values_;  // row-major, columns_.size() per row
};

}  // namespace mpsfsi

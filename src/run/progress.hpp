// SPDX-License-Identifier: MIT
// Progress line for long runs: physical time, steps, wall time, ETA and solver statistics.
#pragma once

#include "core/types.hpp"

#include <chrono>
#include <cstdio>
#include <string>

namespace mpsfsi {

class ProgressLine {
 public:
  ProgressLine(Real end_time_s, bool enabled, std::FILE* stream = stderr);
  /// Print at most every `period` of wall time (and always when force is true).
  void update(Real time_s, std::int64_t step, const std::string& solver_info, bool force = false);
  /// End the line (newline after the last carriage-return update).
  void finish();
  [[nodiscard]] double wall_seconds() const;

 private:
  Real end_time_s_;
  bool enabled_;
  bool tty_;
  std::FILE* stream_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
  bool printed_ = false;
};

}  // namespace mpsfsi

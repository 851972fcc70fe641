// SPDX-License-Identifier: MIT
#include "run/progress.hpp"

#include <unistd.h>

namespace mpsfsi {

ProgressLine::ProgressLine(Real end_time_s, bool enabled, std::FILE* stream)
    : end_time_s_(end_time_s),
      enabled_(enabled),
      tty_(isatty(fileno(stream)) != 0),
      stream_(stream),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

double ProgressLine::wall_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressLine::update(Real time_s, std::int64_t step, const std::string& solver_info, bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  // A terminal gets a live line twice a second; a log file one line every 10 s.
  const double period = tty_ ? 0.5 : 10.0;
  if (!force && std::chrono::duration<double>(now - last_).count() < period) return;
  last_ = now;
  const double wall = wall_seconds();
  const double frac = end_time_s_ > 0 ? time_s / end_time_s_ : 1.0;
  const double eta = frac > 1e-9 ? wall * (1 - frac) / frac : 0.0;
  std::fprintf(stream_, "%st = %.6g / %.6g s (%5.1f %%)  step %lld  wall %.1f s  ETA %.0f s  %s%s",
               tty_ ? "\r" : "", time_s, end_time_s_, 100 * frac, static_cast<long long>(step), wall, eta,
               solver_info.c_str(), tty_ ? "\033[K" : "\n");
  std::fflush(stream_);
  printed_ = true;
}

void ProgressLine::finish() {
  if (enabled_ && printed_ && tty_) std::fputc('\n', stream_);
}

}  // namespace mpsfsi

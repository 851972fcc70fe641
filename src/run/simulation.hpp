// SPDX-License-Identifier: MIT
// The simulation driver: builds the particle container and the models a scene declares, runs the
// one time loop, and writes every output (VTK series, probes.csv, summary.json, checkpoints).
#pragma once

#include "scene/scene.hpp"

#include <filesystem>

namespace mpsfsi {

struct RunOptions {
  std::filesystem::path out_dir = "out";  ///< where every output goes (created when the run starts)
  int threads = 0;                        ///< OpenMP threads (0: OpenMP's default)
  bool progress = true;                   ///< progress line on stderr
};

/// Run a validated scene to its end time. Throws NumericalFailure (after writing the failing state
/// and summary.json with status "numerical_failure") when a health check fails, and
/// std::invalid_argument for scene content that only shows up when the particles are built (no
/// output is written then).
void run_scene(const Scene& scene, const RunOptions& options);

}  // namespace mpsfsi

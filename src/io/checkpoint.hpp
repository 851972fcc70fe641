// SPDX-License-Identifier: MIT
// HDF5 checkpoints: the complete particle state plus the scalars needed to continue a run
// bit-for-bit.
//
// File layout (format_version 1):
//   /                     attributes: format_version (int32), dimension (int32),
//                         particle_count (uint64), time_s (float64), step (int64), dt_s (float64)
//   /resolved_scene       scalar variable-length UTF-8 string dataset: the resolved scene text
//                         (a dataset, not an attribute, because HDF5 attributes are limited to 64 KiB)
//   /scalars              group; one float64 attribute per CheckpointState::scalars entry
//   /integers             group; one int64 attribute per CheckpointState::integers entry
//   /texts                group (optional: absent in checkpoints written before it); one scalar
//                         variable-length UTF-8 string dataset per CheckpointState::texts entry
//   /fields/NAME          one dataset per field with FieldInfo::checkpoint == true, shape
//                         [particle_count, components], its native scalar type (little-endian
//                         float64, int32 or uint8), Eigen's column-major component order;
//                         attributes unit and description (strings)
// The file is written atomically (see io/atomic_file.hpp).
#pragma once

#include "core/fields.hpp"
#include "core/particles.hpp"
#include "core/types.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mpsfsi {

inline constexpr int kCheckpointFormatVersion = 1;

/// Everything besides the particle fields that a restart needs.
struct CheckpointState {
  Real time_s = 0;                              ///< simulated time t [s]
  std::int64_t step = 0;                        ///< number of completed time steps
  Real dt_s = 0;                                ///< time step to use next [s]
  std::string resolved_scene;                   ///< resolved scene text, for provenance and restart checks
  std::map<std::string, Real> scalars;          ///< named real values (next output time, ...)
  std::map<std::string, std::int64_t> integers; ///< named integer values (output counter, next id, ...)
  std::map<std::string, std::string> texts;     ///< named texts of any length (the retry log, ...)
};

/// Description of one field dataset in a checkpoint file.
struct CheckpointFieldInfo {
  std::string name;
  std::string unit;
  std::string description;
  ScalarType scalar = ScalarType::Float64;
  int components = 1;
};

/// Header of a checkpoint file, read without touching any ParticleSystem.
struct CheckpointInfo {
  int format_version = 0;
  int dimension = 0;
  std::uint64_t particle_count = 0;
  CheckpointState state;
  std::vector<CheckpointFieldInfo> fields;  ///< in the file's (alphabetical) order
};

/// Write every checkpoint field of `particles` and `state` to `path` atomically. Throws
/// std::runtime_error naming the file on any HDF5 or file-system error.
template <int Dim>
void write_checkpoint(const std::filesystem::path& path, const ParticleSystem<Dim>& particles,
                      const CheckpointState& state);

/// Restore `particles` from `path`. `particles` must have the same fields registered as the
/// system that wrote the file (it may hold any number of particles): it is resized to the file's
/// particle count and every field with FieldInfo::checkpoint == true is restored bit-for-bit;
/// fields with checkpoint == false get their default value; fields in the file that are not
/// registered are ignored. Kind ranges are recomputed. Throws std::runtime_error naming the file
/// (and field) on a missing file, wrong dimension, missing field, or a field whose scalar type or
/// component count differs; all such checks happen before `particles` is modified.
template <int Dim>
CheckpointState read_checkpoint(const std::filesystem::path& path, ParticleSystem<Dim>& particles);

/// Read the header, state and field list of a checkpoint.
[[nodiscard]] CheckpointInfo inspect_checkpoint(const std::filesystem::path& path);

/// Checkpoint file names and retention: out_dir/checkpoints/checkpoint_NNNNNN.h5 (NNNNNN = step,
/// at least 6 digits); keeps the `keep` files with the largest steps.
class CheckpointRotation {
 public:
  /// Creates out_dir/checkpoints if missing. keep >= 1 (std::invalid_argument otherwise).
  CheckpointRotation(std::filesystem::path out_dir, int keep);

  [[nodiscard]] const std::filesystem::path& directory() const { return dir_; }
  [[nodiscard]] int keep() const { return keep_; }
  [[nodiscard]] std::filesystem::path path_for(std::int64_t step) const;

  /// Existing checkpoint files (checkpoint_<digits>.h5 only), ascending by step.
  [[nodiscard]] std::vector<std::filesystem::path> existing() const;
  /// The checkpoint with the largest step, if any.
  [[nodiscard]] std::optional<std::filesystem::path> latest() const;
  /// Delete the oldest (smallest-step) checkpoints beyond `keep`.
  void prune() const;

  /// write_checkpoint to path_for(state.step), then prune(). Returns the path written.
  template <int Dim>
  std::filesystem::path write(const ParticleSystem<Dim>& particles, const CheckpointState& state) const;

 private:
  std::filesystem::path dir_;
  int keep_;
};

/// Step number of a file named checkpoint_<digits>.h5, or nullopt.
[[nodiscard]] std::optional<std::int64_t> checkpoint_step_from_name(const std::filesystem::path& file);

}  // namespace mpsfsi

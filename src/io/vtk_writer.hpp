// SPDX-License-Identifier: MIT
// VTK output of the particle system: a ParaView time series.
//
// Layout under the output directory:
//   particles.pvd                  collection: one <DataSet timestep="t" file="vtk/particles_NNNNNN.vtu"/>
//                                  per output, rewritten atomically after every write
//   vtk/particles_NNNNNN.vtu       NNNNNN = output counter (0, 1, 2, ...), not the time step
//
// Each .vtu (VTK XML unstructured grid, appended raw binary, zlib-compressed, 64-bit headers):
// * points: particle positions in 3D (z = 0 in 2D), float64;
// * cells: one VTK_VERTEX per particle, so ParaView draws the particles as soon as it opens the file;
// * point data: every field with FieldInfo::output == true, array name = field name:
//     Real -> 1 component; Vec<2> -> 3 components (z = 0); Vec<3> -> 3; Mat<2> -> 3x3 tensor
//     (9 components, zero-padded); Mat<3> -> 9 components. Tensors are row-major, i.e.
//     component 3 r + c = M(r, c), with component names XX XY XZ YX ... ZZ;
//     int32 -> int array; uint8 and Kind -> unsigned char array;
//     other shapes -> their raw components;
// * field data: "TimeValue" (float64, s; ParaView's own time key), "step" (int64), and "units": a
//   string array with one entry "NAME=UNIT" per point-data array, in point-data order.
#pragma once

#include "core/particles.hpp"
#include "core/types.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mpsfsi {

/// One dataset of particles.pvd.
struct VtkSeriesEntry {
  Real time_s = 0;
  std::string file;  ///< relative to the output directory, e.g. "vtk/particles_000003.vtu"
};

/// Entries of a particles.pvd written by VtkSeriesWriter (timestep and file attributes, in order).
/// Throws std::runtime_error naming the file if it cannot be read or a DataSet is malformed.
[[nodiscard]] std::vector<VtkSeriesEntry> read_pvd_entries(const std::filesystem::path& pvd);

/// Write one .vtu file of `particles`, in the format of the series files below, atomically.
template <int Dim>
void write_vtu_file(const std::filesystem::path& path, const ParticleSystem<Dim>& particles, Real time_s,
                    std::int64_t step);

template <int Dim>
class VtkSeriesWriter {
 public:
  using Entry = VtkSeriesEntry;

  /// Start a new series in out_dir (created, with out_dir/vtk/, if missing). An existing
  /// particles.pvd there is replaced at the first write().
  explicit VtkSeriesWriter(std::filesystem::path out_dir);

  /// Continue the series in out_dir after a restart at time up_to_time_s: reads particles.pvd,
  /// keeps the entries with timestep <= up_to_time_s, and numbers the next file after the last kept
  /// one. A missing particles.pvd starts a new series. Throws std::runtime_error on a malformed pvd.
  [[nodiscard]] static VtkSeriesWriter resume(std::filesystem::path out_dir, Real up_to_time_s);

  /// Write vtk/particles_NNNNNN.vtu and rewrite particles.pvd (both atomically).
  void write(const ParticleSystem<Dim>& particles, Real time_s, std::int64_t step);

  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }
  [[nodiscard]] std::filesystem::path pvd_path() const { return out_dir_ / "particles.pvd"; }
  [[nodiscard]] const std::filesystem::path& output_directory() const { return out_dir_; }
  /// Counter of the next file to be written.
  [[nodiscard]] std::int64_t next_index() const { return next_index_; }

 private:
  void write_pvd() const;

  std::filesystem::path out_dir_;
  std::vector<Entry> entries_;
  std::int64_t next_index_ = 0;
};

extern template class VtkSeriesWriter<2>;
extern template class VtkSeriesWriter<3>;

}  // namespace mpsfsi

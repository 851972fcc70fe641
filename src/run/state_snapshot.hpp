// SPDX-License-Identifier: MIT
// A byte copy of every particle field, taken before each step, so that a run that fails a health
// check can write the state of its last good step (docs/reliability.md, "Blow-up detection").
// Copying the fields costs one memcpy of the particle data per step (measured in
// docs/reliability.md); the models' history outside the fields travels in a CheckpointState.
#pragma once

#include "core/fields.hpp"

#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace mpsfsi {

class FieldSnapshot {
 public:
  /// Copy every field of `fields` (the buffers are reused from one call to the next).
  void take(const FieldRegistry& fields) {
    buffers_.resize(fields.field_count());
    for (std::size_t k = 0; k < fields.field_count(); ++k) {
      const FieldBase& f = fields.base(k);
      const std::size_t bytes = byte_size(f);
      buffers_[k].resize(bytes);
      if (bytes > 0) std::memcpy(buffers_[k].data(), f.raw(), bytes);
    }
    particles_ = fields.size();
    taken_ = true;
  }

  /// Copy the snapshot back into `fields`: the same fields, the same particle count.
  void restore(FieldRegistry& fields) const {
    if (!taken_ || fields.field_count() != buffers_.size() || fields.size() != particles_)
      throw std::logic_error("FieldSnapshot::restore: the fields or the particle count changed since the snapshot");
    for (std::size_t k = 0; k < fields.field_count(); ++k) {
      FieldBase& f = fields.base(k);
      if (byte_size(f) != buffers_[k].size()) throw std::logic_error("FieldSnapshot::restore: a field changed its size");
      if (!buffers_[k].empty()) std::memcpy(f.raw(), buffers_[k].data(), buffers_[k].size());
    }
  }

  [[nodiscard]] bool taken() const { return taken_; }

 private:
  static std::size_t byte_size(const FieldBase& f) {
    std::size_t scalar = 8;
    switch (f.scalar_type()) {
      case ScalarType::Float64: scalar = 8; break;
      case ScalarType::Int32: scalar = 4; break;
      case ScalarType::UInt8: scalar = 1; break;
    }
    return f.size() * static_cast<std::size_t>(f.components()) * scalar;
  }

  std::vector<std::vector<std::byte>> buffers_;
  std::size_t particles_ = 0;
  bool taken_ = false;
};

}  // namespace mpsfsi

// SPDX-License-Identifier: MIT
// Typed, self-describing particle fields stored as structure of arrays.
//
// Every field knows its name, SI unit, and whether it goes to VTK output and to checkpoints.
// Models register the fields they need once and keep the returned FieldHandle; loops use the
// handle (an index), never a string.
#pragma once

#include "core/types.hpp"

#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace mpsfsi {

/// Scalar type of the stored components, for writers that need to know it.
enum class ScalarType : std::uint8_t { Float64, Int32, UInt8 };

/// How a field type maps onto flat scalar components (row of `components` scalars per particle).
template <class T>
struct FieldTraits;

template <>
struct FieldTraits<Real> {
  static constexpr int components = 1;
  static constexpr ScalarType scalar = ScalarType::Float64;
};
template <>
struct FieldTraits<std::int32_t> {
  static constexpr int components = 1;
  static constexpr ScalarType scalar = ScalarType::Int32;
};
template <>
struct FieldTraits<std::uint8_t> {
  static constexpr int components = 1;
  static constexpr ScalarType scalar = ScalarType::UInt8;
};
template <>
struct FieldTraits<Kind> {
  static constexpr int components = 1;
  static constexpr ScalarType scalar = ScalarType::UInt8;
};
template <int Rows, int Cols>
struct FieldTraits<Eigen::Matrix<Real, Rows, Cols>> {
  // Eigen fixed-size matrices are stored column-major without padding.
  static constexpr int components = Rows * Cols;
  static constexpr ScalarType scalar = ScalarType::Float64;
};

/// Metadata of a field.
struct FieldInfo {
  std::string name;         ///< identifier, also the VTK array / HDF5 dataset name
  std::string unit;         ///< SI unit, e.g. "m/s", "Pa", "1" for dimensionless
  bool output = true;       ///< written to VTK
  bool checkpoint = true;   ///< written to and restored from HDF5 checkpoints
  std::string description;  ///< one line for docs and file attributes
};

/// Type-erased field storage. Writers use the raw view; physics uses the typed Field<T>.
class FieldBase {
 public:
  explicit FieldBase(FieldInfo info) : info_(std::move(info)) {}
  virtual ~FieldBase() = default;
  FieldBase(const FieldBase&) = delete;
  FieldBase& operator=(const FieldBase&) = delete;

  [[nodiscard]] const FieldInfo& info() const { return info_; }
  [[nodiscard]] virtual int components() const = 0;
  [[nodiscard]] virtual ScalarType scalar_type() const = 0;
  [[nodiscard]] virtual std::size_t size() const = 0;
  /// Pointer to size()*components() scalars of scalar_type().
  [[nodiscard]] virtual const void* raw() const = 0;
  [[nodiscard]] virtual void* raw() = 0;
  virtual void resize(std::size_t n) = 0;
  /// new[i] = old[perm[i]] for i in [0, perm.size()); perm must be a permutation.
  virtual void permute(std::span<const Index> perm) = 0;
  /// Append one default-valued entry and return its index.
  virtual void append_default(std::size_t count) = 0;

 private:
  FieldInfo info_;
};

template <class T>
class Field final : public FieldBase {
 public:
  using value_type = T;
  Field(FieldInfo info, T default_value) : FieldBase(std::move(info)), default_(default_value) {}

  [[nodiscard]] int components() const override { return FieldTraits<T>::components; }
  [[nodiscard]] ScalarType scalar_type() const override { return FieldTraits<T>::scalar; }
  [[nodiscard]] std::size_t size() const override { return values_.size(); }
  [[nodiscard]] const void* raw() const override { return values_.data(); }
  [[nodiscard]] void* raw() override { return values_.data(); }
  void resize(std::size_t n) override { values_.resize(n, default_); }
  void append_default(std::size_t count) override { values_.resize(values_.size() + count, default_); }
  void permute(std::span<const Index> perm) override {
    std::vector<T> next(perm.size());
    for (std::size_t i = 0; i < perm.size(); ++i) next[i] = values_[perm[i]];
    values_ = std::move(next);
  }

  [[nodiscard]] std::span<T> span() { return values_; }
  [[nodiscard]] std::span<const T> span() const { return values_; }
  [[nodiscard]] std::vector<T>& values() { return values_; }
  [[nodiscard]] const std::vector<T>& values() const { return values_; }
  [[nodiscard]] const T& default_value() const { return default_; }

 private:
  std::vector<T> values_;
  T default_;
};

/// Typed handle to a registered field: an index into the registry, resolved once.
template <class T>
struct FieldHandle {
  std::size_t index = static_cast<std::size_t>(-1);
  [[nodiscard]] bool valid() const { return index != static_cast<std::size_t>(-1); }
};

/// Owns all fields; every field always has the same length.
class FieldRegistry {
 public:
  template <class T>
  FieldHandle<T> add(FieldInfo info, T default_value = T{}) {
    if (find(info.name) >= 0) throw std::logic_error("field '" + info.name + "' registered twice");
    auto f = std::make_unique<Field<T>>(std::move(info), default_value);
    f->resize(size_);
    fields_.push_back(std::move(f));
    return FieldHandle<T>{fields_.size() - 1};
  }

  /// Look a field up by name (setup time only). Throws if absent or of another type.
  template <class T>
  [[nodiscard]] FieldHandle<T> handle(const std::string& name) const {
    const int i = find(name);
    if (i < 0) throw std::out_of_range("no field named '" + name + "'");
    if (dynamic_cast<const Field<T>*>(fields_[static_cast<std::size_t>(i)].get()) == nullptr)
      throw std::logic_error("field '" + name + "' has another type");
    return FieldHandle<T>{static_cast<std::size_t>(i)};
  }

  [[nodiscard]] int find(const std::string& name) const {
    for (std::size_t i = 0; i < fields_.size(); ++i)
      if (fields_[i]->info().name == name) return static_cast<int>(i);
    return -1;
  }

  template <class T>
  [[nodiscard]] Field<T>& field(FieldHandle<T> h) {
    return static_cast<Field<T>&>(*fields_[h.index]);
  }
  template <class T>
  [[nodiscard]] const Field<T>& field(FieldHandle<T> h) const {
    return static_cast<const Field<T>&>(*fields_[h.index]);
  }
  template <class T>
  [[nodiscard]] std::span<T> operator[](FieldHandle<T> h) {
    return field(h).span();
  }
  template <class T>
  [[nodiscard]] std::span<const T> operator[](FieldHandle<T> h) const {
    return field(h).span();
  }

  [[nodiscard]] std::size_t field_count() const { return fields_.size(); }
  [[nodiscard]] FieldBase& base(std::size_t i) { return *fields_[i]; }
  [[nodiscard]] const FieldBase& base(std::size_t i) const { return *fields_[i]; }

  [[nodiscard]] std::size_t size() const { return size_; }
  void resize(std::size_t n) {
    for (auto& f : fields_) f->resize(n);
    size_ = n;
  }
  void append_default(std::size_t count) {
    for (auto& f : fields_) f->append_default(count);
    size_ += count;
  }
  void permute(std::span<const Index> perm) {
    if (perm.size() != size_) throw std::logic_error("permutation length differs from particle count");
    for (auto& f : fields_) f->permute(perm);
  }

 private:
  std::vector<std::unique_ptr<FieldBase>> fields_;
  std::size_t size_ = 0;
};

}  // namespace mpsfsi

// SPDX-License-Identifier: MIT
#include "io/checkpoint.hpp"

#include "io/atomic_file.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

namespace mpsfsi {

namespace {

using H5::PredType;

struct H5TypePair {
  const PredType& memory;
  const PredType& file;
};

H5TypePair h5_types(ScalarType s) {
  switch (s) {
    case ScalarType::Float64: return {PredType::NATIVE_DOUBLE, PredType::IEEE_F64LE};
    case ScalarType::Int32: return {PredType::NATIVE_INT32, PredType::STD_I32LE};
    case ScalarType::UInt8: return {PredType::NATIVE_UINT8, PredType::STD_U8LE};
  }
  throw std::logic_error("unknown ScalarType");
}

const char* scalar_name(ScalarType s) {
  switch (s) {
    case ScalarType::Float64: return "float64";
    case ScalarType::Int32: return "int32";
    case ScalarType::UInt8: return "uint8";
  }
  return "unknown";
}

std::string h5_message(const H5::Exception& e) {
  std::string msg = e.getDetailMsg();
  const std::string fn = e.getFuncName();
  if (!fn.empty()) msg += " (in " + fn + ")";
  return msg;
}

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw std::runtime_error("checkpoint '" + path.string() + "': " + what);
}

H5::StrType utf8_string_type() {
  H5::StrType t(PredType::C_S1, H5T_VARIABLE);
  t.setCset(H5T_CSET_UTF8);
  return t;
}

void write_string_attribute(H5::H5Object& obj, const std::string& name, const std::string& value) {
  const H5::StrType t = utf8_string_type();
  H5::Attribute a = obj.createAttribute(name, t, H5::DataSpace(H5S_SCALAR));
  a.write(t, value);
}

template <class T>
void write_attribute(H5::H5Object& obj, const std::string& name, const T& value, const PredType& file_type,
                     const PredType& memory_type) {
  H5::Attribute a = obj.createAttribute(name, file_type, H5::DataSpace(H5S_SCALAR));
  a.write(memory_type, &value);
}

std::string read_string_attribute(const H5::H5Object& obj, const std::string& name, const std::filesystem::path& path,
                                  const std::string& where) {
  if (!obj.attrExists(name)) fail(path, where + " lacks the string attribute '" + name + "'");
  H5::Attribute a = obj.openAttribute(name);
  if (a.getTypeClass() != H5T_STRING) fail(path, where + " attribute '" + name + "' is not a string");
  std::string s;
  a.read(a.getStrType(), s);
  return s;
}

template <class T>
T read_attribute(const H5::H5Object& obj, const std::string& name, const PredType& memory_type,
                 const std::filesystem::path& path) {
  if (!obj.attrExists(name)) fail(path, "missing attribute '" + name + "' (not an mpsfsi checkpoint?)");
  H5::Attribute a = obj.openAttribute(name);
  if (a.getSpace().getSimpleExtentNpoints() != 1) fail(path, "attribute '" + name + "' is not a scalar");
  T v{};
  a.read(memory_type, &v);
  return v;
}

/// Scalar type and component count of a [N, components] dataset; nullopt scalar for other types.
struct DatasetShape {
  std::optional<ScalarType> scalar;
  std::string type_text;
  int rank = 0;
  hsize_t rows = 0;
  hsize_t components = 0;
};

DatasetShape shape_of(const H5::DataSet& ds) {
  DatasetShape s;
  const H5T_class_t cls = ds.getTypeClass();
  if (cls == H5T_FLOAT) {
    const H5::FloatType ft = ds.getFloatType();
    s.type_text = "float" + std::to_string(8 * ft.getSize());
    if (ft.getSize() == 8) s.scalar = ScalarType::Float64;
  } else if (cls == H5T_INTEGER) {
    const H5::IntType it = ds.getIntType();
    const bool is_signed = it.getSign() != H5T_SGN_NONE;
    s.type_text = (is_signed ? "int" : "uint") + std::to_string(8 * it.getSize());
    if (is_signed && it.getSize() == 4) s.scalar = ScalarType::Int32;
    if (!is_signed && it.getSize() == 1) s.scalar = ScalarType::UInt8;
  } else {
    s.type_text = "a non-numeric type";
  }
  const H5::DataSpace space = ds.getSpace();
  s.rank = space.getSimpleExtentNdims();
  if (s.rank == 2) {
    hsize_t dims[2] = {0, 0};
    space.getSimpleExtentDims(dims);
    s.rows = dims[0];
    s.components = dims[1];
  }
  return s;
}

void check_field_name(const std::string& name) {
  if (name.empty() || name == "." || name.find('/') != std::string::npos)
    throw std::runtime_error("field name '" + name + "' cannot be an HDF5 dataset name");
}

/// Header attributes and the state, shared by read_checkpoint and inspect_checkpoint.
CheckpointInfo read_header(const H5::H5File& file, const std::filesystem::path& path) {
  CheckpointInfo info;
  const H5::Group root = file.openGroup("/");
  info.format_version = read_attribute<std::int32_t>(root, "format_version", PredType::NATIVE_INT32, path);
  if (info.format_version < 1 || info.format_version > kCheckpointFormatVersion)
    fail(path, "format_version " + std::to_string(info.format_version) + " is not supported (this build reads 1.." +
                   std::to_string(kCheckpointFormatVersion) + ")");
  info.dimension = read_attribute<std::int32_t>(root, "dimension", PredType::NATIVE_INT32, path);
  info.particle_count = read_attribute<std::uint64_t>(root, "particle_count", PredType::NATIVE_UINT64, path);
  info.state.time_s = read_attribute<double>(root, "time_s", PredType::NATIVE_DOUBLE, path);
  info.state.step = read_attribute<std::int64_t>(root, "step", PredType::NATIVE_INT64, path);
  info.state.dt_s = read_attribute<double>(root, "dt_s", PredType::NATIVE_DOUBLE, path);

  if (!file.nameExists("resolved_scene")) fail(path, "missing dataset /resolved_scene");
  {
    const H5::DataSet ds = file.openDataSet("resolved_scene");
    if (ds.getTypeClass() != H5T_STRING) fail(path, "/resolved_scene is not a string");
    ds.read(info.state.resolved_scene, ds.getStrType());
  }
  const auto read_group = [&](const char* group_name, auto& out, const PredType& memory_type) {
    if (!file.nameExists(group_name)) fail(path, std::string("missing group /") + group_name);
    const H5::Group g = file.openGroup(group_name);
    const int n = g.getNumAttrs();
    for (int i = 0; i < n; ++i) {
      const H5::Attribute a = g.openAttribute(static_cast<unsigned>(i));
      typename std::decay_t<decltype(out)>::mapped_type v{};
      a.read(memory_type, &v);
      out[a.getName()] = v;
    }
  };
  read_group("scalars", info.state.scalars, PredType::NATIVE_DOUBLE);
  read_group("integers", info.state.integers, PredType::NATIVE_INT64);
  if (file.nameExists("texts")) {
    const H5::Group g = file.openGroup("texts");
    for (hsize_t i = 0; i < g.getNumObjs(); ++i) {
      const std::string name = g.getObjnameByIdx(i);
      const H5::DataSet ds = g.openDataSet(name);
      if (ds.getTypeClass() != H5T_STRING) fail(path, "/texts/" + name + " is not a string");
      ds.read(info.state.texts[name], ds.getStrType());
    }
  }

  if (!file.nameExists("fields")) fail(path, "missing group /fields");
  const H5::Group fields = file.openGroup("fields");
  const hsize_t n = fields.getNumObjs();
  for (hsize_t i = 0; i < n; ++i) {
    const std::string name = fields.getObjnameByIdx(i);
    if (fields.childObjType(name) != H5O_TYPE_DATASET) continue;
    const H5::DataSet ds = fields.openDataSet(name);
    const DatasetShape s = shape_of(ds);
    if (!s.scalar) fail(path, "field '" + name + "' has unsupported type " + s.type_text);
    if (s.rank != 2) fail(path, "field '" + name + "' is not a 2-D [particles, components] dataset");
    CheckpointFieldInfo f;
    f.name = name;
    f.unit = read_string_attribute(ds, "unit", path, "field '" + name + "'");
    f.description = read_string_attribute(ds, "description", path, "field '" + name + "'");
    f.scalar = *s.scalar;
    f.components = static_cast<int>(s.components);
    info.fields.push_back(std::move(f));
  }
  return info;
}

H5::H5File open_for_reading(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) fail(path, "file does not exist");
  if (H5::H5File::isHdf5(path.string()) <= 0) fail(path, "not an HDF5 file");
  return H5::H5File(path.string(), H5F_ACC_RDONLY);
}

}  // namespace

template <int Dim>
void write_checkpoint(const std::filesystem::path& path, const ParticleSystem<Dim>& particles,
                      const CheckpointState& state) {
  const FieldRegistry& reg = particles.fields();
  const auto n = static_cast<std::uint64_t>(particles.size());
  for (std::size_t k = 0; k < reg.field_count(); ++k)
    if (reg.base(k).info().checkpoint) check_field_name(reg.base(k).info().name);

  write_file_atomically(path, [&](const std::filesystem::path& tmp) {
    try {
      H5::H5File file(tmp.string(), H5F_ACC_TRUNC);
      {
        H5::Group root = file.openGroup("/");
        const std::int32_t version = kCheckpointFormatVersion;
        const std::int32_t dim = Dim;
        write_attribute(root, "format_version", version, PredType::STD_I32LE, PredType::NATIVE_INT32);
        write_attribute(root, "dimension", dim, PredType::STD_I32LE, PredType::NATIVE_INT32);
        write_attribute(root, "particle_count", n, PredType::STD_U64LE, PredType::NATIVE_UINT64);
        write_attribute(root, "time_s", state.time_s, PredType::IEEE_F64LE, PredType::NATIVE_DOUBLE);
        write_attribute(root, "step", state.step, PredType::STD_I64LE, PredType::NATIVE_INT64);
        write_attribute(root, "dt_s", state.dt_s, PredType::IEEE_F64LE, PredType::NATIVE_DOUBLE);

        const H5::StrType st = utf8_string_type();
        H5::DataSet scene = file.createDataSet("resolved_scene", st, H5::DataSpace(H5S_SCALAR));
        scene.write(state.resolved_scene, st);

        H5::Group scalars = file.createGroup("scalars");
        for (const auto& [key, value] : state.scalars)
          write_attribute(scalars, key, value, PredType::IEEE_F64LE, PredType::NATIVE_DOUBLE);
        H5::Group integers = file.createGroup("integers");
        for (const auto& [key, value] : state.integers)
          write_attribute(integers, key, value, PredType::STD_I64LE, PredType::NATIVE_INT64);
        if (!state.texts.empty()) {
          H5::Group texts = file.createGroup("texts");
          for (const auto& [key, value] : state.texts) {
            check_field_name(key);
            H5::DataSet t = texts.createDataSet(key, st, H5::DataSpace(H5S_SCALAR));
            t.write(value, st);
          }
        }

        H5::Group fields = file.createGroup("fields");
        for (std::size_t k = 0; k < reg.field_count(); ++k) {
          const FieldBase& f = reg.base(k);
          if (!f.info().checkpoint) continue;
          const H5TypePair t = h5_types(f.scalar_type());
          const hsize_t dims[2] = {n, static_cast<hsize_t>(f.components())};
          H5::DataSet ds = fields.createDataSet(f.info().name, t.file, H5::DataSpace(2, dims));
          if (n > 0) ds.write(f.raw(), t.memory);
          write_string_attribute(ds, "unit", f.info().unit);
          write_string_attribute(ds, "description", f.info().description);
        }
      }
      file.close();
    } catch (const H5::Exception& e) {
      fail(path, "HDF5 error while writing: " + h5_message(e));
    }
  });
}

template <int Dim>
CheckpointState read_checkpoint(const std::filesystem::path& path, ParticleSystem<Dim>& particles) {
  try {
    H5::H5File file = open_for_reading(path);
    const CheckpointInfo info = read_header(file, path);
    if (info.dimension != Dim)
      fail(path, "was written by a " + std::to_string(info.dimension) + "-D run, this run is " +
                     std::to_string(Dim) + "-D");
    const std::uint64_t n = info.particle_count;
    if (n > std::numeric_limits<Index>::max()) fail(path, "particle count " + std::to_string(n) + " exceeds Index");

    // Validate every checkpoint field against the file before touching the particle system.
    FieldRegistry& reg = particles.fields();
    const H5::Group fields = file.openGroup("fields");
    std::vector<std::pair<std::size_t, H5::DataSet>> to_read;
    for (std::size_t k = 0; k < reg.field_count(); ++k) {
      const FieldBase& f = reg.base(k);
      if (!f.info().checkpoint) continue;
      const std::string& name = f.info().name;
      check_field_name(name);
      if (!fields.nameExists(name) || fields.childObjType(name) != H5O_TYPE_DATASET)
        fail(path, "has no field '" + name + "' (registered in this run)");
      H5::DataSet ds = fields.openDataSet(name);
      const DatasetShape s = shape_of(ds);
      if (s.scalar != f.scalar_type())
        fail(path, "field '" + name + "' is " + s.type_text + " in the file but " + scalar_name(f.scalar_type()) +
                       " in this run");
      if (s.rank != 2 || s.components != static_cast<hsize_t>(f.components()))
        fail(path, "field '" + name + "' has " + std::to_string(s.components) + " components in the file but " +
                       std::to_string(f.components()) + " in this run");
      if (s.rows != n)
        fail(path, "field '" + name + "' has " + std::to_string(s.rows) + " rows for " + std::to_string(n) +
                       " particles");
      to_read.emplace_back(k, std::move(ds));
    }

    reg.resize(static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < reg.field_count(); ++k) {
      FieldBase& f = reg.base(k);
      if (f.info().checkpoint) continue;
      // Non-checkpoint fields restart from their default value.
      f.resize(0);
      f.resize(static_cast<std::size_t>(n));
    }
    for (auto& [k, ds] : to_read) {
      FieldBase& f = reg.base(k);
      if (n > 0) ds.read(f.raw(), h5_types(f.scalar_type()).memory);
    }

    // Kind ranges: the file holds kind-sorted data, so sort_by_kind() is the identity permutation
    // and only recomputes the cached ranges. Anything else means a corrupt file.
    const auto kd = particles[particles.kind];
    for (std::size_t i = 0; i < kd.size(); ++i) {
      if (static_cast<int>(kd[i]) >= kKindCount) fail(path, "field 'kind' holds an invalid kind value");
      if (i > 0 && kd[i] < kd[i - 1]) fail(path, "field 'kind' is not sorted by kind");
    }
    particles.sort_by_kind();
    particles.restore_next_id();
    return info.state;
  } catch (const H5::Exception& e) {
    fail(path, "HDF5 error while reading: " + h5_message(e));
  }
}

CheckpointInfo inspect_checkpoint(const std::filesystem::path& path) {
  try {
    const H5::H5File file = open_for_reading(path);
    return read_header(file, path);
  } catch (const H5::Exception& e) {
    fail(path, "HDF5 error while reading: " + h5_message(e));
  }
}

// ---- rotation ---------------------------------------------------------------------------------

std::optional<std::int64_t> checkpoint_step_from_name(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  const std::string prefix = "checkpoint_";
  const std::string suffix = ".h5";
  if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return std::nullopt;
  const char* b = name.data() + prefix.size();
  const char* e = name.data() + name.size() - suffix.size();
  if (!std::all_of(b, e, [](char c) { return c >= '0' && c <= '9'; })) return std::nullopt;
  std::int64_t step = 0;
  const auto res = std::from_chars(b, e, step);
  if (res.ec != std::errc() || res.ptr != e) return std::nullopt;
  return step;
}

CheckpointRotation::CheckpointRotation(std::filesystem::path out_dir, int keep)
    : dir_(std::move(out_dir) / "checkpoints"), keep_(keep) {
  if (keep < 1) throw std::invalid_argument("checkpoints kept must be at least 1, got " + std::to_string(keep));
  std::filesystem::create_directories(dir_);
}

std::filesystem::path CheckpointRotation::path_for(std::int64_t step) const {
  if (step < 0) throw std::invalid_argument("checkpoint step must be >= 0");
  char buf[64];
  std::snprintf(buf, sizeof(buf), "checkpoint_%06lld.h5", static_cast<long long>(step));
  return dir_ / buf;
}

std::vector<std::filesystem::path> CheckpointRotation::existing() const {
  std::vector<std::pair<std::int64_t, std::filesystem::path>> found;
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
    if (!entry.is_regular_file()) continue;
    if (const auto step = checkpoint_step_from_name(entry.path())) found.emplace_back(*step, entry.path());
  }
  std::sort(found.begin(), found.end());
  std::vector<std::filesystem::path> out;
  out.reserve(found.size());
  for (auto& [step, p] : found) out.push_back(std::move(p));
  return out;
}

std::optional<std::filesystem::path> CheckpointRotation::latest() const {
  auto all = existing();
  if (all.empty()) return std::nullopt;
  return all.back();
}

void CheckpointRotation::prune() const {
  const auto all = existing();
  const auto keep = static_cast<std::size_t>(keep_);
  for (std::size_t i = 0; i + keep < all.size(); ++i) std::filesystem::remove(all[i]);
}

template <int Dim>
std::filesystem::path CheckpointRotation::write(const ParticleSystem<Dim>& particles,
                                                const CheckpointState& state) const {
  const auto p = path_for(state.step);
  write_checkpoint(p, particles, state);
  prune();
  return p;
}

template void write_checkpoint<2>(const std::filesystem::path&, const ParticleSystem<2>&, const CheckpointState&);
template void write_checkpoint<3>(const std::filesystem::path&, const ParticleSystem<3>&, const CheckpointState&);
template CheckpointState read_checkpoint<2>(const std::filesystem::path&, ParticleSystem<2>&);
template CheckpointState read_checkpoint<3>(const std::filesystem::path&, ParticleSystem<3>&);
template std::filesystem::path CheckpointRotation::write<2>(const ParticleSystem<2>&, const CheckpointState&) const;
template std::filesystem::path CheckpointRotation::write<3>(const ParticleSystem<3>&, const CheckpointState&) const;

}  // namespace mpsfsi

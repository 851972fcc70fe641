// SPDX-License-Identifier: MIT
#include "io/vtk_writer.hpp"

#include "io/atomic_file.hpp"
#include "io/json_writer.hpp"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mpsfsi {

namespace {

constexpr const char* kComponentNames3[] = {"X", "Y", "Z"};
constexpr const char* kComponentNames9[] = {"XX", "XY", "XZ", "YX", "YY", "YZ", "ZX", "ZY", "ZZ"};

std::string file_name_for(std::int64_t index) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "particles_%06lld.vtu", static_cast<long long>(index));
  return buf;
}

/// Index NNNNNN of "vtk/particles_NNNNNN.vtu", or -1.
std::int64_t index_of(const std::string& file) {
  const std::string stem = std::filesystem::path(file).stem().string();
  const std::string prefix = "particles_";
  if (stem.rfind(prefix, 0) != 0) return -1;
  std::int64_t v = -1;
  const char* b = stem.data() + prefix.size();
  const char* e = stem.data() + stem.size();
  const auto res = std::from_chars(b, e, v);
  return (res.ec == std::errc() && res.ptr == e && b != e) ? v : -1;
}

/// A float64 point-data array from a field of `comps` doubles per particle. Vectors (comps ==
/// Dim) are padded to 3 components, Dim x Dim matrices (column-major in Eigen) become row-major
/// 3x3 tensors; any other shape is copied as is.
template <int Dim>
vtkSmartPointer<vtkDataArray> real_array(const FieldBase& f, vtkIdType n) {
  const int comps = f.components();
  const auto* src = static_cast<const double*>(f.raw());
  auto arr = vtkSmartPointer<vtkDoubleArray>::New();
  if (comps == Dim && Dim != 1) {
    arr->SetNumberOfComponents(3);
    arr->SetNumberOfTuples(n);
    double* dst = arr->GetPointer(0);
    for (vtkIdType i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) dst[3 * i + d] = d < Dim ? src[Dim * i + d] : 0.0;
    for (int d = 0; d < 3; ++d) arr->SetComponentName(d, kComponentNames3[d]);
  } else if (comps == Dim * Dim && Dim != 1) {
    arr->SetNumberOfComponents(9);
    arr->SetNumberOfTuples(n);
    double* dst = arr->GetPointer(0);
    for (vtkIdType i = 0; i < n; ++i) {
      const double* m = src + static_cast<std::ptrdiff_t>(Dim * Dim) * i;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) dst[9 * i + 3 * r + c] = (r < Dim && c < Dim) ? m[c * Dim + r] : 0.0;
    }
    for (int d = 0; d < 9; ++d) arr->SetComponentName(d, kComponentNames9[d]);
  } else {
    arr->SetNumberOfComponents(comps);
    arr->SetNumberOfTuples(n);
    std::copy(src, src + n * comps, arr->GetPointer(0));
  }
  return arr;
}

template <class VtkArray, class T>
vtkSmartPointer<vtkDataArray> copy_array(const FieldBase& f, vtkIdType n) {
  auto arr = vtkSmartPointer<VtkArray>::New();
  arr->SetNumberOfComponents(f.components());
  arr->SetNumberOfTuples(n);
  const auto* src = static_cast<const T*>(f.raw());
  std::copy(src, src + n * f.components(), arr->GetPointer(0));
  return arr;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string xml_unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    static const std::pair<const char*, char> table[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    bool done = false;
    for (const auto& [ent, ch] : table) {
      if (s.compare(i, std::char_traits<char>::length(ent), ent) == 0) {
        out += ch;
        i += std::char_traits<char>::length(ent) - 1;
        done = true;
        break;
      }
    }
    if (!done) out += '&';
  }
  return out;
}

/// Value of attribute `name` inside one XML tag text; false if absent.
bool find_attribute(const std::string& tag, const std::string& name, std::string& value) {
  std::size_t pos = 0;
  while ((pos = tag.find(name + "=\"", pos)) != std::string::npos) {
    // Must be a whole attribute name (preceded by whitespace).
    if (pos > 0 && (tag[pos - 1] == ' ' || tag[pos - 1] == '\t' || tag[pos - 1] == '\n' || tag[pos - 1] == '\r')) {
      const std::size_t start = pos + name.size() + 2;
      const std::size_t end = tag.find('"', start);
      if (end == std::string::npos) return false;
      value = xml_unescape(tag.substr(start, end - start));
      return true;
    }
    pos += name.size();
  }
  return false;
}

}  // namespace

std::vector<VtkSeriesEntry> read_pvd_entries(const std::filesystem::path& pvd) {
  std::ifstream in(pvd, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open '" + pvd.string() + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.find("<VTKFile") == std::string::npos || text.find("type=\"Collection\"") == std::string::npos)
    throw std::runtime_error("'" + pvd.string() + "' is not a VTK collection (.pvd) file");
  std::vector<VtkSeriesEntry> out;
  std::size_t pos = 0;
  while ((pos = text.find("<DataSet", pos)) != std::string::npos) {
    const std::size_t end = text.find('>', pos);
    if (end == std::string::npos) throw std::runtime_error("'" + pvd.string() + "': unterminated <DataSet> tag");
    const std::string tag = text.substr(pos, end - pos);
    std::string t, file;
    if (!find_attribute(tag, "timestep", t) || !find_attribute(tag, "file", file))
      throw std::runtime_error("'" + pvd.string() + "': <DataSet> without timestep or file attribute");
    VtkSeriesEntry e;
    const auto res = std::from_chars(t.data(), t.data() + t.size(), e.time_s);
    if (res.ec != std::errc() || res.ptr != t.data() + t.size())
      throw std::runtime_error("'" + pvd.string() + "': timestep '" + t + "' is not a number");
    e.file = file;
    out.push_back(std::move(e));
    pos = end;
  }
  return out;
}

template <int Dim>
VtkSeriesWriter<Dim>::VtkSeriesWriter(std::filesystem::path out_dir) : out_dir_(std::move(out_dir)) {
  std::filesystem::create_directories(out_dir_ / "vtk");
}

template <int Dim>
VtkSeriesWriter<Dim> VtkSeriesWriter<Dim>::resume(std::filesystem::path out_dir, Real up_to_time_s) {
  VtkSeriesWriter<Dim> w(std::move(out_dir));
  if (!std::filesystem::exists(w.pvd_path())) return w;
  const auto all = read_pvd_entries(w.pvd_path());
  for (const auto& e : all) {
    if (e.time_s > up_to_time_s) break;
    const std::int64_t idx = index_of(e.file);
    if (idx < 0)
      throw std::runtime_error("'" + w.pvd_path().string() + "': dataset file '" + e.file +
                               "' is not named vtk/particles_NNNNNN.vtu");
    w.entries_.push_back(e);
    w.next_index_ = std::max(w.next_index_, idx + 1);
  }
  if (w.entries_.size() != all.size()) w.write_pvd();
  return w;
}

template <int Dim>
void write_vtu_file(const std::filesystem::path& path, const ParticleSystem<Dim>& particles, Real time_s,
                    std::int64_t step) {
  const FieldRegistry& reg = particles.fields();
  const auto n = static_cast<vtkIdType>(particles.size());

  vtkNew<vtkUnstructuredGrid> grid;

  // Points: positions in 3D (z = 0 in 2D).
  vtkNew<vtkDoubleArray> coords;
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(n);
  {
    const auto x = particles[particles.position];
    double* dst = coords->GetPointer(0);
    for (vtkIdType i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) dst[3 * i + d] = d < Dim ? x[static_cast<std::size_t>(i)][d] : 0.0;
  }
  vtkNew<vtkPoints> points;
  points->SetData(coords);
  grid->SetPoints(points);

  // Cells: one vertex per particle (offsets 0..n, connectivity 0..n-1).
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  offsets->SetNumberOfTuples(n + 1);
  connectivity->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i <= n; ++i) offsets->SetValue(i, i);
  for (vtkIdType i = 0; i < n; ++i) connectivity->SetValue(i, i);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  grid->SetCells(VTK_VERTEX, cells);

  // Point data: every field marked for output; units as field data.
  vtkNew<vtkStringArray> units;
  units->SetName("units");
  for (std::size_t k = 0; k < reg.field_count(); ++k) {
    const FieldBase& f = reg.base(k);
    if (!f.info().output) continue;
    vtkSmartPointer<vtkDataArray> arr;
    switch (f.scalar_type()) {
      case ScalarType::Float64: arr = real_array<Dim>(f, n); break;
      case ScalarType::Int32: arr = copy_array<vtkIntArray, std::int32_t>(f, n); break;
      case ScalarType::UInt8: arr = copy_array<vtkUnsignedCharArray, std::uint8_t>(f, n); break;
    }
    arr->SetName(f.info().name.c_str());
    grid->GetPointData()->AddArray(arr);
    units->InsertNextValue(f.info().name + "=" + f.info().unit);
  }
  vtkNew<vtkDoubleArray> time_value;
  time_value->SetName("TimeValue");
  time_value->InsertNextValue(time_s);
  vtkNew<vtkTypeInt64Array> step_value;
  step_value->SetName("step");
  step_value->InsertNextValue(step);
  grid->GetFieldData()->AddArray(time_value);
  grid->GetFieldData()->AddArray(step_value);
  grid->GetFieldData()->AddArray(units);

  write_file_atomically(path, [&](const std::filesystem::path& tmp) {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetInputData(grid);
    writer->SetFileName(tmp.c_str());
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    writer->SetHeaderTypeToUInt64();
    if (writer->Write() != 1 || writer->GetErrorCode() != 0)
      throw std::runtime_error("VTK failed to write '" + path.string() + "'");
  });
}

template <int Dim>
void VtkSeriesWriter<Dim>::write(const ParticleSystem<Dim>& particles, Real time_s, std::int64_t step) {
  const std::string rel = "vtk/" + file_name_for(next_index_);
  write_vtu_file<Dim>(out_dir_ / rel, particles, time_s, step);
  entries_.push_back({time_s, rel});
  ++next_index_;
  write_pvd();
}

template <int Dim>
void VtkSeriesWriter<Dim>::write_pvd() const {
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const auto& e : entries_)
    xml += "    <DataSet timestep=\"" + shortest_real(e.time_s) + "\" group=\"\" part=\"0\" file=\"" +
           xml_escape(e.file) + "\"/>\n";
  xml += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(pvd_path(), xml);
}

template void write_vtu_file<2>(const std::filesystem::path&, const ParticleSystem<2>&, Real, std::int64_t);
template void write_vtu_file<3>(const std::filesystem::path&, const ParticleSystem<3>&, Real, std::int64_t);
template class VtkSeriesWriter<2>;
template class VtkSeriesWriter<3>;

}  // namespace mpsfsi

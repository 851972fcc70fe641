// SPDX-License-Identifier: MIT
#include "io/vtk_writer.hpp"

#include "unit/io/temp_dir.hpp"

#include <gtest/gtest.h>

// The VTK include directory is not propagated from the io layer to the tests; fall back to the
// versioned path under /usr/include when it is not on the include path.
#if __has_include(<vtkXMLUnstructuredGridReader.h>)
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#else
#include <vtk-9.1/vtkCellData.h>
#include <vtk-9.1/vtkDataArray.h>
#include <vtk-9.1/vtkDoubleArray.h>
#include <vtk-9.1/vtkFieldData.h>
#include <vtk-9.1/vtkIntArray.h>
#include <vtk-9.1/vtkNew.h>
#include <vtk-9.1/vtkPointData.h>
#include <vtk-9.1/vtkStringArray.h>
#include <vtk-9.1/vtkUnsignedCharArray.h>
#include <vtk-9.1/vtkUnstructuredGrid.h>
#include <vtk-9.1/vtkXMLUnstructuredGridReader.h>
#endif

#include <set>
#include <string>
#include <vector>

using namespace mpsfsi;
using mpsfsi::test::read_text;
using mpsfsi::test::TempDir;

namespace {

/// A grid read back with VTK's own reader (the reader stays alive as long as the grid is used).
struct ReadBack {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  vtkUnstructuredGrid* grid = nullptr;
  explicit ReadBack(const std::filesystem::path& file) {
    reader->SetFileName(file.c_str());
    reader->Update();
    grid = reader->GetOutput();
  }
};

std::set<std::string> point_array_names(vtkUnstructuredGrid* g) {
  std::set<std::string> out;
  for (int a = 0; a < g->GetPointData()->GetNumberOfArrays(); ++a) out.insert(g->GetPointData()->GetArrayName(a));
  return out;
}

/// Fields every test system carries: the core ones plus one extra of each type.
template <int Dim>
struct TestSystem {
  ParticleSystem<Dim> ps;
  FieldHandle<Real> temperature;
  FieldHandle<Mat<Dim>> stress;
  FieldHandle<std::int32_t> flag;
  FieldHandle<std::uint8_t> mask;
  FieldHandle<Real> hidden;

  TestSystem() {
    auto& f = ps.fields();
    temperature = f.template add<Real>({"temperature", "K", true, true, "test scalar"}, 0.0);
    stress = f.template add<Mat<Dim>>({"stress", "Pa", true, true, "test tensor"}, Mat<Dim>::Zero());
    flag = f.template add<std::int32_t>({"flag", "1", true, true, "test int"}, 0);
    mask = f.template add<std::uint8_t>({"mask", "1", true, true, "test byte"}, 0);
    hidden = f.template add<Real>({"hidden", "1", false, true, "not for VTK"}, 0.0);
    std::vector<Vec<Dim>> fluid(3, Vec<Dim>::Zero()), wall(2, Vec<Dim>::Zero());
    for (int i = 0; i < 3; ++i) fluid[static_cast<std::size_t>(i)].setConstant(0.1 * (i + 1));
    for (int i = 0; i < 2; ++i) wall[static_cast<std::size_t>(i)].setConstant(-0.2 * (i + 1));
    ps.add_particles(Kind::Wall, wall, 1);
    ps.add_particles(Kind::Fluid, fluid, 0);
    ps.sort_by_kind();
    for (Index i = 0; i < ps.size(); ++i) {
      for (int d = 0; d < Dim; ++d) ps[ps.velocity][i][d] = 10.0 * i + d + 1;
      ps[ps.pressure][i] = 1000.0 + i;
      ps[temperature][i] = 300.0 + 0.5 * i;
      for (int r = 0; r < Dim; ++r)
        for (int c = 0; c < Dim; ++c) ps[stress][i](r, c) = 100.0 * i + 10.0 * r + c;  // non-symmetric
      ps[flag][i] = -7 * static_cast<std::int32_t>(i);
      ps[mask][i] = static_cast<std::uint8_t>(200 + i);
    }
  }
};

template <int Dim>
void check_written_file(const std::filesystem::path& file, const TestSystem<Dim>& t, Real time_s) {
  const auto& ps = t.ps;
  const vtkIdType n = ps.size();
  ReadBack rb(file);
  vtkUnstructuredGrid* g = rb.grid;
  ASSERT_NE(g, nullptr);

  // One vertex cell per particle at its position (z = 0 in 2D).
  ASSERT_EQ(g->GetNumberOfPoints(), n);
  ASSERT_EQ(g->GetNumberOfCells(), n);
  for (vtkIdType c = 0; c < n; ++c) {
    EXPECT_EQ(g->GetCellType(c), VTK_VERTEX);
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    g->GetCellPoints(c, npts, pts);
    ASSERT_EQ(npts, 1);
    EXPECT_EQ(pts[0], c);
    double x[3];
    g->GetPoint(c, x);
    for (int d = 0; d < 3; ++d)
      EXPECT_EQ(x[d], d < Dim ? ps[ps.position][static_cast<std::size_t>(c)][d] : 0.0);
  }

  // Exactly the output fields, no position (it is the points) and no output=false field.
  const std::set<std::string> expected{"velocity", "pressure", "number_density", "kind", "body", "id",
                                       "temperature", "stress", "flag", "mask"};
  EXPECT_EQ(point_array_names(g), expected);

  vtkPointData* pd = g->GetPointData();
  auto* vel = vtkDoubleArray::SafeDownCast(pd->GetArray("velocity"));
  auto* p = vtkDoubleArray::SafeDownCast(pd->GetArray("pressure"));
  auto* temp = vtkDoubleArray::SafeDownCast(pd->GetArray("temperature"));
  auto* stress = vtkDoubleArray::SafeDownCast(pd->GetArray("stress"));
  auto* kind = vtkUnsignedCharArray::SafeDownCast(pd->GetArray("kind"));
  auto* mask = vtkUnsignedCharArray::SafeDownCast(pd->GetArray("mask"));
  auto* flag = vtkIntArray::SafeDownCast(pd->GetArray("flag"));
  auto* id = vtkIntArray::SafeDownCast(pd->GetArray("id"));
  ASSERT_TRUE(vel && p && temp && stress && kind && mask && flag && id) << "an array has the wrong VTK type";
  EXPECT_EQ(vel->GetNumberOfComponents(), 3);
  EXPECT_EQ(p->GetNumberOfComponents(), 1);
  EXPECT_EQ(stress->GetNumberOfComponents(), 9);
  EXPECT_EQ(kind->GetNumberOfComponents(), 1);
  EXPECT_STREQ(stress->GetComponentName(1), "XY");
  for (vtkIdType i = 0; i < n; ++i) {
    const auto si = static_cast<std::size_t>(i);
    for (int d = 0; d < 3; ++d) EXPECT_EQ(vel->GetComponent(i, d), d < Dim ? ps[ps.velocity][si][d] : 0.0);
    EXPECT_EQ(p->GetValue(i), ps[ps.pressure][si]);
    EXPECT_EQ(temp->GetValue(i), ps[t.temperature][si]);
    // Row-major 3x3 tensor: component 3 r + c is M(r, c), zero outside the Dim x Dim block.
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(stress->GetComponent(i, 3 * r + c), (r < Dim && c < Dim) ? ps[t.stress][si](r, c) : 0.0);
    EXPECT_EQ(kind->GetValue(i), static_cast<unsigned char>(ps[ps.kind][si]));
    EXPECT_EQ(mask->GetValue(i), ps[t.mask][si]);
    EXPECT_EQ(flag->GetValue(i), ps[t.flag][si]);
    EXPECT_EQ(id->GetValue(i), ps[ps.id][si]);
  }
  EXPECT_EQ(kind->GetValue(0), 0);  // fluid first after sort_by_kind
  EXPECT_EQ(kind->GetValue(n - 1), 2);

  // Field data: time and units.
  vtkFieldData* fd = g->GetFieldData();
  ASSERT_NE(fd->GetArray("TimeValue"), nullptr);
  EXPECT_EQ(fd->GetArray("TimeValue")->GetComponent(0, 0), time_s);
  auto* units = vtkStringArray::SafeDownCast(fd->GetAbstractArray("units"));
  ASSERT_NE(units, nullptr);
  std::set<std::string> unit_entries;
  for (vtkIdType k = 0; k < units->GetNumberOfValues(); ++k) unit_entries.insert(units->GetValue(k));
  EXPECT_EQ(unit_entries.size(), expected.size());
  EXPECT_TRUE(unit_entries.count("pressure=Pa"));
  EXPECT_TRUE(unit_entries.count("velocity=m/s"));
  EXPECT_TRUE(unit_entries.count("temperature=K"));
  EXPECT_TRUE(unit_entries.count("stress=Pa"));
}

template <int Dim>
void series_round_trip() {
  TempDir dir;
  TestSystem<Dim> t;
  VtkSeriesWriter<Dim> w(dir.path());
  w.write(t.ps, 0.0, 0);
  t.ps[t.ps.pressure][0] = -1.0;
  w.write(t.ps, 0.125, 250);

  const auto f0 = dir.path() / "vtk" / "particles_000000.vtu";
  const auto f1 = dir.path() / "vtk" / "particles_000001.vtu";
  ASSERT_TRUE(std::filesystem::exists(f0));
  ASSERT_TRUE(std::filesystem::exists(f1));
  check_written_file(f1, t, 0.125);

  // Binary, appended, zlib-compressed.
  const std::string raw = read_text(f1);
  EXPECT_NE(raw.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_NE(raw.find("<AppendedData encoding=\"raw\">"), std::string::npos);

  // The collection lists both files with their times (counter naming, not step naming).
  const auto entries = read_pvd_entries(dir.path() / "particles.pvd");
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].time_s, 0.0);
  EXPECT_EQ(entries[0].file, "vtk/particles_000000.vtu");
  EXPECT_EQ(entries[1].time_s, 0.125);
  EXPECT_EQ(entries[1].file, "vtk/particles_000001.vtu");
  const std::string pvd = read_text(dir.path() / "particles.pvd");
  EXPECT_NE(pvd.find("type=\"Collection\""), std::string::npos);
  EXPECT_NE(pvd.find("timestep=\"0.125\""), std::string::npos);
}

}  // namespace

// Fact: a 2D particle system written by VtkSeriesWriter reads back with VTK's reader as one
// vertex per particle, 3-component vectors (z = 0), 9-component tensors and typed integer arrays.
TEST(VtkWriter, SeriesRoundTrip2D) { series_round_trip<2>(); }

// Fact: the same holds in 3D with full 3-vectors and 3x3 tensors.
TEST(VtkWriter, SeriesRoundTrip3D) { series_round_trip<3>(); }

// Fact: an empty particle system still gives a valid file with zero points and cells.
TEST(VtkWriter, EmptySystemWritesValidFile) {
  TempDir dir;
  ParticleSystem<2> ps;
  VtkSeriesWriter<2> w(dir.path());
  w.write(ps, 0.0, 0);
  ReadBack rb(dir.path() / "vtk" / "particles_000000.vtu");
  ASSERT_NE(rb.grid, nullptr);
  EXPECT_EQ(rb.grid->GetNumberOfPoints(), 0);
  EXPECT_EQ(rb.grid->GetNumberOfCells(), 0);
}

// Fact: resuming at time t keeps exactly the datasets with timestep <= t and numbers the next file
// after the last kept one, so a restarted run continues the series without gaps or duplicates.
TEST(VtkWriter, ResumeKeepsEntriesUpToRestartTime) {
  TempDir dir;
  TestSystem<2> t;
  {
    VtkSeriesWriter<2> w(dir.path());
    for (int k = 0; k < 4; ++k) w.write(t.ps, 0.5 * k, 100 * k);
  }
  auto w = VtkSeriesWriter<2>::resume(dir.path(), 0.5);
  ASSERT_EQ(w.entries().size(), 2u);
  EXPECT_EQ(w.next_index(), 2);
  EXPECT_EQ(read_pvd_entries(w.pvd_path()).size(), 2u);  // pvd already rewritten without the future
  w.write(t.ps, 0.75, 150);
  const auto entries = read_pvd_entries(w.pvd_path());
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[2].time_s, 0.75);
  EXPECT_EQ(entries[2].file, "vtk/particles_000002.vtu");
  check_written_file(dir.path() / entries[2].file, t, 0.75);

  // No pvd yet: a fresh series.
  TempDir empty;
  auto fresh = VtkSeriesWriter<3>::resume(empty.path(), 1.0);
  EXPECT_TRUE(fresh.entries().empty());
  EXPECT_EQ(fresh.next_index(), 0);
}

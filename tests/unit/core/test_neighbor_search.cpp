// SPDX-License-Identifier: MIT
// The fast neighbour searches (cell list, k-d tree) must return exactly the neighbour sets of the
// O(N^2) brute-force reference: all j != i with |x_j - x_i| < r (strict), rows sorted ascending.
#include "core/brute_force_search.hpp"
#include "core/cell_list_search.hpp"
#include "core/kd_tree_search.hpp"
#include "core/parallel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

using namespace mpsfsi;

namespace {

template <class S>
struct DimOf;
template <int D>
struct DimOf<CellListSearch<D>> {
  static constexpr int value = D;
};
template <int D>
struct DimOf<KdTreeSearch<D>> {
  static constexpr int value = D;
};

/// Uniform real in [lo, hi) from mt19937_64 bits (portable across standard libraries).
Real uniform(std::mt19937_64& gen, Real lo, Real hi) {
  const Real u = static_cast<Real>(gen() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

template <int Dim>
std::vector<Vec<Dim>> random_points(std::size_t n, Real lo, Real hi, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  std::vector<Vec<Dim>> x(n);
  for (auto& p : x)
    for (int d = 0; d < Dim; ++d) p[d] = uniform(gen, lo, hi);
  return x;
}

/// n^Dim lattice points origin + l0 (i, j, k), x index fastest, optionally jittered by +-jitter l0.
template <int Dim>
std::vector<Vec<Dim>> lattice(int n, Real l0, Real origin = 0, Real jitter = 0, std::uint64_t seed = 1) {
  std::mt19937_64 gen(seed);
  std::vector<Vec<Dim>> x;
  const int total = Dim == 2 ? n * n : n * n * n;
  for (int t = 0; t < total; ++t) {
    Vec<Dim> p;
    int code = t;
    for (int d = 0; d < Dim; ++d) {
      p[d] = origin + l0 * (code % n);
      code /= n;
      if (jitter > 0) p[d] += l0 * uniform(gen, -jitter, jitter);
    }
    x.push_back(p);
  }
  return x;
}

/// Index of the lattice point (c, c, c) at the centre of an n^Dim block.
template <int Dim>
Index centre_index(int n) {
  const int c = n / 2;
  return static_cast<Index>(Dim == 2 ? c + n * c : c + n * (c + n * c));
}

/// Builds `search` and the brute-force reference over the same points and requires identical CSR
/// lists (offsets and indices). Returns the list of `search`.
template <int Dim>
NeighborList expect_same_as_brute_force(NeighborSearch<Dim>& search, const std::vector<Vec<Dim>>& x, Real radius) {
  BruteForceSearch<Dim> brute;
  NeighborList expected, got;
  brute.build(x, radius, expected);
  search.build(x, radius, got);
  EXPECT_EQ(got.size(), expected.size());
  EXPECT_EQ(got.radius, radius);
  EXPECT_EQ(got.offsets, expected.offsets) << search.name() << " radius " << radius;
  EXPECT_EQ(got.indices, expected.indices) << search.name() << " radius " << radius;
  return got;
}

/// query() of `search` (built over x) equals the brute-force query at every q, for several radii.
template <int Dim>
void expect_same_queries(const NeighborSearch<Dim>& search, const std::vector<Vec<Dim>>& x,
                         const std::vector<Vec<Dim>>& queries, const std::vector<Real>& radii) {
  BruteForceSearch<Dim> brute;
  NeighborList unused;
  brute.build(x, 1.0, unused);
  std::vector<Index> expected, got;
  for (const Real r : radii)
    for (const auto& q : queries) {
      brute.query(q, r, expected);
      search.query(q, r, got);
      ASSERT_EQ(got, expected) << search.name() << " query at " << q.transpose() << " radius " << r;
    }
}

}  // namespace

template <class S>
class NeighborSearchTest : public ::testing::Test {
 public:
  static constexpr int kDim = DimOf<S>::value;
};

using SearchTypes = ::testing::Types<CellListSearch<2>, CellListSearch<3>, KdTreeSearch<2>, KdTreeSearch<3>>;
TYPED_TEST_SUITE(NeighborSearchTest, SearchTypes);

// Uniform random points: the neighbour sets equal the brute-force ones for small, typical and large
// radii (about 2, 15 and 90 neighbours in 2D), and query() at arbitrary points (inside, on the edge
// and outside the bounding box, with radii smaller and larger than the build radius) agrees too.
TYPED_TEST(NeighborSearchTest, RandomPointsMatchBruteForce) {
  constexpr int Dim = TestFixture::kDim;
  const auto x = random_points<Dim>(1200, -1.0, 1.0, 42);
  TypeParam search;
  for (const Real r : {0.02, 0.1, 0.25}) expect_same_as_brute_force<Dim>(search, x, r);
  auto queries = random_points<Dim>(150, -1.3, 1.3, 7);
  queries.push_back(x[5]);                               // exactly at a particle: it is included
  queries.push_back(Vec<Dim>::Constant(1.0 + 0.05));     // just outside the box
  queries.push_back(Vec<Dim>::Constant(1e6));            // far away: nothing
  expect_same_queries<Dim>(search, x, queries, {0.05, 0.25, 0.7, 3.0});
}

// Square / cubic lattice with spacing l0 = 0.01 (not a binary fraction, so distances are rounded):
// same sets as brute force at re = 2.1 l0 and 3.1 l0, and an interior particle has the lattice
// neighbour count: 12 and 28 in 2D, 32 and 122 in 3D.
TYPED_TEST(NeighborSearchTest, LatticeMatchesBruteForceAndLatticeNeighbourCounts) {
  constexpr int Dim = TestFixture::kDim;
  const int n = Dim == 2 ? 24 : 10;
  const Real l0 = 0.01;
  const auto x = lattice<Dim>(n, l0, -0.037);
  TypeParam search;
  const auto nl21 = expect_same_as_brute_force<Dim>(search, x, 2.1 * l0);
  EXPECT_EQ(nl21.count(centre_index<Dim>(n)), Dim == 2 ? 12u : 32u);
  const auto nl31 = expect_same_as_brute_force<Dim>(search, x, 3.1 * l0);
  EXPECT_EQ(nl31.count(centre_index<Dim>(n)), Dim == 2 ? 28u : 122u);
  // A jittered lattice (+-5 % l0), as in a running simulation.
  const auto xj = lattice<Dim>(n, l0, 0.0, 0.05, 3);
  expect_same_as_brute_force<Dim>(search, xj, 2.1 * l0);
  expect_same_as_brute_force<Dim>(search, xj, 3.1 * l0);
}

// Strictness: on an integer lattice (exact coordinates) a neighbour at distance exactly r is
// excluded. r = 2: interior count 8 in 2D (|v|^2 in {1, 2}) and 26 in 3D (|v|^2 in {1, 2, 3});
// r = 1: no pairs at all; r = 1 + 1 ulp: the 2 Dim axis neighbours.
TYPED_TEST(NeighborSearchTest, NeighbourAtExactlyTheRadiusIsExcluded) {
  constexpr int Dim = TestFixture::kDim;
  const int n = Dim == 2 ? 16 : 7;
  const auto x = lattice<Dim>(n, 1.0, -3.0);
  TypeParam search;
  const auto nl2 = expect_same_as_brute_force<Dim>(search, x, 2.0);
  EXPECT_EQ(nl2.count(centre_index<Dim>(n)), Dim == 2 ? 8u : 26u);
  const auto nl1 = expect_same_as_brute_force<Dim>(search, x, 1.0);
  EXPECT_EQ(nl1.total_pairs(), 0u);
  const auto nl1p = expect_same_as_brute_force<Dim>(search, x, std::nextafter(1.0, 2.0));
  EXPECT_EQ(nl1p.count(centre_index<Dim>(n)), static_cast<std::size_t>(2 * Dim));
  // query() is strict as well: from a lattice point, radius exactly 1 finds only the point itself.
  std::vector<Index> found;
  search.query(x[centre_index<Dim>(n)], 1.0, found);
  EXPECT_EQ(found, std::vector<Index>{centre_index<Dim>(n)});
}

// Particles exactly on cell boundaries (multiples of the cell size measured from the grid origin)
// and one ulp either side of them: no pair across a boundary is lost or duplicated.
TYPED_TEST(NeighborSearchTest, ParticlesOnCellEdgesMatchBruteForce) {
  constexpr int Dim = TestFixture::kDim;
  const Real r = 0.3;
  CellListSearch<Dim> probe;
  NeighborList unused;
  probe.build(random_points<Dim>(50, 0.0, 3.0, 5), r, unused);
  const Real h = probe.cell_size();
  ASSERT_GE(h, r);
  std::vector<Vec<Dim>> x;
  std::mt19937_64 gen(11);
  for (int k = 0; k < 600; ++k) {
    Vec<Dim> p;
    for (int d = 0; d < Dim; ++d) {
      const Real edge = h * static_cast<Real>(1 + gen() % 8);  // a cell boundary (origin stays at 0)
      const int where = static_cast<int>(gen() % 4);
      p[d] = where == 0 ? edge : where == 1 ? std::nextafter(edge, -1.0) : where == 2 ? std::nextafter(edge, 10.0)
                                                                            : edge + 0.5 * r;
    }
    x.push_back(p);
  }
  x.push_back(Vec<Dim>::Zero());  // pins the grid origin at 0
  TypeParam search;
  expect_same_as_brute_force<Dim>(search, x, r);
  expect_same_as_brute_force<Dim>(search, x, h);  // pairs exactly one cell apart are excluded
  expect_same_queries<Dim>(search, x, random_points<Dim>(60, -0.5, 3.5, 9), {r, 2.5 * r});
}

// All points coincident: every particle has every other one as neighbour (N - 1 each).
TYPED_TEST(NeighborSearchTest, CoincidentPointsAreAllNeighbours) {
  constexpr int Dim = TestFixture::kDim;
  const std::vector<Vec<Dim>> x(40, Vec<Dim>::Constant(0.25));
  TypeParam search;
  const auto nl = expect_same_as_brute_force<Dim>(search, x, 0.1);
  for (Index i = 0; i < nl.size(); ++i) EXPECT_EQ(nl.count(i), 39u);
  // Duplicates mixed into random points are found as neighbours as well.
  auto y = random_points<Dim>(300, 0.0, 1.0, 8);
  for (int k = 0; k < 30; ++k) y.push_back(y[static_cast<std::size_t>(3 * k)]);
  expect_same_as_brute_force<Dim>(search, y, 0.08);
}

// One point has no neighbours but a query at it finds it; an empty set gives an empty list.
TYPED_TEST(NeighborSearchTest, SinglePointAndEmptySet) {
  constexpr int Dim = TestFixture::kDim;
  TypeParam search;
  NeighborList nl;
  const std::vector<Vec<Dim>> one{Vec<Dim>::Constant(2.0)};
  search.build(one, 0.5, nl);
  ASSERT_EQ(nl.size(), 1u);
  EXPECT_EQ(nl.count(0), 0u);
  std::vector<Index> found;
  search.query(Vec<Dim>::Constant(2.1), 0.5, found);
  EXPECT_EQ(found, std::vector<Index>{0});
  search.query(Vec<Dim>::Constant(3.0), 0.5, found);
  EXPECT_TRUE(found.empty());

  search.build(std::span<const Vec<Dim>>{}, 0.5, nl);
  EXPECT_EQ(nl.size(), 0u);
  EXPECT_EQ(nl.offsets, std::vector<std::size_t>{0});
  EXPECT_EQ(nl.total_pairs(), 0u);
  search.query(Vec<Dim>::Zero(), 0.5, found);
  EXPECT_TRUE(found.empty());
}

// Few points over a huge range (two clusters 1e9 radii apart, lone points at +-1e12 and 1e300):
// still the brute-force sets; the cell list switches to hashed cells and keeps O(N) buckets.
TYPED_TEST(NeighborSearchTest, HugeCoordinateRangeWithFewPoints) {
  constexpr int Dim = TestFixture::kDim;
  auto x = random_points<Dim>(200, 0.0, 1.0, 21);
  const auto far = random_points<Dim>(200, 1e9, 1e9 + 1.0, 22);
  x.insert(x.end(), far.begin(), far.end());
  x.push_back(Vec<Dim>::Constant(1e12));
  x.push_back(Vec<Dim>::Constant(-1e12));
  x.push_back(Vec<Dim>::Constant(1e12 + 0.01));
  TypeParam search;
  expect_same_as_brute_force<Dim>(search, x, 0.15);
  if constexpr (std::is_same_v<TypeParam, CellListSearch<Dim>>) {
    EXPECT_TRUE(search.hashed());
    EXPECT_LE(search.bucket_count(), 4 * x.size() + 64);
  }
  expect_same_queries<Dim>(search, x, {x[3], x[250], Vec<Dim>::Constant(1e12), Vec<Dim>::Constant(5e11)}, {0.15, 0.6});
  // Coordinates near the overflow limit of double.
  std::vector<Vec<Dim>> y{Vec<Dim>::Constant(-1e300), Vec<Dim>::Constant(1e300), Vec<Dim>::Constant(1e300),
                          Vec<Dim>::Zero(), Vec<Dim>::Constant(0.5)};
  expect_same_as_brute_force<Dim>(search, y, 1.0);
}

// The lists do not depend on the number of threads (each particle writes only its own row).
TYPED_TEST(NeighborSearchTest, ResultIsIdenticalForOneAndTwoThreads) {
  constexpr int Dim = TestFixture::kDim;
  const int saved = thread_count();
  const auto x = lattice<Dim>(Dim == 2 ? 70 : 17, 1.0, 0.0, 0.2, 4);
  TypeParam search;
  NeighborList one, two;
  set_thread_count(1);
  search.build(x, 2.1, one);
  set_thread_count(2);
  search.build(x, 2.1, two);
  set_thread_count(saved);
  EXPECT_EQ(one.offsets, two.offsets);
  EXPECT_EQ(one.indices, two.indices);
  EXPECT_GT(one.total_pairs(), 0u);
}

// Rebuilding for moved particles (same N, same pair count) gives the new sets and reuses the
// storage of the list instead of reallocating it.
TYPED_TEST(NeighborSearchTest, RebuildAfterMotionReusesStorage) {
  constexpr int Dim = TestFixture::kDim;
  auto x = lattice<Dim>(Dim == 2 ? 30 : 10, 1.0);
  TypeParam search;
  NeighborList nl = expect_same_as_brute_force<Dim>(search, x, 2.1);
  const Index* indices_before = nl.indices.data();
  const std::size_t* offsets_before = nl.offsets.data();
  // Rigid translation: the same pairs (exactly, since the shift 0.25 is exact for these coordinates).
  for (auto& p : x) p.array() += 0.25;
  search.build(x, 2.1, nl);
  EXPECT_EQ(nl.indices.data(), indices_before);
  EXPECT_EQ(nl.offsets.data(), offsets_before);
  // A random displacement: sets change, still equal to brute force.
  std::mt19937_64 gen(99);
  for (auto& p : x)
    for (int d = 0; d < Dim; ++d) p[d] += uniform(gen, -0.3, 0.3);
  expect_same_as_brute_force<Dim>(search, x, 2.1);
}

// Radius 0 gives no pairs (strict <); invalid input is rejected with an exception.
TYPED_TEST(NeighborSearchTest, ZeroRadiusAndInvalidInput) {
  constexpr int Dim = TestFixture::kDim;
  TypeParam search;
  auto x = random_points<Dim>(100, 0.0, 1.0, 2);
  x.push_back(x[0]);
  NeighborList nl;
  search.build(x, 0.0, nl);
  EXPECT_EQ(nl.size(), x.size());
  EXPECT_EQ(nl.total_pairs(), 0u);
  std::vector<Index> found;
  search.query(x[0], 0.0, found);
  EXPECT_TRUE(found.empty());
  search.build(x, 0.2, nl);
  EXPECT_THROW(search.query(x[0], -1.0, found), std::invalid_argument);
  EXPECT_THROW(search.query(Vec<Dim>::Constant(std::nan("")), 0.1, found), std::domain_error);
  EXPECT_THROW(search.build(x, -0.1, nl), std::invalid_argument);
  EXPECT_THROW(search.build(x, std::numeric_limits<Real>::infinity(), nl), std::invalid_argument);
  x[7][0] = std::numeric_limits<Real>::quiet_NaN();
  EXPECT_THROW(search.build(x, 0.1, nl), std::domain_error);
}

// Periodic axes: the cell list equals the brute-force search through the nearest image, for random
// points (some outside the box along the periodic axis: they are wrapped) and for a lattice, whose
// every point then has the full lattice neighbour count, at the faces as in the middle.
template <int Dim>
void expect_periodic_search_matches(const PeriodicAxes& axes, const std::vector<Vec<Dim>>& x, Real radius) {
  CellListSearch<Dim> cells;
  BruteForceSearch<Dim> brute;
  cells.set_periodic(axes);
  brute.set_periodic(axes);
  NeighborList got, expected;
  cells.build(x, radius, got);
  brute.build(x, radius, expected);
  EXPECT_EQ(got.offsets, expected.offsets);
  EXPECT_EQ(got.indices, expected.indices);
  EXPECT_EQ(got.periodic, axes);
  std::vector<Index> q1, q2;
  for (std::size_t k = 0; k < x.size(); k += 7) {
    cells.query(x[k], radius, q1);
    brute.query(x[k], radius, q2);
    ASSERT_EQ(q1, q2) << "query at " << x[k].transpose();
  }
}

TEST(PeriodicSearch, CellListMatchesBruteForceThroughTheNearestImage) {
  PeriodicAxes y;  // [0, 0.3) periodic along y
  y.period = {0, 0.3, 0};
  auto x2 = random_points<2>(1500, 0.0, 0.3, 7);
  for (std::size_t k = 0; k < x2.size(); k += 50) x2[k][1] += 0.3;  // outside: wrapped
  for (const Real r : {0.01, 0.04, 0.15}) expect_periodic_search_matches<2>(y, x2, r);
  PeriodicAxes xz;  // 3D, periodic along x and z
  xz.period = {0.2, 0, 0.1};
  xz.lo = {-0.1, 0, 0.05};
  std::vector<Vec<3>> x3 = random_points<3>(2000, 0.0, 0.1, 11);
  for (auto& p : x3) p[0] = 2 * p[0] - 0.1, p[2] += 0.05;
  for (const Real r : {0.01, 0.03, 0.05}) expect_periodic_search_matches<3>(xz, x3, r);
  // The period must hold two radii: else a point would see two images of a neighbour.
  CellListSearch<2> cells;
  cells.set_periodic(y);
  NeighborList nl;
  EXPECT_THROW(cells.build(x2, 0.16, nl), std::invalid_argument);
  KdTreeSearch<2> tree;
  EXPECT_THROW(tree.set_periodic(y), std::invalid_argument);
}

TEST(PeriodicSearch, PeriodicLatticeHasTheSameNeighbourCountEverywhere) {
  // 12 x 8 lattice points on [0, 12 l0) x [0, 8 l0), periodic along both: every point has the 20
  // neighbours of a disk of radius 2.5 l0 (lattice points with 0 < i^2 + j^2 < 6.25).
  const Real l0 = 0.01;
  PeriodicAxes both;
  both.period = {12 * l0, 8 * l0, 0};
  std::vector<Vec<2>> x;
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 12; ++i) x.emplace_back((i + 0.5) * l0, (j + 0.5) * l0);
  CellListSearch<2> cells;
  cells.set_periodic(both);
  NeighborList nl;
  cells.build(x, 2.5 * l0, nl);
  for (Index i = 0; i < nl.size(); ++i) {
    ASSERT_EQ(nl.count(i), 20u) << "point " << i;
    for (const Index j : nl[i]) EXPECT_LT(nl.separation<2>(x[i], x[j]).norm(), 2.5 * l0);
  }
  // The separation across a face is the short way round: (0.5 l0) - (11.5 l0) -> +1 l0.
  EXPECT_NEAR(nl.separation<2>(x[11], x[0]).x(), l0, 1e-15);
  EXPECT_NEAR(nl.separation<2>(x[0], x[11]).x(), -l0, 1e-15);
  // An interior pair keeps its plain difference bit for bit.
  EXPECT_EQ(nl.separation<2>(x[13], x[14]), Vec<2>(x[14] - x[13]));
  // wrap(): into [lo, lo + P), unchanged inside.
  EXPECT_NEAR(both.wrap<2>(Vec<2>(-0.25 * l0, 9 * l0)).x(), 11.75 * l0, 1e-15);
  EXPECT_NEAR(both.wrap<2>(Vec<2>(-0.25 * l0, 9 * l0)).y(), 1 * l0, 1e-15);
  EXPECT_EQ(both.wrap<2>(x[5]), x[5]);
}

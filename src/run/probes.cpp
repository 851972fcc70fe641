// SPDX-License-Identifier: MIT
#include "run/probes.hpp"

#include "core/cell_list_search.hpp"
#include "core/mps_operators.hpp"
#include "core/parallel.hpp"
#include "run/build_particles.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace mpsfsi {

template <int Dim>
ProbeSampler<Dim>::ProbeSampler(const Scene& scene)
    : l0_(scene.particle_spacing_m),
      weight_{parse_weight_function(scene.mps.weight), scene.mps.re_gradient_l0 * scene.particle_spacing_m},
      n0_(lattice_reference_density<Dim>(scene.particle_spacing_m, weight_).n0) {
  for (const ProbeSpec& p : scene.probes) {
    const Real r = p.radius_m > 0 ? p.radius_m : 1.5 * scene.particle_spacing_m;
    std::int32_t body = -1;
    for (std::size_t b = 0; b < scene.bodies.size(); ++b)
      if (scene.bodies[b].name == p.body) body = static_cast<std::int32_t>(b);
    if (p.quantity == ProbeSpec::Quantity::Force && body < 0)
      throw std::invalid_argument("probe '" + p.name + "': no body named '" + p.body + "'");
    probes_.push_back(Probe{p, to_vec<Dim>(p.position_m), r, body});
  }
}

template <int Dim>
Vec<Dim> ProbeSampler<Dim>::pressure_force(const ParticleSystem<Dim>& ps, std::int32_t body) const {
  // Pair form: the body's particles j (wall, dummy or solid) push fluid particle i with
  //   f_ij = -V_i (d/n0) (p_i + p_j) r_ij w_ij / r^2,  r_ij = x_j - x_i,  V_i = l0^d,
  // and the body receives -f_ij. On a regular lattice this sums exactly to p A for a uniform p
  // (the lattice identity (d/n0) sum_j r_y^2 w / r^2 = 1), corners included.
  const auto x = ps[ps.position];
  const auto p = ps[ps.pressure];
  const auto b = ps[ps.body];
  const Range fluid = ps.range(Kind::Fluid);
  std::vector<Index> index;  // fluid first, then the body's particles
  for (Index i = fluid.begin; i < fluid.end; ++i) index.push_back(i);
  const auto n_fluid = static_cast<Index>(index.size());
  for (Index i = 0; i < ps.size(); ++i)
    if (!fluid.contains(i) && b[i] == body) index.push_back(i);
  std::vector<Vec<Dim>> xs(index.size());
  for (std::size_t m = 0; m < index.size(); ++m) xs[m] = x[index[m]];
  CellListSearch<Dim> search;
  NeighborList nl;
  search.build(xs, weight_.re, nl);
  const Real c = std::pow(l0_, Dim) * Dim / n0_;
  return reduce_sum<Vec<Dim>>(0, n_fluid, Vec<Dim>::Zero(), [&](Index m) -> Vec<Dim> {
    Vec<Dim> f = Vec<Dim>::Zero();
    const Real pi = p[index[m]];
    for (const Index q : nl[m]) {
      if (q < n_fluid) continue;
      const Vec<Dim> rij = xs[q] - xs[m];
      const Real r2 = rij.squaredNorm();
      f += (c * (pi + p[index[q]]) * weight_.value(std::sqrt(r2)) / r2) * rij;  // = -f_ij: on the body
    }
    return f;
  });
}

template <int Dim>
std::vector<ProbeTable::Column> ProbeSampler<Dim>::columns() const {
  std::vector<ProbeTable::Column> cols;
  static constexpr const char* axis[] = {"_x", "_y", "_z"};
  for (const Probe& p : probes_) {
    switch (p.spec.quantity) {
      case ProbeSpec::Quantity::Pressure: cols.push_back({p.spec.name, "Pa"}); break;
      case ProbeSpec::Quantity::Velocity:
        for (int d = 0; d < Dim; ++d) cols.push_back({p.spec.name + axis[d], "m/s"});
        break;
      case ProbeSpec::Quantity::FrontX: cols.push_back({p.spec.name, "m"}); break;
      case ProbeSpec::Quantity::Displacement:
        for (int d = 0; d < Dim; ++d) cols.push_back({p.spec.name + axis[d], "m"});
        break;
      case ProbeSpec::Quantity::Force:
        for (int d = 0; d < Dim; ++d) cols.push_back({p.spec.name + axis[d], Dim == 2 ? "N/m" : "N"});
        break;
      default:
        throw std::invalid_argument("probe '" + p.spec.name + "': this quantity needs the solid model, not available yet");
    }
  }
  return cols;
}

template <int Dim>
std::vector<Real> ProbeSampler<Dim>::sample(const ParticleSystem<Dim>& ps) const {
  const auto x = ps[ps.position];
  const auto u = ps[ps.velocity];
  const auto p = ps[ps.pressure];
  const Range fluid = ps.range(Kind::Fluid);
  const Range wall = ps.range(Kind::Wall);
  std::vector<Real> out;
  for (const Probe& pr : probes_) {
    const Real r2 = pr.radius * pr.radius;
    auto near = [&](Index i) { return (x[i] - pr.position).squaredNorm() < r2; };
    switch (pr.spec.quantity) {
      case ProbeSpec::Quantity::Pressure: {
        // Mean over fluid and wall particles in range; a probe with nobody in range reads 0 (dry
        // sensor). One reduction per range accumulates (sum of p, count) together.
        using SumCount = Eigen::Matrix<Real, 2, 1>;
        SumCount acc = SumCount::Zero();
        for (Range r : {fluid, wall})
          acc += reduce_sum<SumCount>(r.begin, r.end, SumCount::Zero(), [&](Index i) -> SumCount {
            return near(i) ? SumCount(p[i], 1.0) : SumCount::Zero();
          });
        out.push_back(acc[1] > 0 ? acc[0] / acc[1] : 0.0);
        break;
      }
      case ProbeSpec::Quantity::Velocity: {
        // (sum of u, count) in one reduction.
        using SumCount = Eigen::Matrix<Real, Dim + 1, 1>;
        const SumCount acc = reduce_sum<SumCount>(fluid.begin, fluid.end, SumCount::Zero(), [&](Index i) -> SumCount {
          SumCount v = SumCount::Zero();
          if (near(i)) {
            v.template head<Dim>() = u[i];
            v[Dim] = 1;
          }
          return v;
        });
        for (int d = 0; d < Dim; ++d) out.push_back(acc[Dim] > 0 ? acc[d] / acc[Dim] : 0.0);
        break;
      }
      case ProbeSpec::Quantity::FrontX: {
        // Surge front: the largest x among fluid particles in the height band |y - y_probe| < radius.
        const int up = Dim - 1;
        const Real lowest = -std::numeric_limits<Real>::infinity();
        const Real front = reduce_max(fluid.begin, fluid.end, [&](Index i) {
          return std::abs(x[i][up] - pr.position[up]) < pr.radius ? x[i][0] : lowest;
        });
        out.push_back(std::isfinite(front) ? front : 0.0);
        break;
      }
      case ProbeSpec::Quantity::Force: {
        const Vec<Dim> f = pressure_force(ps, pr.body);
        for (int d = 0; d < Dim; ++d) out.push_back(f[d]);
        break;
      }
      case ProbeSpec::Quantity::Displacement: {
        // Mean x - X of the solid particles whose reference (t = 0) position X lies within radius_m
        // of the probe point: a material point, wherever the body has moved. The reference
        // positions are the solid model's field; without it the probe reads 0.
        const int f = ps.fields().find("solid_reference_position");
        using SumCount = Eigen::Matrix<Real, Dim + 1, 1>;
        SumCount acc = SumCount::Zero();
        if (f >= 0) {
          const auto X = ps[ps.fields().template handle<Vec<Dim>>("solid_reference_position")];
          const Range solid = ps.range(Kind::Solid);
          acc = reduce_sum<SumCount>(solid.begin, solid.end, SumCount::Zero(), [&](Index i) -> SumCount {
            SumCount v = SumCount::Zero();
            if ((X[i] - pr.position).squaredNorm() < r2) {
              v.template head<Dim>() = x[i] - X[i];
              v[Dim] = 1;
            }
            return v;
          });
        }
        for (int d = 0; d < Dim; ++d) out.push_back(acc[Dim] > 0 ? acc[d] / acc[Dim] : 0.0);
        break;
      }
      default: break;
    }
  }
  return out;
}

template class ProbeSampler<2>;
template class ProbeSampler<3>;

}  // namespace mpsfsi

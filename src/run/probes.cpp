// SPDX-License-Identifier: MIT
#include "run/probes.hpp"

#include "core/parallel.hpp"
#include "run/build_particles.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace mpsfsi {

template <int Dim>
ProbeSampler<Dim>::ProbeSampler(const Scene& scene) {
  for (const ProbeSpec& p : scene.probes) {
    const Real r = p.radius_m > 0 ? p.radius_m : 1.5 * scene.particle_spacing_m;
    probes_.push_back(Probe{p, to_vec<Dim>(p.position_m), r});
  }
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
      default: break;
    }
  }
  return out;
}

template class ProbeSampler<2>;
template class ProbeSampler<3>;

}  // namespace mpsfsi

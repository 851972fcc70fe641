// SPDX-License-Identifier: MIT
#include "run/probes.hpp"

#include "run/build_particles.hpp"

#include <algorithm>
#include <stdexcept>

namespace mpsfsi {

template <int Dim>
ProbeSampler<Dim>::ProbeSampler(const Scene& scene) {
  for (const ProbeSpec& p : scene.probes) {
    const Real r = p.radius_m > 0 ? p.radius_m : 1.5 * scene.particle_spacing_m;
    std::int32_t body = -1;
    for (std::size_t b = 0; b < scene.bodies.size(); ++b)
      if (scene.bodies[b].name == p.body) body = static_cast<std::int32_t>(b);
    if (!p.body.empty() && body < 0)
      throw std::invalid_argument("probe '" + p.name + "': no body named '" + p.body + "'");
    const bool solid_body = body >= 0 && scene.bodies[static_cast<std::size_t>(body)].kind == BodyKind::Solid;
    kinds_.push_back(make_probe_kind<Dim>(
        ProbeSetup<Dim>{scene, p, to_vec<Dim>(p.position_m), r, body, solid_body, periodic_axes(scene)}));
  }
}

template <int Dim>
void ProbeSampler<Dim>::bind(const ParticleSystem<Dim>& ps) {
  for (auto& k : kinds_) k->bind(ps);
  bound_ = true;
}

template <int Dim>
void ProbeSampler<Dim>::require_bound() const {
  // An unbound kind has no field handles and would read 0 without a word.
  if (!bound_ && !kinds_.empty())
    throw std::logic_error("ProbeSampler: bind() to the particle system before sampling");
}

template <int Dim>
std::vector<ProbeTable::Column> ProbeSampler<Dim>::columns() const {
  std::vector<ProbeTable::Column> cols;
  for (const auto& k : kinds_) {
    const auto c = k->columns();
    cols.insert(cols.end(), c.begin(), c.end());
  }
  return cols;
}

template <int Dim>
std::vector<Real> ProbeSampler<Dim>::sample(const ParticleSystem<Dim>& ps, Real time_s) const {
  require_bound();
  std::vector<Real> out;
  for (const auto& k : kinds_) k->sample(ps, time_s, out);
  return out;
}

template <int Dim>
void ProbeSampler<Dim>::accumulate(const ParticleSystem<Dim>& ps, Real dt_s) {
  require_bound();
  for (auto& k : kinds_)
    if (k->needs().accumulator) k->accumulate(ps, dt_s);
}

template <int Dim>
std::map<std::string, Real> ProbeSampler<Dim>::accumulators() const {
  std::map<std::string, Real> out;
  for (const auto& k : kinds_)
    if (k->needs().accumulator) k->save_state(out);
  return out;
}

template <int Dim>
void ProbeSampler<Dim>::restore_accumulators(const std::map<std::string, Real>& values) {
  for (auto& k : kinds_)
    if (k->needs().accumulator) k->restore_state(values);
}

template <int Dim>
bool ProbeSampler<Dim>::needs_strain() const {
  return std::any_of(kinds_.begin(), kinds_.end(), [](const auto& k) { return k->needs().strain_output; });
}

template <int Dim>
std::vector<std::string> ProbeSampler<Dim>::empty_material_probes(const ParticleSystem<Dim>& ps) const {
  require_bound();
  std::vector<std::string> empty;
  for (const auto& k : kinds_)
    if (k->misses_material_point(ps)) empty.push_back(k->spec().name);
  return empty;
}

template class ProbeSampler<2>;
template class ProbeSampler<3>;

}  // namespace mpsfsi

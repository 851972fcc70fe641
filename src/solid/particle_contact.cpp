// SPDX-License-Identifier: MIT
#include "solid/particle_contact.hpp"

#include "core/cell_list_search.hpp"
#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

namespace mpsfsi {

template <int Dim>
ParticleContact<Dim>::ParticleContact(ContactParams params, std::vector<ContactMaterial> materials, Real l0)
    : params_(params), materials_(std::move(materials)), l0_(l0), reach_(std::sqrt(1 + (Dim - 1) * kContactPatchReach * kContactPatchReach) * l0), skin_(0.3 * l0) {
  params_.validate();
  if (!(l0_ > 0)) throw std::invalid_argument("contact: particle spacing must be > 0");
  for (const ContactMaterial& m : materials_)
    if (!(m.youngs_modulus_pa > 0) || !(m.poisson_ratio > -1 && m.poisson_ratio < 0.5))
      throw std::invalid_argument("contact: a material needs E > 0 and -1 < nu < 0.5");
  alpha_ = restitution_damping(params_.restitution);
}

template <int Dim>
void ParticleContact<Dim>::set_participants(std::vector<Participant> p) {
  for (const Participant& q : p)
    if (q.material < 0 || static_cast<std::size_t>(q.material) >= materials_.size())
      throw std::invalid_argument("contact: a participant has no material");
  parts_ = std::move(p);
  moving_.clear();
  for (std::size_t k = 0; k < parts_.size(); ++k)
    if (parts_[k].moves) moving_.push_back(static_cast<std::uint32_t>(k));
  have_pairs_ = false;
}

template <int Dim>
std::vector<Vec<Dim>> ParticleContact<Dim>::surface_normals(std::span<const VecD> points,
                                                            std::span<const std::int64_t> order_key,
                                                            std::span<const Index> which, Real l0) {
  std::vector<VecD> n(which.size(), VecD::Zero());
  if (points.empty() || which.empty()) return n;
  const Real re = 2.1 * l0;
  CellListSearch<Dim> search;
  NeighborList nl;
  search.build(points, re, nl);
  for_each_index(0, static_cast<Index>(which.size()), [&](Index w) {
    const Index k = which[static_cast<std::size_t>(w)];
    std::vector<Index> nb(nl[k].begin(), nl[k].end());
    std::sort(nb.begin(), nb.end(), [&](Index a, Index b) { return order_key[a] < order_key[b]; });
    VecD s = VecD::Zero();
    for (Index j : nb) {
      const VecD d = points[k] - points[j];
      s += (1 - d.norm() / re) * d;
    }
    if (!(s.norm() >= 0.5 * l0)) return;
    // a face: one lattice axis dominates; the normal is that axis (edges and corners: none)
    const VecD u = s.normalized();
    Index axis = 0;
    for (int d = 1; d < Dim; ++d)
      if (std::abs(u[d]) > std::abs(u[static_cast<int>(axis)])) axis = static_cast<Index>(d);
    if (std::abs(u[static_cast<int>(axis)]) < 0.9) return;
    VecD face = VecD::Zero();
    face[static_cast<int>(axis)] = u[static_cast<int>(axis)] > 0 ? 1 : -1;
    n[static_cast<std::size_t>(w)] = face;
  });
  return n;
}

template <int Dim>
bool ParticleContact<Dim>::needs_rebuild(std::span<const VecD> x) const {
  if (!have_pairs_) return true;
  const Real lim2 = 0.25 * skin_ * skin_;
  const Real worst = reduce_max(0, static_cast<Index>(moving_.size()), [&](Index m) {
    const std::uint32_t k = moving_[m];
    return (x[parts_[k].index] - built_at_[k]).squaredNorm();
  }, 0.0);
  return worst > lim2;
}

template <int Dim>
void ParticleContact<Dim>::build_pairs(std::span<const VecD> x) {
  const std::size_t n = parts_.size();
  built_at_.resize(n);
  for (std::size_t k = 0; k < n; ++k) built_at_[k] = x[parts_[k].index];
  std::vector<VecD> pts = built_at_;
  if (periodic_.any())
    for (VecD& p : pts) p = periodic_.wrap<Dim>(p);
  CellListSearch<Dim> search;
  search.set_periodic(periodic_);
  NeighborList nl;
  search.build(pts, reach_ + skin_, nl);
  pairs_.clear();
  for (std::size_t a = 0; a < n; ++a) {
    const Participant& pa = parts_[a];
    for (Index bi : nl[static_cast<Index>(a)]) {
      const Participant& pb = parts_[static_cast<std::size_t>(bi)];
      if (!(pa.id < pb.id) || pa.body == pb.body) continue;  // each pair once; never within a body
      if (pa.group == kKinematic && pb.group == kKinematic) continue;
      pairs_.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(bi)});
    }
  }
  have_pairs_ = true;
  ++builds_;
}

template <int Dim>
typename ParticleContact<Dim>::Geometry ParticleContact<Dim>::geometry(const Participant& a, const Participant& b,
                                                                       const VecD& xa, const VecD& xb,
                                                                       std::span<const Frame> frames) const {
  Geometry g;
  const VecD r = periodic_.any() ? periodic_.minimum_image<Dim>(VecD(xa - xb)) : VecD(xa - xb);  // from b to a
  const Real d = r.norm();
  g.separation = r;
  if (!(d > 0) || d >= reach_ + skin_) return g;
  auto world = [&](const Participant& p, MatD& R) {
    R = p.frame >= 0 ? frames[static_cast<std::size_t>(p.frame)].rotation : MatD::Identity();
    return VecD(R * p.normal);
  };
  MatD Ra, Rb;
  const VecD na = world(a, Ra), nb = world(b, Rb);
  // The plane side: a face particle with the other's centre at least l0/2 in front of its own (at or
  // beyond its surface: the plane's overlap stays below l0/2). Where both qualify: a kinematic one
  // (a wall), else the one whose normal faces the other better by more than round-off, else b (a
  // choice that flipped with the round-off of a rotation would give mirror pairs different sides).
  const Real sb = nb.dot(r), sa = -na.dot(r);
  const bool face_b = b.normal.squaredNorm() > 0 && sb >= 0.5 * l0_;
  const bool face_a = a.normal.squaredNorm() > 0 && sa >= 0.5 * l0_;
  if (face_a || face_b) {
    bool plane_b = face_b;
    if (face_a && face_b) {
      if (a.group == kKinematic) plane_b = false;
      else if (b.group == kKinematic) plane_b = true;
      else plane_b = !(sa > sb + 1e-9 * l0_);
    }
    const VecD n = plane_b ? nb : VecD(-na);  // from b's surface towards a
    const MatD& R = plane_b ? Rb : Ra;
    const Real s = r.dot(n);
    const VecD t = R.transpose() * (r - s * n);  // the offset along the surface, in its lattice frame
    // phi = prod over the face's own axes (the normal's axis has t = 0 and no factor)
    const VecD n_frame = R.transpose() * n;
    Real phi = 1;
    VecD hat = VecD::Ones(), slope = VecD::Zero();
    for (int k = 0; k < Dim; ++k) {
      if (std::abs(n_frame[k]) > 0.5) continue;  // the normal's axis
      hat[k] = contact_hat(t[k] / l0_);
      slope[k] = contact_hat_slope(t[k] / l0_) / l0_;
      phi *= hat[k];
    }
    // d phi / dr: t = R^T (r - (r.n) n)
    VecD grad = VecD::Zero();
    for (int k = 0; k < Dim; ++k) {
      if (std::abs(n_frame[k]) > 0.5) continue;
      Real others = 1;
      for (int j = 0; j < Dim; ++j)
        if (j != k) others *= hat[j];
      grad[k] = slope[k] * others;
    }
    g.overlap_m = l0_ - s;
    g.weight = phi;
    g.weight_gradient = R * grad;
    g.radius_m = 0.5 * l0_;
    g.normal = n;
    g.plane = plane_b ? 2 : 1;
  } else {
    g.overlap_m = l0_ - d;
    g.weight = 1;
    g.radius_m = 0.25 * l0_;
    g.normal = r / d;
  }
  return g;
}

template <int Dim>
typename ParticleContact<Dim>::Totals ParticleContact<Dim>::evaluate(std::span<const VecD> x, std::span<const VecD> v,
                                                                     std::span<const Frame> frames, Real history_dt,
                                                                     std::vector<VecD>& force, std::vector<Angular>& torque) {
  Totals tot;
  force.assign(parts_.size(), VecD::Zero());
  if constexpr (Dim == 2) {
    torque.assign(parts_.size(), 0.0);
  } else {
    torque.assign(parts_.size(), Vec<3>::Zero());
  }
  if (parts_.empty()) return tot;
  if (needs_rebuild(x)) build_pairs(x);
  // 1. geometry of every listed pair
  geom_.resize(pairs_.size());
  for_each_index(0, static_cast<Index>(pairs_.size()), [&](Index p) {
    const Pair& q = pairs_[static_cast<std::size_t>(p)];
    const Participant& a = parts_[q.a];
    const Participant& b = parts_[q.b];
    geom_[static_cast<std::size_t>(p)] = geometry(a, b, x[a.index], x[b.index], frames);
  });
  // 2. the touching pairs in the order of their ids
  std::vector<std::uint32_t> touching;
  for (std::size_t p = 0; p < pairs_.size(); ++p)
    if (geom_[p].overlap_m > 0 && geom_[p].weight > 0) touching.push_back(static_cast<std::uint32_t>(p));
  auto key = [&](std::uint32_t p) { return std::pair(parts_[pairs_[p].a].id, parts_[pairs_[p].b].id); };
  std::sort(touching.begin(), touching.end(), [&](std::uint32_t p, std::uint32_t q) { return key(p) < key(q); });
  // 3. N = sum phi per pair of bodies (a rigid body, an elastic particle, the walls)
  auto group_of = [&](const Participant& p) { return p.group == -2 ? std::int64_t{1} << 40 | p.id : p.group; };
  auto body_pair = [&](std::uint32_t p) {
    const std::int64_t ga = group_of(parts_[pairs_[p].a]), gb = group_of(parts_[pairs_[p].b]);
    return std::pair(std::min(ga, gb), std::max(ga, gb));
  };
  std::map<std::pair<std::int64_t, std::int64_t>, Real> count;
  for (std::uint32_t p : touching) count[body_pair(p)] += geom_[p].weight;
  // 4. the forces
  auto mass_of = [&](const Participant& p) {
    if (p.group == kKinematic) return std::numeric_limits<Real>::infinity();
    if (p.group >= 0) return frames[static_cast<std::size_t>(p.group)].mass_kg;
    return p.mass_kg;
  };
  const Real span = Dim == 2 ? 1 / l0_ : 1;  // 2D: a slab of spheres one l0 thick, per metre
  std::vector<History> next;
  next.reserve(touching.size());
  auto h = history_.begin();
  for (std::uint32_t p : touching) {
    const Participant& a = parts_[pairs_[p].a];
    const Participant& b = parts_[pairs_[p].b];
    const Geometry& g = geom_[p];
    const ContactMaterial& ma = materials_[static_cast<std::size_t>(a.material)];
    const ContactMaterial& mb = materials_[static_cast<std::size_t>(b.material)];
    const Real Ma = mass_of(a), Mb = mass_of(b);
    const Real m_star = std::isinf(Ma) ? Mb : std::isinf(Mb) ? Ma : Ma * Mb / (Ma + Mb);
    ContactPairInput in;
    in.overlap_m = g.overlap_m;
    in.stiffness = 4.0 / 3.0 * effective_youngs_modulus_pa(ma, mb) * std::sqrt(g.radius_m) * g.weight * span;
    in.shear_stiffness = 8 * effective_shear_modulus_pa(ma, mb) * std::sqrt(g.radius_m) * g.weight * span;
    in.pair_mass_kg = m_star * g.weight / count[body_pair(p)];
    in.alpha = alpha_;
    in.friction = params_.friction_coefficient;
    const VecD vr = v[a.index] - v[b.index];
    const Real vn = vr.dot(g.normal);
    const VecD vt = vr - vn * g.normal;
    // the stored tangential displacement of this pair (both lists sorted by the ids)
    const std::pair<std::int64_t, std::int64_t> k{a.id, b.id};
    while (h != history_.end() && std::pair(h->id_a, h->id_b) < k) ++h;
    VecD xi = VecD::Zero();
    if (h != history_.end() && h->id_a == a.id && h->id_b == b.id) xi = h->xi;
    if (in.friction > 0) {
      xi -= xi.dot(g.normal) * g.normal;  // onto the current tangent plane
      xi += history_dt * vt;
    }
    VecD ft;
    const ContactPairForce f = contact_pair_force<Dim>(in, vn, vt, xi, ft);
    VecD F = f.normal_n * g.normal + ft;
    if (g.plane != 0) F -= (0.4 * in.stiffness / g.weight * g.overlap_m * g.overlap_m * std::sqrt(g.overlap_m)) * g.weight_gradient;
    force[pairs_[p].a] += F;
    force[pairs_[p].b] -= F;
    // the plane side takes its force at the other particle's centre
    const VecD& r = g.separation;
    if (g.plane == 2) torque[pairs_[p].b] += RigidBody<Dim>::cross(r, VecD(-F));
    if (g.plane == 1) torque[pairs_[p].a] += RigidBody<Dim>::cross(VecD(-r), F);
    tot.elastic_energy_j += f.elastic_energy_j;
    ++tot.touching_pairs;
    if (f.slipping) ++tot.slipping_pairs;
    tot.max_overlap_m = std::max(tot.max_overlap_m, g.overlap_m);
    if (in.friction > 0 && f.normal_n > 0) next.push_back({a.id, b.id, xi});
  }
  if (history_dt > 0) history_ = std::move(next);
  return tot;
}

template <int Dim>
Real ParticleContact<Dim>::stable_dt(Real max_speed_m_s, Real gravity_m_s2) const {
  // the stiffest pair of materials that can meet: a moving participant's with any other's
  Real m = std::numeric_limits<Real>::infinity(), E = 0;
  std::vector<bool> used(materials_.size(), false), moving(materials_.size(), false);
  for (const Participant& p : parts_) {
    used[static_cast<std::size_t>(p.material)] = true;
    if (p.group == kKinematic) continue;
    moving[static_cast<std::size_t>(p.material)] = true;
    m = std::min(m, p.mass_kg);
  }
  if (!std::isfinite(m)) return std::numeric_limits<Real>::infinity();
  for (std::size_t i = 0; i < materials_.size(); ++i)
    for (std::size_t j = 0; j < materials_.size(); ++j)
      if (moving[i] && used[j]) E = std::max(E, effective_youngs_modulus_pa(materials_[i], materials_[j]));
  const Real span = Dim == 2 ? 1 / l0_ : 1;
  const Real K = 4.0 / 3.0 * E * std::sqrt(0.5 * l0_) * span;
  const Real speed = std::max(2 * max_speed_m_s, std::sqrt(2 * std::abs(gravity_m_s2) * l0_));
  if (!(speed > 0)) return std::numeric_limits<Real>::infinity();
  return hertz_contact_time_s(m, K, speed) / params_.steps_per_contact;
}

template class ParticleContact<2>;
template class ParticleContact<3>;

}  // namespace mpsfsi

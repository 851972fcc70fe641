// SPDX-License-Identifier: MIT
#include "solid/elastic_solid.hpp"

#include "core/lattice.hpp"
#include "core/mps_operators.hpp"
#include "core/parallel.hpp"
#include "solid/deformation_gradient.hpp"
#include "solid/hourglass_control.hpp"
#include "solid/internal_force.hpp"
#include "solid/stable_time_step.hpp"
#include "solid/stress_measures.hpp"
#include "solid/velocity_gradient.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mpsfsi {

template <int Dim>
ElasticSolid<Dim>::ElasticSolid(ParticleSystem<Dim>& particles, SolidParams params,
                                std::vector<std::optional<SolidMaterial>> materials, Real l0)
    : ps_(particles), params_(params), materials_(std::move(materials)), l0_(l0) {
  params_.validate();
  if (!(l0_ > 0)) throw std::invalid_argument("particle spacing must be > 0");
  // Each body's law prepared once for the integrated model (3D, 2D plane strain or stress).
  models_.resize(materials_.size());
  for (std::size_t b = 0; b < materials_.size(); ++b) {
    if (!materials_[b]) continue;
    models_[b] = material_model(*materials_[b], Dim, params_.plane_model);
    max_wave_speed_ = std::max(max_wave_speed_, dilatational_wave_speed(*models_[b], materials_[b]->density_kg_m3));
  }
  const Weight w{params_.weight, params_.influence_radius_l0 * l0_};
  n0_lattice_ = lattice_reference_density<Dim>(l0_, w).n0;
  auto& f = ps_.fields();
  const VecD zero = VecD::Zero();
  const MatD zero_m = MatD::Zero();
  reference_position_ = f.template add<VecD>(
      {"solid_reference_position", "m", false, true, "solid: reference (t = 0) position X"}, zero);
  external_force_ = f.template add<VecD>(
      {"solid_external_force", "N", false, true, "solid: external (coupling) force, held fixed over the sub-steps"}, zero);
  load_force_ = f.template add<VecD>({"solid_load_force", "N", false, true, "solid: applied load at full ramp"}, zero);
  displacement_ = f.template add<VecD>({"displacement", "m", true, false, "solid: displacement x - X"}, zero);
  cauchy_stress_ = f.template add<MatD>(
      {"cauchy_stress", "Pa", true, false, "solid: Cauchy stress P F^T / det F (in-plane part in 2D)"}, zero_m);
  von_mises_ = f.template add<Real>({"von_mises_stress", "Pa", true, false, "solid: von Mises stress"}, 0.0);
  strain_ = f.template add<MatD>(
      {"green_lagrange_strain", "1", true, false, "solid: Green-Lagrange strain (F^T F - I) / 2"}, zero_m);
  if constexpr (Dim == 2) {
    spin_ = f.template add<Spin>({"spin", "rad/s", true, false, "solid: spin (dv_y/dx - dv_x/dy) / 2"}, 0.0);
  } else {
    spin_ = f.template add<Spin>(
        {"spin", "rad/s", true, false, "solid: spin, axial vector of the skew velocity gradient"}, Vec<3>::Zero());
  }
  constraint_ = f.template add<std::uint8_t>(
      {"solid_constraint", "1", true, true, "solid: 0 free, else the index + 1 of its clamp / prescribed set"}, 0);
}

template <int Dim>
const SolidMaterial& ElasticSolid<Dim>::material_of(std::int32_t body) const {
  const auto b = static_cast<std::size_t>(body);
  if (body < 0 || b >= materials_.size() || !materials_[b])
    throw std::invalid_argument("solid particle of body " + std::to_string(body) + " has no material");
  return *materials_[b];
}

template <int Dim>
void ElasticSolid<Dim>::initialize() {
  const Range s = ps_.range(Kind::Solid);
  auto X = ps_[reference_position_];
  const auto x = ps_[ps_.position];
  for (Index i = s.begin; i < s.end; ++i) X[i] = x[i];
  build_local_data();
  time_s_ = 0;
  substeps_ = 0;
  external_work_j_ = 0;
  constraint_work_j_ = 0;
  load_work_j_ = 0;
  contact_work_j_ = 0;
  initialized_ = true;
}

template <int Dim>
void ElasticSolid<Dim>::build_local_data() {
  const Range s = ps_.range(Kind::Solid);
  const Weight w{params_.weight, params_.influence_radius_l0 * l0_};
  ref_ = build_solid_reference<Dim>(ps_[reference_position_], ps_[ps_.body], ps_[ps_.id], s, l0_, w, 1e-6, periodic_);
  const Index n = s.size();
  model_.resize(n);
  inv_mass_.resize(n);
  kappa_volume_.resize(n);
  work_.assign(n, 0.0);
  F_.assign(n, MatD::Identity());
  M_.assign(n, MatD::Zero());
  internal_force_.assign(n, VecD::Zero());
  contact_force_.assign(n, VecD::Zero());
  contact_torque_.assign(n, RigidBody<Dim>::zero_angular());
  contact_scratch_old_.assign(n, VecD::Zero());
  contact_dx_.assign(n, VecD::Zero());
  const auto body = ps_[ps_.body];
  for (Index k = 0; k < n; ++k) {
    const std::int32_t b = body[s.begin + k];
    const SolidMaterial& m = material_of(b);
    model_[k] = *models_[static_cast<std::size_t>(b)];
    inv_mass_[k] = 1.0 / (m.density_kg_m3 * ref_.volume_m3);
    kappa_volume_[k] = params_.hourglass_coefficient * youngs_modulus_pa(m) / n0_lattice_ * ref_.volume_m3;
  }
}

template <int Dim>
void ElasticSolid<Dim>::ensure_reference() {
  if (!initialized_) throw std::logic_error("ElasticSolid: initialize() was not called");
  const Range s = ps_.range(Kind::Solid);
  bool same = s.begin == ref_.solid.begin && s.end == ref_.solid.end;
  if (same) {
    const auto id = ps_[ps_.id];
    same = reduce_max(0, s.size(), [&](Index k) { return id[s.begin + k] == ref_.ids[k] ? 0.0 : 1.0; }, 0.0) == 0;
  }
  if (same) return;
  for (Real wk : work_) external_work_j_ += wk;
  build_local_data();  // the particles were reordered: rebuild from the reference positions
  if (contact_) build_contact_participants();
}

template <int Dim>
Real ElasticSolid<Dim>::particle_mass(Index i) const {
  return mpsfsi::particle_mass<Dim>(material_of(ps_[ps_.body][i]).density_kg_m3, l0_);
}

template <int Dim>
Index ElasticSolid<Dim>::mark(const Selector& select, std::uint8_t value) {
  if (!initialized_) throw std::logic_error("ElasticSolid: initialize() before adding constraints");
  const Range s = ps_.range(Kind::Solid);
  const auto X = ps_[reference_position_];
  const auto body = ps_[ps_.body];
  auto c = ps_[constraint_];
  auto x = ps_[ps_.position];
  auto v = ps_[ps_.velocity];
  Index count = 0;
  for (Index i = s.begin; i < s.end; ++i) {
    if (!select(X[i], body[i])) continue;
    if (c[i] != 0 && c[i] != value)
      throw std::invalid_argument("a solid particle at reference position (" + std::to_string(X[i][0]) + ", " +
                                  std::to_string(X[i][1]) + ") m lies in two constraint sets: expected regions that do "
                                  "not overlap");
    c[i] = value;
    ++count;
    if (constraint_sets_[value - 1].type == SolidConstraint::Clamped) {
      x[i] = X[i];
      v[i] = VecD::Zero();
    } else if (constraint_sets_[value - 1].type == SolidConstraint::PrescribedVelocity) {
      v[i] = constraint_sets_[value - 1].velocity(time_s_);
    }  // Rigid: x and v stay; make_rigid fits the body to them
  }
  return count;
}

template <int Dim>
Index ElasticSolid<Dim>::clamp(const Selector& select) {
  if (constraint_sets_.size() >= 255) throw std::invalid_argument("at most 255 solid constraint sets");
  constraint_sets_.push_back({SolidConstraint::Clamped, {}});
  const Index n = mark(select, static_cast<std::uint8_t>(constraint_sets_.size()));
  all_constrained_ = all_constrained();
  return n;
}

template <int Dim>
Index ElasticSolid<Dim>::prescribe_velocity(const Selector& select, VelocityOfTime velocity) {
  if (constraint_sets_.size() >= 255) throw std::invalid_argument("at most 255 solid constraint sets");
  if (!velocity) throw std::invalid_argument("prescribe_velocity: no velocity function");
  constraint_sets_.push_back({SolidConstraint::PrescribedVelocity, std::move(velocity)});
  const Index n = mark(select, static_cast<std::uint8_t>(constraint_sets_.size()));
  all_constrained_ = all_constrained();
  return n;
}

template <int Dim>
Index ElasticSolid<Dim>::make_rigid(const Selector& select, const std::array<bool, Dim>& locked_translation,
                                    bool locked_rotation) {
  if (constraint_sets_.size() >= 255) throw std::invalid_argument("at most 255 solid constraint sets");
  constraint_sets_.push_back({SolidConstraint::Rigid, {}, static_cast<int>(rigid_.size())});
  const auto value = static_cast<std::uint8_t>(constraint_sets_.size());
  const Index n = mark(select, value);
  if (n == 0) {
    constraint_sets_.pop_back();
    return 0;
  }
  const Range s = ps_.range(Kind::Solid);
  const auto con = ps_[constraint_];
  const auto X = ps_[reference_position_];
  const auto x = ps_[ps_.position];
  auto v = ps_[ps_.velocity];
  std::vector<Real> m;
  std::vector<VecD> Xb, xb, vb;
  for (Index i = s.begin; i < s.end; ++i) {
    if (con[i] != value) continue;
    m.push_back(1.0 / inv_mass_[i - s.begin]);
    Xb.push_back(X[i]);
    xb.push_back(x[i]);
    vb.push_back(v[i]);
  }
  rigid_.push_back(RigidBody<Dim>::from_particles(m, Xb, xb, vb, l0_));
  rigid_.back().lock(locked_translation, locked_rotation);
  // The particles move with the body from here on: their velocities are the rigid field's.
  const RigidBody<Dim>& body = rigid_.back();
  const auto omega = body.angular_velocity();
  for (Index i = s.begin; i < s.end; ++i)
    if (con[i] == value) v[i] = body.velocity_at(x[i], omega);
  all_constrained_ = all_constrained();
  return n;
}

template <int Dim>
void ElasticSolid<Dim>::kick_rigid_bodies(Real dt) {
  const Index N = ref_.size();
  const Index b = ref_.solid.begin;
  const auto x = ps_[ps_.position];
  const auto fe = ps_[external_force_];
  const auto con = ps_[constraint_];
  const VecD g = gravity();
  constexpr int NA = Dim == 2 ? 1 : 3;
  using Acc = Eigen::Matrix<Real, Dim + NA, 1>;
  for (std::size_t q = 0; q < constraint_sets_.size(); ++q) {
    if (constraint_sets_[q].type != SolidConstraint::Rigid) continue;
    RigidBody<Dim>& body = rigid_[static_cast<std::size_t>(constraint_sets_[q].rigid)];
    const VecD c = body.state().centre_m;
    const auto value = static_cast<std::uint8_t>(q + 1);
    // F = sum f_i, T = sum (x_i - c) x f_i, f_i = f_ext,i + m_i g (gather; fixed order: deterministic)
    const Acc a = reduce_sum<Acc>(0, N, Acc::Zero(), [&](Index k) -> Acc {
      const Index i = b + k;
      if (con[i] != value) return Acc::Zero();
      const VecD f = fe[i] + contact_force_[k];  // gravity: M g at the centre, below
      Acc r;
      r.template head<Dim>() = f;
      // the contact's torque about the particle's centre (particle_contact.hpp) is added as it is
      if constexpr (Dim == 2) {
        r[Dim] = RigidBody<Dim>::cross(x[i] - c, f) + contact_torque_[k];
      } else {
        r.template tail<3>() = RigidBody<Dim>::cross(x[i] - c, f) + contact_torque_[k];
      }
      return r;
    });
    const VecD F = a.template head<Dim>() + body.mass_properties().mass_kg * g;  // the body's mass (maybe given)
    if constexpr (Dim == 2) {
      body.kick_with_spring(F, a[Dim], dt);
    } else {
      body.kick_with_spring(F, a.template tail<3>(), dt);
    }
  }
}

template <int Dim>
void ElasticSolid<Dim>::place_rigid_particles(bool count_work) {
  const Index N = ref_.size();
  const Index b = ref_.solid.begin;
  auto x = ps_[ps_.position];
  auto v = ps_[ps_.velocity];
  const auto X = ps_[reference_position_];
  const auto fe = ps_[external_force_];
  const auto con = ps_[constraint_];
  struct Pose {
    MatD R = MatD::Identity();
    typename RigidBody<Dim>::Angular omega = RigidBody<Dim>::zero_angular();
    const RigidBody<Dim>* body = nullptr;
  };
  std::vector<Pose> pose(constraint_sets_.size() + 1);
  for (std::size_t q = 0; q < constraint_sets_.size(); ++q) {
    if (constraint_sets_[q].type != SolidConstraint::Rigid) continue;
    const RigidBody<Dim>& body = rigid_[static_cast<std::size_t>(constraint_sets_[q].rigid)];
    pose[q + 1] = {body.rotation(), body.angular_velocity(), &body};
  }
  for_each_index(0, N, [&](Index k) {
    const Index i = b + k;
    const Pose& p = pose[con[i]];
    if (p.body == nullptr) return;
    const VecD xn = p.body->position_of(X[i], p.R);
    if (count_work) {
      work_[k] += fe[i].dot(xn - x[i]);
      if (contact_) contact_dx_[k] = xn - x[i];
    }
    x[i] = xn;
    v[i] = p.body->velocity_at(xn, p.omega);
  });
}

template <int Dim>
void ElasticSolid<Dim>::enable_contact(const ContactParams& params,
                                       const std::vector<std::optional<ContactMaterial>>& material,
                                       const std::vector<bool>& takes_part) {
  if (!initialized_) throw std::logic_error("ElasticSolid: initialize() before enabling contact");
  std::vector<ContactMaterial> used;
  contact_material_of_body_.assign(takes_part.size(), -1);
  for (std::size_t b = 0; b < takes_part.size(); ++b) {
    if (!takes_part[b]) continue;
    if (b >= material.size() || !material[b])
      throw std::invalid_argument("contact: body " + std::to_string(b) + " takes part but has no material");
    contact_material_of_body_[b] = static_cast<int>(used.size());
    used.push_back(*material[b]);
  }
  contact_takes_part_ = takes_part;
  contact_ = std::make_unique<ParticleContact<Dim>>(params, used, l0_);
  contact_->set_periodic(periodic_);
  build_contact_participants();
}

template <int Dim>
void ElasticSolid<Dim>::build_contact_participants() {
  using Contact = ParticleContact<Dim>;
  const auto body = ps_[ps_.body];
  const auto id = ps_[ps_.id];
  const auto x = ps_[ps_.position];
  const auto X = ps_[reference_position_];
  const auto con = ps_[constraint_];
  auto takes_part = [&](Index i) {
    const auto b = static_cast<std::size_t>(body[i]);
    return b < contact_takes_part_.size() && contact_takes_part_[b];
  };
  std::vector<typename Contact::Participant> parts;
  contact_local_.clear();
  // Solid particles: a rigid body's and the kinematic ones' surface normals from the reference
  // positions of their own body (a rigid body turns them with its rotation).
  const Range s = ps_.range(Kind::Solid);
  std::vector<std::vector<Index>> by_body(contact_takes_part_.size());
  for (Index i = s.begin; i < s.end; ++i)
    if (takes_part(i)) by_body[static_cast<std::size_t>(body[i])].push_back(i);
  for (std::size_t b = 0; b < by_body.size(); ++b) {
    const std::vector<Index>& list = by_body[b];
    if (list.empty()) continue;
    std::vector<VecD> pts;
    std::vector<std::int64_t> keys;
    std::vector<Index> which;
    for (std::size_t k = 0; k < list.size(); ++k) {
      pts.push_back(X[list[k]]);
      keys.push_back(id[list[k]]);
      which.push_back(static_cast<Index>(k));
    }
    const std::vector<VecD> normals = Contact::surface_normals(pts, keys, which, l0_);
    for (std::size_t k = 0; k < list.size(); ++k) {
      const Index i = list[k];
      typename Contact::Participant p;
      p.index = i;
      p.id = id[i];
      p.body = body[i];
      p.material = contact_material_of_body_[b];
      p.mass_kg = 1.0 / inv_mass_[i - s.begin];
      const std::uint8_t c = con[i];
      if (c == 0) {
        p.group = -2;  // elastic: no normal, each particle its own group
      } else if (constraint_sets_[c - 1].type == SolidConstraint::Rigid) {
        p.group = constraint_sets_[c - 1].rigid;
        p.frame = constraint_sets_[c - 1].rigid;
        p.normal = normals[k];
      } else {
        p.group = Contact::kKinematic;
        p.normal = normals[k];
      }
      parts.push_back(p);
      contact_local_.push_back(static_cast<std::ptrdiff_t>(i - s.begin));
    }
  }
  // Wall particles: normals from every wall and dummy particle (the material behind the surface).
  const Range w = ps_.range(Kind::Wall), d = ps_.range(Kind::Dummy);
  std::vector<Index> wall_which;
  for (Index i = w.begin; i < w.end; ++i)
    if (takes_part(i)) wall_which.push_back(i - w.begin);
  if (!wall_which.empty()) {
    std::vector<VecD> pts;
    std::vector<std::int64_t> keys;
    for (Index i = w.begin; i < w.end; ++i) pts.push_back(x[i]), keys.push_back(id[i]);
    for (Index i = d.begin; i < d.end; ++i) pts.push_back(x[i]), keys.push_back(id[i]);
    const std::vector<VecD> normals = Contact::surface_normals(pts, keys, wall_which, l0_);
    for (std::size_t k = 0; k < wall_which.size(); ++k) {
      const Index i = w.begin + wall_which[k];
      typename Contact::Participant p;
      p.index = i;
      p.id = id[i];
      p.body = body[i];
      p.material = contact_material_of_body_[static_cast<std::size_t>(body[i])];
      p.group = Contact::kKinematic;
      p.normal = normals[k];
      p.moves = false;  // wall particles stay where they are
      parts.push_back(p);
      contact_local_.push_back(-1);
    }
  }
  contact_->set_participants(std::move(parts));
}

template <int Dim>
void ElasticSolid<Dim>::compute_contact_forces(Real history_dt) {
  if (!contact_) return;
  contact_frames_.resize(rigid_.size());
  for (std::size_t r = 0; r < rigid_.size(); ++r)
    contact_frames_[r] = {rigid_[r].rotation(), rigid_[r].mass_properties().mass_kg};
  contact_totals_ = contact_->evaluate(ps_[ps_.position], ps_[ps_.velocity], contact_frames_, history_dt,
                                       contact_scratch_, contact_torque_scratch_);
  std::fill(contact_force_.begin(), contact_force_.end(), VecD::Zero());
  std::fill(contact_torque_.begin(), contact_torque_.end(), RigidBody<Dim>::zero_angular());
  contact_body_torque_.assign(rigid_.size(), RigidBody<Dim>::zero_angular());
  const auto con = ps_[constraint_];
  const Index b = ref_.solid.begin;
  for (std::size_t k = 0; k < contact_local_.size(); ++k) {  // the participants only, in a fixed order
    const std::ptrdiff_t l = contact_local_[k];
    if (l < 0) continue;
    const std::uint8_t c = con[b + static_cast<Index>(l)];
    if (!moves_freely(c)) continue;
    contact_force_[static_cast<std::size_t>(l)] = contact_scratch_[k];
    contact_torque_[static_cast<std::size_t>(l)] = contact_torque_scratch_[k];  // used by rigid bodies only
    if (c != 0) contact_body_torque_[static_cast<std::size_t>(constraint_sets_[c - 1].rigid)] += contact_torque_scratch_[k];
  }
}

template <int Dim>
Index ElasticSolid<Dim>::add_load(const Selector& select, const VecD& total_force_n, Real ramp_time_s) {
  if (!initialized_) throw std::logic_error("ElasticSolid: initialize() before adding loads");
  if (!(ramp_time_s >= 0)) throw std::invalid_argument("load ramp time must be >= 0");
  if (have_load_ && ramp_time_s != load_ramp_s_)
    throw std::invalid_argument("every solid load must have the same ramp time");
  const Range s = ps_.range(Kind::Solid);
  const auto X = ps_[reference_position_];
  const auto body = ps_[ps_.body];
  std::vector<Index> chosen;
  for (Index i = s.begin; i < s.end; ++i)
    if (select(X[i], body[i])) chosen.push_back(i);
  if (chosen.empty()) return 0;
  const auto c = ps_[constraint_];
  for (Index i : chosen)
    if (c[i] != 0)
      throw std::invalid_argument("the load region includes clamped or prescribed-velocity particles, which feel no "
                                  "load: expected a region of free particles only (the load would be partly lost)");
  auto L = ps_[load_force_];
  const VecD share = total_force_n / static_cast<Real>(chosen.size());
  for (Index i : chosen) L[i] += share;
  have_load_ = true;
  load_ramp_s_ = ramp_time_s;
  return static_cast<Index>(chosen.size());
}

template <int Dim>
Real ElasticSolid<Dim>::max_speed_m_s() const {
  const Range s = ps_.range(Kind::Solid);
  const auto v = ps_[ps_.velocity];
  return reduce_max(s.begin, s.end, [&](Index i) { return v[i].norm(); }, 0.0);
}

template <int Dim>
Real ElasticSolid<Dim>::stable_dt(Real vmax) const {
  // The rigid bodies' springs (explicit: h <= C_s / omega_n), infinite without one.
  Real spring = std::numeric_limits<Real>::infinity();
  for (const RigidBody<Dim>& body : rigid_) spring = std::min(spring, body.spring_stable_dt(params_.time_step_safety));
  if (contact_) spring = std::min(spring, contact_->stable_dt(vmax, gravity().norm()));  // Hertz's contact time
  if (max_wave_speed_ <= 0 || all_constrained_) return spring;
  if (params_.fixed_substep_dt_s > 0) return std::min(spring, params_.fixed_substep_dt_s);  // the user's, unchecked here
  return std::min(spring, solid_stable_dt(params_.time_step_safety, l0_, max_wave_speed_, vmax));
}

template <int Dim>
bool ElasticSolid<Dim>::all_constrained() const {
  const Range s = ps_.range(Kind::Solid);
  const auto con = ps_[constraint_];
  for (Index i = s.begin; i < s.end; ++i)
    if (con[i] == 0) return false;
  return true;
}

template <int Dim>
void ElasticSolid<Dim>::compute_internal_forces() {
  // A solid whose every particle is clamped or moved kinematically (a rigid body with prescribed
  // motion) needs no internal force: the kicks of constrained particles do not use it, and F stays I.
  if (all_constrained_) return;
  const Index n = ref_.size();
  const Index b = ref_.solid.begin;
  const auto x = ps_[ps_.position];
  const Real V = ref_.volume_m3;
  // F_i, then M_i = V P_i A_i^-1 (per particle).
  for_each_index(0, n, [&](Index k) {
    const MatD F = position_gradient<Dim>(ref_, x, k);
    F_[k] = F;
    M_[k] = internal_force_factor<Dim>(first_piola<Dim>(model_[k], F), ref_.A_inv[k], V);
  });
  // f_i = sum_j g_ij + h_ij (internal_force.hpp, hourglass_control.hpp); gather, no races.
  const bool hourglass = params_.hourglass_coefficient > 0;
  for_each_index(0, n, [&](Index k) {
    const VecD xi = x[b + k];
    const MatD& Mi = M_[k];
    const MatD& Fi = F_[k];
    const Real kVi = kappa_volume_[k];
    VecD f = VecD::Zero();
    for (std::size_t p = ref_.offsets[k]; p < ref_.offsets[k + 1]; ++p) {
      const Index m = ref_.neighbors[p];
      const VecD& Xij = ref_.X_ij[p];
      const Real om = ref_.omega[p];
      f += internal_pair_force<Dim>(Mi, M_[m], Xij, om);
      if (hourglass) f += hourglass_pair_force<Dim>(Fi, F_[m], kVi, kappa_volume_[m], Xij, ref_.separation(xi, x[b + m]), om);
    }
    internal_force_[k] = f;
  });
}

template <int Dim>
SolidStepStats ElasticSolid<Dim>::advance(Real dt) {
  if (!(dt > 0)) throw std::invalid_argument("solid step must be > 0");
  const Real stable = stable_dt();
  const int n = solid_substep_count(dt, stable);
  return advance_substeps(n, dt / n);
}

template <int Dim>
SolidStepStats ElasticSolid<Dim>::advance_substeps(int n, Real h) {
  const auto start = std::chrono::steady_clock::now();
  if (n < 0 || !(h > 0)) throw std::invalid_argument("advance_substeps: need n >= 0 and dt > 0");
  ensure_reference();
  // Forces at the current positions: one evaluation per call on top of one per sub-step, so that
  // positions or external forces changed between calls are always seen.
  compute_internal_forces();
  compute_contact_forces(0);
  const Index N = ref_.size();
  const Index b = ref_.solid.begin;
  auto x = ps_[ps_.position];
  auto v = ps_[ps_.velocity];
  const auto X = ps_[reference_position_];
  const auto fe = ps_[external_force_];
  const auto fl = ps_[load_force_];
  const auto con = ps_[constraint_];
  const VecD g = gravity();
  const Real c = params_.damping_1_s;
  auto ramp = [&](Real t) { return !have_load_ ? 0.0 : load_ramp_s_ > 0 ? std::min(1.0, t / load_ramp_s_) : 1.0; };
  std::vector<VecD> v_half(constraint_sets_.size() + 1, VecD::Zero()), v_end(constraint_sets_.size() + 1, VecD::Zero());
  const bool prescribed = std::any_of(constraint_sets_.begin(), constraint_sets_.end(), [](const ConstraintSet& q) {
    return q.type == SolidConstraint::PrescribedVelocity;
  });
  auto is_prescribed = [&](std::uint8_t cs) {
    return cs != 0 && constraint_sets_[cs - 1].type == SolidConstraint::PrescribedVelocity;
  };

  for (int s = 0; s < n; ++s) {
    const Real t0 = time_s_, th = t0 + 0.5 * h, t1 = t0 + h;
    const Real r0 = ramp(t0), rh = ramp(th), r1 = ramp(t1);
    for (std::size_t q = 0; q < constraint_sets_.size(); ++q) {
      if (constraint_sets_[q].type != SolidConstraint::PrescribedVelocity) continue;
      v_half[q + 1] = constraint_sets_[q].velocity(th);
      v_end[q + 1] = constraint_sets_[q].velocity(t1);
    }
    // Work of the velocity constraints over the sub-step, R . v_half h with
    // R = m (v^{n+1} - v^n) / h - (f_int^n + f_int^{n+1}) / 2 - f_ext - m g: the part at t^n here,
    // the part at t^{n+1} after the force evaluation below (diagnostic; SolidTotals::constraint_work_j).
    if (prescribed)
      constraint_work_j_ += reduce_sum<Real>(0, N, 0.0, [&](Index k) {
        const Index i = b + k;
        if (!is_prescribed(con[i])) return 0.0;
        const Real m = 1.0 / inv_mass_[k];
        return (-m * v[i] - h * (0.5 * internal_force_[k] + fe[i] + m * g)).dot(v_half[con[i]]);
      });
    // Free rigid bodies: kick (dt/2) with the forces at x^n, drift (dt); their particles are placed
    // after the loop below, which leaves them alone.
    std::vector<typename RigidBody<Dim>::Orientation> turned_from;
    if (!rigid_.empty()) {
      kick_rigid_bodies(0.5 * h);
      for (RigidBody<Dim>& body : rigid_) {
        turned_from.push_back(body.state().orientation);
        body.drift(h);
      }
    }
    // kick (dt/2) + drift (dt)
    for_each_index(0, N, [&](Index k) {
      const Index i = b + k;
      const std::uint8_t cs = con[i];
      if (cs == 0) {
        const VecD a = (internal_force_[k] + contact_force_[k] + fe[i] + r0 * fl[i]) * inv_mass_[k] + g - c * v[i];
        v[i] += 0.5 * h * a;
        const VecD dx = h * v[i];
        if (contact_) contact_dx_[k] = dx;
        work_[k] += (fe[i] + rh * fl[i]).dot(dx);
        x[i] += dx;
      } else if (constraint_sets_[cs - 1].type == SolidConstraint::Clamped) {
        v[i] = VecD::Zero();
        x[i] = X[i];
      } else if (constraint_sets_[cs - 1].type == SolidConstraint::Rigid) {
        return;  // place_rigid_particles
      } else {
        v[i] = v_half[cs];
        work_[k] += fe[i].dot(h * v[i]);  // the fluid's work on a particle with prescribed motion
        x[i] += h * v[i];
      }
    });
    if (have_load_)
      load_work_j_ += reduce_sum<Real>(0, N, 0.0, [&](Index k) {
        const Index i = b + k;
        return con[i] == 0 ? rh * fl[i].dot(h * v[i]) : 0.0;  // v = v^{n+1/2} of the free particles
      });
    if (!rigid_.empty()) place_rigid_particles(true);
    time_s_ = t1;
    compute_internal_forces();
    if (contact_) {  // the contact at x^{n+1}; its work over the sub-step by the trapezoidal rule
      std::swap(contact_force_, contact_scratch_old_);
      const std::vector<Spin> torque_before = contact_body_torque_;
      compute_contact_forces(h);
      contact_work_j_ += reduce_sum<Real>(0, N, 0.0, [&](Index k) {
        return moves_freely(con[b + k]) ? 0.5 * (contact_force_[k] + contact_scratch_old_[k]).dot(contact_dx_[k]) : 0.0;
      });
      // the torques' work on the rigid bodies: (T^n + T^{n+1}) / 2 . (the rotation over the sub-step)
      for (std::size_t r = 0; r < rigid_.size(); ++r) {
        const Spin T = 0.5 * (contact_body_torque_[r] + torque_before[r]);
        if constexpr (Dim == 2) {
          contact_work_j_ += T * (rigid_[r].state().orientation - turned_from[r]);
        } else {
          const Eigen::AngleAxis<Real> aa(Eigen::Quaternion<Real>(rigid_[r].state().orientation * turned_from[r].conjugate()));
          contact_work_j_ += T.dot(aa.angle() * aa.axis());
        }
      }
    }
    if (prescribed)
      constraint_work_j_ += reduce_sum<Real>(0, N, 0.0, [&](Index k) {
        const Index i = b + k;
        if (!is_prescribed(con[i])) return 0.0;
        const Real m = 1.0 / inv_mass_[k];
        return (m * v_end[con[i]] - 0.5 * h * internal_force_[k]).dot(v_half[con[i]]);
      });
    // kick (dt/2); the damping term is taken at v^{n+1} (implicit, unconditionally stable)
    for_each_index(0, N, [&](Index k) {
      const Index i = b + k;
      const std::uint8_t cs = con[i];
      if (cs == 0) {
        v[i] = (v[i] + 0.5 * h * ((internal_force_[k] + contact_force_[k] + fe[i] + r1 * fl[i]) * inv_mass_[k] + g)) /
               (1 + 0.5 * h * c);
      } else if (constraint_sets_[cs - 1].type == SolidConstraint::Clamped) {
        v[i] = VecD::Zero();
      } else if (constraint_sets_[cs - 1].type == SolidConstraint::PrescribedVelocity) {
        v[i] = v_end[cs];
      }  // Rigid: below
    });
    if (!rigid_.empty()) {  // the second half kick of the rigid bodies, with the forces at x^{n+1}
      kick_rigid_bodies(0.5 * h);
      place_rigid_particles(false);
    }
    ++substeps_;
  }

  SolidStepStats st;
  st.substeps = n;
  st.substep_dt_s = h;
  st.max_speed_m_s = reduce_max(b, b + N, [&](Index i) { return v[i].norm(); }, 0.0);
  // A non-finite det F counts as -inf (an inverted particle), so a NaN cannot hide behind max().
  st.min_jacobian = -reduce_max(0, N, [&](Index k) {
    const Real j = F_[k].determinant();
    return std::isfinite(j) ? -j : std::numeric_limits<Real>::infinity();
  });
  if (N == 0) st.min_jacobian = 1;
  if (!(st.min_jacobian > 0)) {  // name the worst particle (serial: only on the way to a failure)
    Index worst = 0;
    Real worst_j = std::numeric_limits<Real>::infinity();
    for (Index k = 0; k < N; ++k) {
      const Real j = F_[k].determinant();
      const Real key = std::isfinite(j) ? j : -std::numeric_limits<Real>::infinity();
      if (key < worst_j) worst_j = key, worst = k;
    }
    st.min_jacobian_particle = b + worst;
  }
  st.contact_pairs = contact_totals_.touching_pairs;
  st.contact_max_overlap_m = contact_totals_.max_overlap_m;
  st.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return st;
}

template <int Dim>
void ElasticSolid<Dim>::update_output_fields() {
  ensure_reference();
  const Index N = ref_.size();
  const Index b = ref_.solid.begin;
  const auto x = ps_[ps_.position];
  const auto v = ps_[ps_.velocity];
  const auto X = ps_[reference_position_];
  auto u = ps_[displacement_];
  auto sigma = ps_[cauchy_stress_];
  auto vm = ps_[von_mises_];
  auto E = ps_[strain_];
  auto w = ps_[spin_];
  for_each_index(0, N, [&](Index k) {
    const Index i = b + k;
    const MatD F = position_gradient<Dim>(ref_, x, k);
    u[i] = ref_.separation(X[i], x[i]);
    E[i] = green_lagrange_strain<Dim>(F);
    sigma[i] = cauchy_stress<Dim>(model_[k], F);
    if constexpr (Dim == 2) {
      vm[i] = von_mises_stress(sigma[i], out_of_plane_stress(model_[k], F));
    } else {
      vm[i] = von_mises_stress(sigma[i]);
    }
    w[i] = spin_from_velocity_gradient(reference_gradient<Dim>(ref_, v, k), F);
  });
}

template <int Dim>
SolidTotals<Dim> ElasticSolid<Dim>::totals() const {
  SolidTotals<Dim> t;
  const Index N = ref_.size();
  const Index b = ref_.solid.begin;
  const auto x = ps_[ps_.position];
  const auto v = ps_[ps_.velocity];
  const Real V = ref_.volume_m3;
  const VecD g = gravity();
  // (momentum d, angular 3, kinetic, strain, hourglass, gravity) in one reduction
  using Acc = Eigen::Matrix<Real, Dim + 7, 1>;
  const auto con = ps_[constraint_];
  const Acc acc = reduce_sum<Acc>(0, N, Acc::Zero(), [&](Index k) -> Acc {
    const Index i = b + k;
    const Real m = 1.0 / inv_mass_[k];
    Acc a = Acc::Zero();
    // a free rigid body's particles: its motion is counted as the body's, below (its mass may be given)
    if (con[i] != 0 && constraint_sets_[con[i] - 1].type == SolidConstraint::Rigid) return a;
    a.template head<Dim>() = m * v[i];
    Vec<3> r = Vec<3>::Zero(), p = Vec<3>::Zero();
    r.template head<Dim>() = x[i];
    p.template head<Dim>() = m * v[i];
    a.template segment<3>(Dim) = r.cross(p);
    a[Dim + 3] = 0.5 * m * v[i].squaredNorm();
    const MatD F = position_gradient<Dim>(ref_, x, k);
    a[Dim + 4] = V * energy_density<Dim>(model_[k], F);
    if (kappa_volume_[k] > 0) {
      Real s = 0;
      for (std::size_t q = ref_.offsets[k]; q < ref_.offsets[k + 1]; ++q)
        s += ref_.omega[q] * hourglass_error<Dim>(F, ref_.X_ij[q], ref_.separation(x[i], x[b + ref_.neighbors[q]])).squaredNorm();
      a[Dim + 5] = 0.5 * kappa_volume_[k] * s;
    }
    a[Dim + 6] = -m * g.dot(x[i]);
    return a;
  });
  t.linear_momentum_kg_m_s = acc.template head<Dim>();
  t.angular_momentum_kg_m2_s = acc.template segment<3>(Dim);
  t.kinetic_energy_j = acc[Dim + 3];
  t.strain_energy_j = acc[Dim + 4];
  t.hourglass_energy_j = acc[Dim + 5];
  t.gravity_energy_j = acc[Dim + 6];
  t.external_work_j = external_work_j_;
  for (Real wk : work_) t.external_work_j += wk;
  t.constraint_work_j = constraint_work_j_;
  t.load_work_j = load_work_j_;
  t.contact_work_j = contact_work_j_;
  t.contact_energy_j = contact_totals_.elastic_energy_j;
  // The free rigid bodies as bodies: M V, c x M V + L (L about c, the particles' own spin in I),
  // M |V|^2 / 2 + L . omega / 2, -M g . c (their mass and inertia the body's, given or from the
  // particles).
  for (const RigidBody<Dim>& body : rigid_) {
    t.joint_energy_j += body.spring_energy_j() + body.tether_energy_j();
    t.joint_work_j += body.state().damper_work_j;
    const Real M = body.mass_properties().mass_kg;
    const VecD c = body.state().centre_m, P = M * body.state().velocity_m_s;
    t.linear_momentum_kg_m_s += P;
    t.kinetic_energy_j += body.kinetic_energy_j();
    t.gravity_energy_j -= M * g.dot(c);
    Vec<3> r = Vec<3>::Zero(), p3 = Vec<3>::Zero();
    r.template head<Dim>() = c;
    p3.template head<Dim>() = P;
    t.angular_momentum_kg_m2_s += r.cross(p3);
    if constexpr (Dim == 2) {
      t.angular_momentum_kg_m2_s.z() += body.state().angular_momentum_kg_m2_s;
    } else {
      t.angular_momentum_kg_m2_s += body.state().angular_momentum_kg_m2_s;
    }
  }
  if constexpr (Dim == 2) {
    const auto w = ps_[spin_];
    const Real I = l0_ * l0_ / 6;
    t.spin_angular_momentum_kg_m2_s =
        reduce_sum<Real>(0, N, 0.0, [&](Index k) { return I / inv_mass_[k] * w[b + k]; });
  }
  return t;
}

template class ElasticSolid<2>;
template class ElasticSolid<3>;

}  // namespace mpsfsi

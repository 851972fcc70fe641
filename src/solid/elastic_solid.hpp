// SPDX-License-Identifier: MIT
// The total-Lagrangian elastic solid (method.md §2; docs/solid.md): reference neighbours and shape
// matrices (solid_reference.hpp), deformation gradient (deformation_gradient.hpp), stress of each
// body's material law (material_laws.hpp, solid_material.hpp), internal force from the strain
// energy (internal_force.hpp), hourglass potential (hourglass_control.hpp), velocity Verlet
// sub-steps, clamped and prescribed-velocity particle sets, applied loads and the external
// (coupling) force field.
//
// Usage (the time loop owns the particles):
//   ElasticSolid<2> solid(particles, params, materials_by_body, l0);  // registers the solid fields
//   solid.initialize();                     // the current positions become the reference (t = 0)
//   solid.clamp([](const Vec<2>& X, int body) { return X.x() < 0; });
//   while (t < t_end) {
//     // the coupling writes particles[solid.external_force_field()] here (held fixed below)
//     const SolidStepStats s = solid.advance(dt);   // ceil(dt / stable_dt()) equal sub-steps
//   }
//   solid.update_output_fields();            // displacement, stresses, strain, spin for output
//
// Velocity Verlet (kick-drift-kick, symplectic; Suzuki & Koshizuka 2008 use Stormer-Verlet):
//   v^{n+1/2} = v^n + dt/2 a^n,  x^{n+1} = x^n + dt v^{n+1/2},  forces at x^{n+1},  v^{n+1} = v^{n+1/2} + dt/2 a^{n+1}
//   a = (f_int + f_HG + f_ext + r(t) f_load) / m + g - c v     (c: optional damping, implicit in the
//   second half kick). A call of N sub-steps costs N + 1 force evaluations (the first one at the
//   current positions, so that positions changed between calls are always seen). Clamped particles
//   keep x = X, v = 0; prescribed ones move with v(t) (evaluated at the half step for the drift).
//   Particles of one kind may be reordered between calls: the reference is rebuilt from the
//   checkpointed field "solid_reference_position" when the ids of the solid range changed.
#pragma once

#include "core/particles.hpp"
#include "core/types.hpp"
#include "solid/elastic_constants.hpp"
#include "solid/particle_contact.hpp"
#include "solid/rigid_body.hpp"
#include "solid/solid_material.hpp"
#include "solid/solid_params.hpp"
#include "solid/solid_reference.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <type_traits>
#include <vector>

namespace mpsfsi {

struct SolidStepStats {
  int substeps = 0;
  Real substep_dt_s = 0;
  Real max_speed_m_s = 0;     ///< max |v| over the solid after the step
  Real min_jacobian = 1;      ///< min det F after the step (<= 0: an inverted particle)
  Index min_jacobian_particle = -1;  ///< container index of a particle with det F <= 0 (or non-finite), else -1
  Real wall_s = 0;            ///< wall-clock time of the call
  Index contact_pairs = 0;    ///< touching contact pairs after the step
  Real contact_max_overlap_m = 0;  ///< largest contact overlap after the step
};

/// Conserved and budget quantities of all solid particles (2D: per metre of span).
template <int Dim>
struct SolidTotals {
  Vec<Dim> linear_momentum_kg_m_s = Vec<Dim>::Zero();  ///< sum m v
  /// sum m x cross v about the origin (2D: z only), plus the own spin (m l0^2 / 6) omega of the
  /// particles of free rigid bodies (their inertia counts it, rigid_body.hpp)
  Vec<3> angular_momentum_kg_m2_s = Vec<3>::Zero();
  Real spin_angular_momentum_kg_m2_s = 0;  ///< 2D: sum I_i spin_i, I_i = m l0^2 / 6 (informative, not conserved)
  Real kinetic_energy_j = 0;     ///< sum m |v|^2 / 2
  Real strain_energy_j = 0;      ///< sum V W(E)
  Real hourglass_energy_j = 0;   ///< Phi_HG
  Real gravity_energy_j = 0;     ///< -sum m g . x
  Real external_work_j = 0;      ///< work done on the solid by loads and the external force since t = 0
  /// Work done by the constraints that prescribe a velocity since t = 0: sum over those particles of
  /// the integral of R . v dt, R = m dv/dt - f_int - f_ext - m g the force that keeps them on their
  /// path (the energy a moving support or a body with prescribed motion puts into fluid and solid).
  Real constraint_work_j = 0;
  Real load_work_j = 0;          ///< work of the loads on the free particles since t = 0 (part of external_work_j)
  Real joint_energy_j = 0;       ///< potential energy of the rigid bodies' springs, k s^2 / 2
  Real joint_work_j = 0;         ///< work of the rigid bodies' dampers since t = 0 (<= 0)
  Real contact_energy_j = 0;     ///< elastic energy of the touching contact pairs now (particle_contact.hpp)
  /// Work of the contact forces on the moving solid particles since t = 0 (trapezoidal in each
  /// sub-step); with contact_energy_j: dissipated = -(contact_work_j + contact_energy_j - its value at t = 0)
  Real contact_work_j = 0;
  [[nodiscard]] Real mechanical_energy_j() const {
    return kinetic_energy_j + strain_energy_j + hourglass_energy_j + gravity_energy_j + joint_energy_j + contact_energy_j;
  }
};

/// Free: elastic. Clamped, PrescribedVelocity: driven (the constraint decides the motion). Rigid: a
/// free rigid body (rigid_body.hpp), moved by the forces on its particles.
enum class SolidConstraint : std::uint8_t { Free = 0, Clamped = 1, PrescribedVelocity = 2, Rigid = 3 };

template <int Dim>
class ElasticSolid {
 public:
  using VecD = Vec<Dim>;
  using MatD = Mat<Dim>;
  using Spin = std::conditional_t<Dim == 2, Real, Vec<3>>;
  /// Chooses particles by reference position [m] and body id.
  using Selector = std::function<bool(const VecD& reference_position_m, std::int32_t body)>;
  using VelocityOfTime = std::function<VecD(Real time_s)>;

  /// materials[b]: the material of scene body b (nullopt for bodies that are not solid; every solid
  /// particle's body must have one). Registers the solid fields (see docs/solid.md). Throws
  /// std::invalid_argument for bad parameters or materials.
  ElasticSolid(ParticleSystem<Dim>& particles, SolidParams params, std::vector<std::optional<SolidMaterial>> materials,
               Real l0);

  /// Periodic axes of the domain (core/periodic_axes.hpp): bonds across a periodic face link the
  /// nearest images. Call before initialize().
  void set_periodic(const PeriodicAxes& axes) { periodic_ = axes; }

  /// The current positions of the solid particles become the reference configuration X (t = 0).
  /// Call once, with kinds sorted, after every solid particle was added (solid particles added later
  /// are not supported; reordering is).
  void initialize();

  /// Particles chosen by `select` are held at x = X, v = 0. Returns how many were chosen.
  Index clamp(const Selector& select);
  /// Particles chosen by `select` move with v(t). Returns how many were chosen.
  Index prescribe_velocity(const Selector& select, VelocityOfTime velocity);
  /// Particles chosen by `select` form one free rigid body (rigid_body.hpp): mass, centre of mass and
  /// inertia from those particles, its velocity and angular momentum from their current velocities.
  /// Returns how many were chosen (none: no body is added).
  /// locked_translation[d], locked_rotation: the degrees of freedom held (RigidBody::lock).
  Index make_rigid(const Selector& select, const std::array<bool, Dim>& locked_translation = {},
                   bool locked_rotation = false);
  /// The free rigid bodies, in the order make_rigid made them.
  [[nodiscard]] const std::vector<RigidBody<Dim>>& rigid_bodies() const { return rigid_; }
  /// Mass properties of rigid body r as a checkpoint holds them (a restart sets them bit for bit).
  void set_rigid_mass_properties(std::size_t r, const typename RigidBody<Dim>::MassProperties& m) {
    rigid_.at(r).set_mass_properties(m);
  }
  /// Given mass properties of rigid body r at t = 0 (a scene's rigid_mass_kg / rigid_inertia_kg_m2):
  /// the velocity and angular velocity stay, the momenta follow.
  void set_rigid_mass_properties_keeping_motion(std::size_t r, const typename RigidBody<Dim>::MassProperties& m) {
    RigidBody<Dim>& body = rigid_.at(r);
    const auto w = body.angular_velocity();
    body.set_mass_properties(m);
    auto st = body.state();
    if constexpr (Dim == 2) {
      st.angular_momentum_kg_m2_s = m.inertia_kg_m2 * w;
    } else {
      const Mat<3> R = body.rotation();
      st.angular_momentum_kg_m2_s = R * m.inertia_kg_m2 * R.transpose() * w;
    }
    body.set_state(st);
  }
  /// A spring-damper on rigid body r (RigidBody::Spring; its anchor the body's current centre when
  /// `anchor_at_centre`). The solid's step then follows the spring (RigidBody::spring_stable_dt).
  void set_rigid_spring(std::size_t r, typename RigidBody<Dim>::Spring spring, bool anchor_at_centre = true) {
    if (anchor_at_centre) spring.anchor_m = rigid_.at(r).state().centre_m;
    rigid_.at(r).set_spring(spring);
  }
  /// A joint to the ground on rigid body r (RigidBody::Joint; its reference pivot the pivot itself:
  /// call at t = 0, the body in its reference configuration). The body's velocity is projected onto
  /// the joint and its particles follow.
  void set_rigid_joint(std::size_t r, typename RigidBody<Dim>::Joint joint) {
    joint.reference_point_m = joint.point_m;
    rigid_.at(r).set_joint(joint);
    place_rigid_particles(false);
  }
  /// A tether on rigid body r (RigidBody::Tether; length_m = 0: the distance from the attachment
  /// to the anchor now).
  void add_rigid_tether(std::size_t r, typename RigidBody<Dim>::Tether tether) {
    RigidBody<Dim>& body = rigid_.at(r);
    if (!(tether.length_m > 0)) tether.length_m = (body.position_of(tether.point_m, body.rotation()) - tether.anchor_m).norm();
    body.add_tether(tether);
  }
  /// Contact between bodies (solid/particle_contact.hpp): takes_part[b] for each scene body b (solid
  /// or wall), material[b] its elastic constants (needed where takes_part). Call after every
  /// constraint and rigid body was set up. Free rigid and elastic particles feel the contact force;
  /// clamped, prescribed and wall particles are kinematic partners. The solid's step then resolves
  /// the contact time (ParticleContact::stable_dt).
  void enable_contact(const ContactParams& params, const std::vector<std::optional<ContactMaterial>>& material,
                      const std::vector<bool>& takes_part);
  [[nodiscard]] const ParticleContact<Dim>* contact() const { return contact_.get(); }
  /// The contact force on local solid particle k = i - range(Solid).begin at the last evaluation.
  [[nodiscard]] const std::vector<VecD>& contact_forces() const { return contact_force_; }
  /// The contact's totals at the last evaluation (the end of the last advance call).
  [[nodiscard]] const typename ParticleContact<Dim>::Totals& contact_totals() const { return contact_totals_; }
  /// The particle moves by its own equations (elastic, or as part of a free rigid body), not by a
  /// constraint (clamped, prescribed): constraint field value c.
  [[nodiscard]] bool moves_freely(std::uint8_t c) const {
    return c == 0 || constraint_sets_[c - 1].type == SolidConstraint::Rigid;
  }
  /// A load: total_force_n [N; 2D: N per metre of span] shared equally by the particles chosen,
  /// ramped linearly from 0 over ramp_time_s (0: at once). Loads add up; all share one ramp time
  /// (std::invalid_argument otherwise). Returns how many were chosen.
  Index add_load(const Selector& select, const VecD& total_force_n, Real ramp_time_s = 0);

  /// dt_s = C_s l0 / (max c_p + max |v|) [s]; infinite when every particle is constrained (a rigid
  /// body with prescribed motion: no elastic wave, no internal force is computed).
  [[nodiscard]] Real stable_dt() const { return stable_dt(max_speed_m_s()); }
  /// The same for a given |v|max [m/s] (a caller that has it already does not reduce again).
  [[nodiscard]] Real stable_dt(Real max_speed_m_s) const;
  /// max |v| over the solid particles [m/s].
  [[nodiscard]] Real max_speed_m_s() const;
  /// False when every solid particle is clamped or prescribed (no elastic sub-step, stable_dt() is
  /// infinite): the sub-step checks have nothing to limit.
  [[nodiscard]] bool has_elastic_substeps() const { return max_wave_speed_ > 0 && !all_constrained_; }
  /// Advance by dt in n = ceil(dt / stable_dt()) equal sub-steps.
  SolidStepStats advance(Real dt);
  /// Advance by n sub-steps of dt_sub each, with the field external_force_field() held fixed
  /// (n = 0 only evaluates F and the forces at the current positions).
  SolidStepStats advance_substeps(int n, Real dt_sub);

  /// Fill the output fields (displacement, Cauchy and von Mises stress, Green-Lagrange strain, spin)
  /// from the current x and v.
  void update_output_fields();
  [[nodiscard]] SolidTotals<Dim> totals() const;

  [[nodiscard]] FieldHandle<VecD> external_force_field() const { return external_force_; }
  [[nodiscard]] FieldHandle<VecD> reference_position_field() const { return reference_position_; }
  [[nodiscard]] FieldHandle<VecD> displacement_field() const { return displacement_; }
  [[nodiscard]] FieldHandle<MatD> cauchy_stress_field() const { return cauchy_stress_; }
  [[nodiscard]] FieldHandle<Real> von_mises_field() const { return von_mises_; }
  [[nodiscard]] FieldHandle<MatD> strain_field() const { return strain_; }
  [[nodiscard]] FieldHandle<Spin> spin_field() const { return spin_; }
  [[nodiscard]] FieldHandle<std::uint8_t> constraint_field() const { return constraint_; }
  [[nodiscard]] const SolidReference<Dim>& reference() const { return ref_; }
  /// F of local solid particle k = i - range(Solid).begin at the last force evaluation (the end of
  /// the last advance call).
  [[nodiscard]] const std::vector<MatD>& deformation_gradients() const { return F_; }
  [[nodiscard]] const SolidParams& params() const { return params_; }
  [[nodiscard]] Real time() const { return time_s_; }
  [[nodiscard]] std::int64_t substeps() const { return substeps_; }
  /// The integrator's own state besides the particle fields (time, sub-step count, external work),
  /// so that a caller that saves and restores the solid particles' x and v can re-do a step
  /// ({PPE <-> solid} sub-iterations, src/interface/coupled_step.hpp).
  struct IntegratorState {
    Real time_s = 0;
    std::int64_t substeps = 0;
    Real external_work_j = 0;
    std::vector<Real> work_j;
    Real constraint_work_j = 0;
    Real load_work_j = 0;
    std::vector<typename RigidBody<Dim>::State> rigid;  ///< of each free rigid body
    std::vector<typename ParticleContact<Dim>::History> contact;  ///< tangential history of the touching pairs
    Real contact_work_j = 0;
  };
  [[nodiscard]] IntegratorState integrator_state() const {
    IntegratorState s{time_s_, substeps_, external_work_j_, work_, constraint_work_j_, load_work_j_, {}, {}, contact_work_j_};
    for (const RigidBody<Dim>& r : rigid_) s.rigid.push_back(r.state());
    if (contact_) s.contact = contact_->history();
    return s;
  }
  void restore_integrator_state(const IntegratorState& s) {
    time_s_ = s.time_s;
    substeps_ = s.substeps;
    external_work_j_ = s.external_work_j;
    work_ = s.work_j;
    constraint_work_j_ = s.constraint_work_j;
    load_work_j_ = s.load_work_j;
    if (s.rigid.size() != rigid_.size()) throw std::invalid_argument("ElasticSolid: restored rigid bodies do not match");
    for (std::size_t r = 0; r < rigid_.size(); ++r) rigid_[r].set_state(s.rigid[r]);
    contact_work_j_ = s.contact_work_j;
    if (contact_) contact_->set_history(s.contact);
  }
  /// m = rho l0^d of particle index i [kg; 2D: kg per metre of span].
  [[nodiscard]] Real particle_mass(Index i) const;
  [[nodiscard]] Real max_wave_speed_m_s() const { return max_wave_speed_; }

 private:
  struct ConstraintSet {
    SolidConstraint type = SolidConstraint::Clamped;
    VelocityOfTime velocity;
    int rigid = -1;  ///< Rigid: the index in rigid_
  };
  /// Rigid bodies: F = sum (f_ext + m g) and T = sum (x - c) x (f_ext + m g) over each body's particles
  /// at the current positions, then the kick of dt (rigid_body.hpp).
  void kick_rigid_bodies(Real dt);
  /// params_.gravity_m_s2 as a vector of the dimension.
  [[nodiscard]] VecD gravity() const {
    VecD g;
    for (int d = 0; d < Dim; ++d) g[d] = params_.gravity_m_s2[static_cast<std::size_t>(d)];
    return g;
  }
  /// Rigid bodies: the particles at x = c + R (X - C_0), v = V + omega x (x - c); the external work
  /// f_ext . dx of the move when `count_work`.
  void place_rigid_particles(bool count_work);
  const SolidMaterial& material_of(std::int32_t body) const;
  void build_local_data();
  void ensure_reference();
  void compute_internal_forces();
  /// contact_force_[k] of every solid particle at the current x, v (zero without contact);
  /// history_dt as ParticleContact::evaluate.
  void compute_contact_forces(Real history_dt);
  /// The participants of the contact from the current particle order.
  void build_contact_participants();
  [[nodiscard]] bool all_constrained() const;
  Index mark(const Selector& select, std::uint8_t value);

  ParticleSystem<Dim>& ps_;
  SolidParams params_;
  std::vector<std::optional<SolidMaterial>> materials_;
  std::vector<std::optional<MaterialModel>> models_;  ///< per body: its law prepared for the model
  Real l0_;
  Real n0_lattice_ = 0;
  Real max_wave_speed_ = 0;
  bool initialized_ = false;
  Real time_s_ = 0;
  std::int64_t substeps_ = 0;
  Real external_work_j_ = 0;
  Real constraint_work_j_ = 0;  ///< see SolidTotals::constraint_work_j
  Real load_work_j_ = 0;

  FieldHandle<VecD> reference_position_, external_force_, load_force_, displacement_;
  FieldHandle<MatD> cauchy_stress_, strain_;
  FieldHandle<Real> von_mises_;
  FieldHandle<Spin> spin_;
  FieldHandle<std::uint8_t> constraint_;
  std::vector<ConstraintSet> constraint_sets_;  ///< constraint field value c > 0 -> constraint_sets_[c - 1]
  std::vector<RigidBody<Dim>> rigid_;           ///< the free rigid bodies
  bool all_constrained_ = false;  ///< every solid particle clamped or prescribed: no internal force
  bool have_load_ = false;
  Real load_ramp_s_ = 0;  ///< every load shares one ramp time

  SolidReference<Dim> ref_;
  PeriodicAxes periodic_;
  // per local particle (k = i - solid.begin)
  std::vector<MaterialModel> model_;  ///< the law of the particle's body, prepared (a copy of models_[body])
  std::vector<Real> inv_mass_, kappa_volume_, work_;
  std::vector<MatD> F_, M_;
  std::vector<VecD> internal_force_;
  // contact (solid/particle_contact.hpp)
  std::unique_ptr<ParticleContact<Dim>> contact_;
  std::vector<bool> contact_takes_part_;
  std::vector<int> contact_material_of_body_;  ///< index into the contact's materials, -1: none
  std::vector<std::ptrdiff_t> contact_local_;  ///< per participant: its local solid index k, or -1 (a wall)
  std::vector<VecD> contact_force_, contact_dx_;  ///< per local solid particle
  std::vector<VecD> contact_scratch_, contact_scratch_old_;
  std::vector<Spin> contact_torque_, contact_torque_scratch_;  ///< per local solid particle; per participant
  std::vector<Spin> contact_body_torque_;  ///< per rigid body, the sum of its particles' contact torques
  std::vector<typename ParticleContact<Dim>::Frame> contact_frames_;  ///< the rigid bodies' poses (scratch)
  Real contact_work_j_ = 0;
  typename ParticleContact<Dim>::Totals contact_totals_;
};

extern template class ElasticSolid<2>;
extern template class ElasticSolid<3>;

}  // namespace mpsfsi

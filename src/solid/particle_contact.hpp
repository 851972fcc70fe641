// SPDX-License-Identifier: MIT
// Contact between the particles of different bodies (issue 19; docs/rigid_bodies.md §contact): the
// pairs within reach, their geometry (plane or sphere, solid/contact_law.hpp), the tangential
// history of each touching pair, and the force on every participant.
//
// Participants are the particles of the bodies that take part: solid particles (elastic, of a free
// rigid body, or kinematic: clamped or with prescribed motion) and wall particles (kinematic).
// Pairs are sought among them with a cell list of radius reach + skin (the plane's reach),
// rebuilt when a participant has
// moved more than skin / 2 since (so every pair that can touch is listed); two particles of one body,
// and two kinematic particles, never pair. Each evaluation:
//   1. the geometry of every listed pair (parallel): overlap delta, normal n, weight phi;
//   2. the touching pairs (delta > 0, phi > 0) sorted by their particles' ids, so the sums below run
//      in one order whatever the particles' order in the container (restarts bit for bit);
//   3. N = sum phi over the touching pairs of each pair of bodies (a rigid body, an elastic particle
//      or "the walls"), for the pair mass m* phi / N of the damping;
//   4. the forces, each pair's added to a and subtracted from b (equal and opposite).
// The tangential displacement of each touching pair is kept between evaluations, keyed by the two
// ids, and committed only by a step's evaluation (history_dt > 0), not by a re-evaluation at the same
// positions.
#pragma once

#include "core/periodic_axes.hpp"
#include "core/types.hpp"
#include "solid/contact_law.hpp"
#include "solid/rigid_body.hpp"

#include <cstdint>
#include <limits>
#include <span>
#include <utility>
#include <vector>

namespace mpsfsi {

template <int Dim>
class ParticleContact {
 public:
  using VecD = Vec<Dim>;
  using MatD = Mat<Dim>;
  /// A torque: about z in 2D (a scalar), a vector in 3D.
  using Angular = typename RigidBody<Dim>::Angular;
  static constexpr std::int64_t kKinematic = -1;  ///< group of walls, clamped and prescribed particles

  struct Participant {
    Index index = 0;          ///< container index
    std::int64_t id = 0;      ///< particle id (stable across reorders)
    std::int32_t body = 0;    ///< scene body
    /// Rigid body r >= 0 (its particles share one group), kKinematic, or -2 for an elastic particle
    /// (each its own group).
    std::int64_t group = kKinematic;
    int frame = -1;           ///< rigid body whose rotation turns the normal and the lattice (-1: none)
    Real mass_kg = 0;         ///< the particle's mass (elastic and rigid particles)
    VecD normal = VecD::Zero();  ///< outward surface normal in the reference frame (zero: none)
    int material = 0;         ///< index into the materials
    bool moves = true;        ///< false for a wall particle (it never moves: not watched for the rebuild)
  };
  /// A rigid body's pose and mass for the evaluation.
  struct Frame {
    MatD rotation = MatD::Identity();
    Real mass_kg = 0;
  };
  /// The tangential displacement of one touching pair.
  struct History {
    std::int64_t id_a = 0, id_b = 0;  ///< id_a < id_b
    VecD xi = VecD::Zero();
    friend bool operator==(const History&, const History&) = default;
  };
  struct Totals {
    Real elastic_energy_j = 0;  ///< sum of the pairs' 2/5 K delta^{5/2} + k_t |xi|^2 / 2
    Index touching_pairs = 0;
    Index slipping_pairs = 0;
    Real max_overlap_m = 0;
  };

  ParticleContact(ContactParams params, std::vector<ContactMaterial> materials, Real l0);

  void set_periodic(const PeriodicAxes& axes) { periodic_ = axes; }
  /// The participants (their order does not matter). Drops the pair list (not the history).
  void set_participants(std::vector<Participant> p);
  [[nodiscard]] const std::vector<Participant>& participants() const { return parts_; }

  /// Contact forces at positions x and velocities v (container-indexed): force[k] on participant k
  /// at its centre (kinematic ones too: the reaction on the walls), torque[k] about its centre (the
  /// plane side of a pair takes its force at the other particle's centre, where the plane law puts
  /// it: linear and angular momentum are kept by every pair). history_dt > 0: the tangential
  /// displacement advances by v_t history_dt and is kept; 0: a re-evaluation that keeps the stored
  /// history.
  Totals evaluate(std::span<const VecD> x, std::span<const VecD> v, std::span<const Frame> frames, Real history_dt,
                  std::vector<VecD>& force, std::vector<Angular>& torque);

  /// dt <= t_c / steps_per_contact: Hertz's contact time of the lightest moving participant against a
  /// plane of the stiffest pair of materials, at the approach speed max(2 |v|max, sqrt(2 |g| l0)).
  [[nodiscard]] Real stable_dt(Real max_speed_m_s, Real gravity_m_s2) const;

  [[nodiscard]] const std::vector<History>& history() const { return history_; }
  void set_history(std::vector<History> h) { history_ = std::move(h); }
  [[nodiscard]] const ContactParams& params() const { return params_; }
  /// How often the pair list was built (diagnostic).
  [[nodiscard]] std::int64_t pair_list_builds() const { return builds_; }

  /// Outward normals of points[k] for k in `which`, from the material around it (`points`, every
  /// point of the surface and of what lies behind it): n = s / |s|, s = sum_j (x_k - x_j)(1 - r/re)
  /// over the points within re = 2.1 l0 (summed in ascending order of `order_key`, so the result
  /// does not depend on the points' order), snapped to the lattice axis that dominates it (a face:
  /// |n_axis| >= 0.9); zero where |s| < l0 / 2 (inside, or a layer one particle thick: no side is
  /// the outside) and at edges and corners (no one axis dominates: they touch as spheres).
  static std::vector<VecD> surface_normals(std::span<const VecD> points, std::span<const std::int64_t> order_key,
                                           std::span<const Index> which, Real l0);

 private:
  struct Pair {
    std::uint32_t a = 0, b = 0;  ///< participants, parts_[a].id < parts_[b].id
  };
  struct Geometry {
    Real overlap_m = 0;
    Real weight = 0;     ///< phi
    Real radius_m = 0;   ///< R*
    VecD normal = VecD::Zero();  ///< from b to a
    VecD weight_gradient = VecD::Zero();  ///< d phi / d(x_a - x_b) [1/m]
    VecD separation = VecD::Zero();       ///< x_a - x_b (the nearest image)
    int plane = 0;       ///< the plane side: 1 a, 2 b, 0 none (sphere)
  };
  void build_pairs(std::span<const VecD> x);
  [[nodiscard]] bool needs_rebuild(std::span<const VecD> x) const;
  Geometry geometry(const Participant& a, const Participant& b, const VecD& xa, const VecD& xb,
                    std::span<const Frame> frames) const;

  ContactParams params_;
  std::vector<ContactMaterial> materials_;
  Real l0_;
  /// The farthest a touching pair can be: l0 along the normal and up to 1.5 l0 along each direction
  /// of the surface (the plane's weights reach that far, kContactPatchReach).
  Real reach_;
  Real skin_;
  Real alpha_;
  PeriodicAxes periodic_;
  std::vector<Participant> parts_;
  std::vector<Pair> pairs_;
  std::vector<VecD> built_at_;  ///< participants' positions when pairs_ was built
  std::vector<std::uint32_t> moving_;  ///< the participants that can move (watched for the rebuild)
  bool have_pairs_ = false;
  std::vector<History> history_;  ///< sorted by (id_a, id_b)
  std::int64_t builds_ = 0;
  // scratch
  std::vector<Geometry> geom_;
};

extern template class ParticleContact<2>;
extern template class ParticleContact<3>;

}  // namespace mpsfsi

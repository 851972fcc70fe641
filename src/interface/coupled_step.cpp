// SPDX-License-Identifier: MIT
#include "interface/coupled_step.hpp"

#include "interface/coupling_force.hpp"
#include "interface/solid_subcycling.hpp"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <stdexcept>

namespace mpsfsi {

template <int Dim>
CoupledStep<Dim>::CoupledStep(ParticleSystem<Dim>& particles, MpsFluid<Dim>& fluid, ElasticSolid<Dim>& solid,
                              CouplingParams params)
    : ps_(particles), fluid_(fluid), solid_(solid), params_(params) {
  if (params_.sub_iterations_max < 1) throw std::invalid_argument("coupling: sub_iterations_max must be >= 1");
  if (!(params_.tolerance > 0)) throw std::invalid_argument("coupling: tolerance must be > 0");
  if (!(params_.relaxation > 0 && params_.relaxation <= 1))
    throw std::invalid_argument("coupling: relaxation must be in (0, 1]");
  const Range s = ps_.range(Kind::Solid);
  const auto v = ps_[ps_.velocity];
  vbar_.assign(v.begin() + s.begin, v.begin() + s.end);  // first step: the initial solid velocity
  fluid_.set_pressure_coupling([this](Real dt, std::span<VecD> a) { add_coupling(dt, a); });
}

template <int Dim>
CoupledStep<Dim>::~CoupledStep() {
  fluid_.set_pressure_coupling({});
  fluid_.set_solid_pair_reaction({});
}

template <int Dim>
void CoupledStep<Dim>::set_solid_partners() {
  // The explicit fluid pair terms act on the solid too (solid_pair_reaction.hpp): 1/m per solid
  // particle, 0 for a clamped or prescribed one (the constraint decides its motion) and for one of a
  // free rigid body (a partner as heavy as a wall in the collision's share; the reaction still
  // reaches the body through its external force).
  const Range s = ps_.range(Kind::Solid);
  const auto con = ps_[solid_.constraint_field()];
  std::vector<Real> inverse_mass(static_cast<std::size_t>(s.size()));
  for (Index i = s.begin; i < s.end; ++i)
    inverse_mass[i - s.begin] = con[i] != 0 ? Real{0} : 1 / solid_.particle_mass(i);
  fluid_.set_solid_pair_reaction(std::move(inverse_mass));
}

template <int Dim>
void CoupledStep<Dim>::add_coupling(Real dt, std::span<VecD> fluid_accel) {
  const auto start = std::chrono::steady_clock::now();
  struct Stop {  // adds the time spent here to pair_terms_s_ on every way out
    Real& sink;
    std::chrono::steady_clock::time_point t0;
    ~Stop() { sink += std::chrono::duration<Real>(std::chrono::steady_clock::now() - t0).count(); }
  } stop{pair_terms_s_, start};
  const Range s = ps_.range(Kind::Solid);
  const auto x = ps_[ps_.position];
  const auto p = ps_[ps_.pressure];
  const CouplingForceTerms terms{fluid_.kernels().gradient, fluid_.reference().gradient.n0,
                                 fluid_.params().density_kg_m3, fluid_.particle_mass()};
  force_.resize(static_cast<std::size_t>(s.size()));
  const CouplingForceResult<Dim> r = apply_coupling_force<Dim>(
      std::span<const VecD>(x.data(), x.size()), std::span<const Real>(p.data(), p.size()), fluid_.neighbors(),
      ps_.range(Kind::Fluid), s, terms, fluid_accel, std::span<VecD>(force_.data(), force_.size()));
  last_pairs_ = r.pairs;
  pressure_momentum_to_fluid_ = (terms.fluid_mass_kg * dt) * r.fluid_acceleration_sum;
  auto f_ext = ps_[solid_.external_force_field()];
  for (Index i = s.begin; i < s.end; ++i) f_ext[i] = force_[i - s.begin];
}

template <int Dim>
void CoupledStep<Dim>::restore_history(const History& h) {
  const auto n = static_cast<std::size_t>(ps_.range(Kind::Solid).size());
  if (h.average_velocity.size() != n || (!h.previous_force.empty() && h.previous_force.size() != n))
    throw std::invalid_argument("CoupledStep: restored history does not match the solid particles");
  vbar_ = h.average_velocity;
  force_prev_ = h.previous_force;
  omega_ = h.omega;
  interface_work_j_ = h.interface_work_j;
}

template <int Dim>
CoupledStepStats<Dim> CoupledStep<Dim>::advance(Real dt, NeighborSearch<Dim>& search) {
  CoupledStepStats<Dim> st;
  const Range s = ps_.range(Kind::Solid);
  if (static_cast<Index>(vbar_.size()) != s.size())
    throw std::logic_error("CoupledStep: the number of solid particles changed");
  auto v = ps_[ps_.velocity];

  // 0. The solid's own velocity at t^n; the whole state of t^n when a pass may be re-done. The
  //    fluid's first guess of the solid velocity is vbar of the last step.
  v_end_.assign(v.begin() + s.begin, v.begin() + s.end);
  set_solid_partners();
  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point t0) { return std::chrono::duration<Real>(Clock::now() - t0).count(); };
  pair_terms_s_ = 0;
  Real bookkeeping_s = 0;  // save/restore of t^n, residual, relaxation
  auto t0 = Clock::now();
  if (params_.sub_iterations_max > 1) save_start_of_step();
  bookkeeping_s += seconds_since(t0);
  v_fluid_ = vbar_;
  for (int pass = 0;; ++pass) {
    // 1.-3. Fluid step with the solid moving at v_fluid; its corrector calls add_coupling (F_C).
    fluid_pass(dt, search, st);
    // 4. The solid sub-cycles from its own state at t^n with F_C -> x^{n+1} and its vbar.
    solid_pass(dt, st);
    // 5. Accept, or relax the velocity the fluid sees and re-do the same step from t^n.
    st.passes = pass + 1;
    t0 = Clock::now();
    st.interface_residual = interface_residual(dt, residual_);
    const bool done = st.passes >= params_.sub_iterations_max || st.interface_residual <= params_.tolerance;
    if (!done) {
      relax(pass, residual_);
      restore_start_of_step();
    }
    bookkeeping_s += seconds_since(t0);
    if (done) break;
  }
  st.coupling_in_fluid_s = pair_terms_s_;
  st.coupling_s = pair_terms_s_ + bookkeeping_s;
  const auto f_ext = ps_[solid_.external_force_field()];
  force_prev_.assign(f_ext.begin() + s.begin, f_ext.begin() + s.end);
  // 6. Interface power and work with the force the solid felt and the averaged velocity the fluid
  //    sees next.
  for (Index i = s.begin; i < s.end; ++i) {
    const VecD& f = force_mean_[i - s.begin];
    st.coupling_force_n += f;
    st.interface_power_w += f.dot(vbar_[i - s.begin]);
  }
  interface_work_j_ += st.interface_power_w * dt;
  return st;
}

template <int Dim>
void CoupledStep<Dim>::fluid_pass(Real dt, NeighborSearch<Dim>& search, CoupledStepStats<Dim>& st) {
  const Range s = ps_.range(Kind::Solid);
  auto v = ps_[ps_.velocity];
  for (Index i = s.begin; i < s.end; ++i) v[i] = v_fluid_[i - s.begin];
  auto put_back = [&] {
    for (Index i = s.begin; i < s.end; ++i) v[i] = v_end_[i - s.begin];  // the solid's own velocity at t^n
  };
  const FluidStepTimings spent = st.fluid.timings;  // of the passes before: every pass is counted
  try {
    st.fluid = fluid_.step(dt, search);
  } catch (...) {
    put_back();
    throw;
  }
  put_back();
  // F_C (written by add_coupling in the corrector) plus the reaction of the explicit pair terms,
  // J_s / dt held over the sub-steps: the solid receives exactly what the fluid lost to it.
  auto f_ext = ps_[solid_.external_force_field()];
  const auto impulse = fluid_.solid_pair_impulse();
  for (Index i = s.begin; i < s.end; ++i) f_ext[i] += impulse[i - s.begin] / dt;
  st.pair_momentum_to_fluid_kg_m_s = pressure_momentum_to_fluid_ + fluid_.solid_pair_fluid_momentum();
  st.pair_momentum_to_solid_kg_m_s = VecD::Zero();
  for (Index i = s.begin; i < s.end; ++i) st.pair_momentum_to_solid_kg_m_s += dt * f_ext[i];
  FluidStepTimings& tm = st.fluid.timings;
  tm.neighbor_search_s += spent.neighbor_search_s;
  tm.ppe_assembly_s += spent.ppe_assembly_s;
  tm.ppe_solve_s += spent.ppe_solve_s;
  tm.other_s += spent.other_s;
  tm.total_s += spent.total_s;
  st.interface = count_interface_roles(ps_[fluid_.ppe_role_field()], s);
  st.coupling_pairs = last_pairs_;
}

template <int Dim>
void CoupledStep<Dim>::solid_pass(Real dt, CoupledStepStats<Dim>& st) {
  const Real wall_before = st.solid.wall_s;
  st.solid = subcycle_solid<Dim>(solid_, ps_, dt, vbar_, params_.substep_force,
                                 std::span<const VecD>(force_prev_.data(), force_prev_.size()), &force_mean_);
  st.solid.wall_s += wall_before;  // sub-steps: those of the accepted pass; wall time: of every pass
}

template <int Dim>
Real CoupledStep<Dim>::interface_residual(Real dt, std::vector<VecD>& r) const {
  // rho = RMS_free |vbar - v_fluid| / (RMS_free |vbar - <vbar>| + |g| dt) over the free (elastic or
  // of a free rigid body; not clamped or prescribed) solid particles, <vbar> their mean: Galilean invariant, so a body's rigid
  // translation (a wedge entering at 30 m/s) does not hide the residual of its deformation.
  r.resize(vbar_.size());
  const Range s = ps_.range(Kind::Solid);
  const auto con = ps_[solid_.constraint_field()];
  VecD mean = VecD::Zero();
  Index free = 0;
  for (std::size_t k = 0; k < vbar_.size(); ++k) {
    r[k] = vbar_[k] - v_fluid_[k];
    if (!solid_.moves_freely(con[s.begin + static_cast<Index>(k)])) continue;
    mean += vbar_[k];
    ++free;
  }
  if (free == 0) return 0;
  mean /= static_cast<Real>(free);
  Real rr = 0, vv = 0;
  for (std::size_t k = 0; k < vbar_.size(); ++k) {
    if (!solid_.moves_freely(con[s.begin + static_cast<Index>(k)])) continue;
    rr += r[k].squaredNorm();
    vv += (vbar_[k] - mean).squaredNorm();
  }
  const Real n = static_cast<Real>(free);
  return std::sqrt(rr / n) / (std::sqrt(vv / n) + fluid_.params().template gravity<Dim>().norm() * dt);
}

template <int Dim>
void CoupledStep<Dim>::relax(int pass, std::vector<VecD>& r) {
  // Aitken's dynamic relaxation (Irons & Tuck 1969; Kuettler & Wall 2008, Comput. Mech. 43:61):
  //   omega_k = -omega_{k-1} r_{k-1} . (r_k - r_{k-1}) / |r_k - r_{k-1}|^2,
  // omega_0 = relaxation in the first step that iterates, then the last omega of the step before
  // (at most `relaxation`): the added-mass ratio, and with it the best factor, changes slowly.
  if (!params_.aitken) {
    omega_ = params_.relaxation;
  } else if (pass == 0) {
    omega_ = omega_ > 0 ? std::min(omega_, params_.relaxation) : params_.relaxation;
  } else {
    Real num = 0, den = 0;
    for (std::size_t k = 0; k < r.size(); ++k) {
      const VecD d = r[k] - residual_prev_[k];
      num += residual_prev_[k].dot(d);
      den += d.squaredNorm();
    }
    const Real w = den > 0 ? -omega_ * num / den : omega_;
    omega_ = std::isfinite(w) ? std::clamp(w, Real{0.01}, Real{1}) : params_.relaxation;
  }
  for (std::size_t k = 0; k < r.size(); ++k) v_fluid_[k] += omega_ * r[k];
  residual_prev_ = r;
}

template <int Dim>
void CoupledStep<Dim>::save_start_of_step() {
  const auto x = ps_[ps_.position];
  const auto u = ps_[ps_.velocity];
  const auto p = ps_[ps_.pressure];
  const auto n = ps_[ps_.number_density];
  x_n_.assign(x.begin(), x.end());
  u_n_.assign(u.begin(), u.end());
  p_n_.assign(p.begin(), p.end());
  n_n_.assign(n.begin(), n.end());
  solid_state_n_ = solid_.integrator_state();
  fluid_time_n_ = fluid_.time();
  fluid_steps_n_ = fluid_.steps();
}

template <int Dim>
void CoupledStep<Dim>::restore_start_of_step() {
  auto x = ps_[ps_.position];
  auto u = ps_[ps_.velocity];
  auto p = ps_[ps_.pressure];
  auto n = ps_[ps_.number_density];
  std::copy(x_n_.begin(), x_n_.end(), x.begin());
  std::copy(u_n_.begin(), u_n_.end(), u.begin());
  std::copy(p_n_.begin(), p_n_.end(), p.begin());
  std::copy(n_n_.begin(), n_n_.end(), n.begin());
  solid_.restore_integrator_state(solid_state_n_);
  fluid_.set_clock(fluid_time_n_, fluid_steps_n_);
}

template <int Dim>
Vec<Dim> CoupledStep<Dim>::total_linear_momentum() const {
  VecD m_u = VecD::Zero();
  const auto v = ps_[ps_.velocity];
  const Range f = ps_.range(Kind::Fluid), s = ps_.range(Kind::Solid);
  const Real m_f = fluid_.particle_mass();
  for (Index i = f.begin; i < f.end; ++i) m_u += m_f * v[i];
  for (Index i = s.begin; i < s.end; ++i) m_u += solid_.particle_mass(i) * v[i];
  return m_u;
}

template class CoupledStep<2>;
template class CoupledStep<3>;

}  // namespace mpsfsi

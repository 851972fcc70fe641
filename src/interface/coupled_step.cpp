// SPDX-License-Identifier: MIT
#include "interface/coupled_step.hpp"

#include "interface/coupling_force.hpp"
#include "interface/solid_subcycling.hpp"

#include <stdexcept>

namespace mpsfsi {

template <int Dim>
CoupledStep<Dim>::CoupledStep(ParticleSystem<Dim>& particles, ProjectionFluid<Dim>& fluid, ElasticSolid<Dim>& solid)
    : ps_(particles), fluid_(fluid), solid_(solid) {
  const Range s = ps_.range(Kind::Solid);
  const auto v = ps_[ps_.velocity];
  vbar_.assign(v.begin() + s.begin, v.begin() + s.end);  // first step: the initial solid velocity
  fluid_.set_pressure_coupling([this](Real dt, std::span<VecD> a) { add_coupling(dt, a); });
}

template <int Dim>
CoupledStep<Dim>::~CoupledStep() {
  fluid_.set_pressure_coupling({});
}

template <int Dim>
void CoupledStep<Dim>::add_coupling(Real /*dt*/, std::span<VecD> fluid_accel) {
  const Range s = ps_.range(Kind::Solid);
  const auto x = ps_[ps_.position];
  const auto p = ps_[ps_.pressure];
  const CouplingForceTerms terms{fluid_.kernels().gradient, fluid_.reference().gradient.n0,
                                 fluid_.params().density_kg_m3, fluid_.particle_mass()};
  force_.resize(static_cast<std::size_t>(s.size()));
  const CouplingForceResult r = apply_coupling_force<Dim>(
      std::span<const VecD>(x.data(), x.size()), std::span<const Real>(p.data(), p.size()), fluid_.neighbors(),
      ps_.range(Kind::Fluid), s, terms, fluid_accel, std::span<VecD>(force_.data(), force_.size()));
  last_pairs_ = r.pairs;
  auto f_ext = ps_[solid_.external_force_field()];
  for (Index i = s.begin; i < s.end; ++i) f_ext[i] = force_[i - s.begin];
}

template <int Dim>
CoupledStepStats<Dim> CoupledStep<Dim>::advance(Real dt, NeighborSearch<Dim>& search) {
  CoupledStepStats<Dim> st;
  const Range s = ps_.range(Kind::Solid);
  if (static_cast<Index>(vbar_.size()) != s.size())
    throw std::logic_error("CoupledStep: the number of solid particles changed");
  auto v = ps_[ps_.velocity];

  // 1. The fluid sees vbar as the solid velocity (source term, collision).
  v_end_.assign(v.begin() + s.begin, v.begin() + s.end);
  for (Index i = s.begin; i < s.end; ++i) v[i] = vbar_[i - s.begin];
  // 2.-3. Fluid step; the corrector calls add_coupling (pair terms, F_C into the solid).
  try {
    st.fluid = fluid_.step(dt, search);
  } catch (...) {
    for (Index i = s.begin; i < s.end; ++i) v[i] = v_end_[i - s.begin];
    throw;
  }
  // 4. The solid's own velocity back; sub-cycle with F_C fixed -> x^{n+1}, new vbar.
  for (Index i = s.begin; i < s.end; ++i) v[i] = v_end_[i - s.begin];
  st.interface = count_interface_roles(ps_[fluid_.ppe_role_field()], s);
  st.coupling_pairs = last_pairs_;
  st.solid = subcycle_solid<Dim>(solid_, ps_, dt, vbar_);
  // 5. Interface power and work with the same force and averaged velocity the fluid sees next.
  const auto f_ext = ps_[solid_.external_force_field()];
  for (Index i = s.begin; i < s.end; ++i) {
    st.coupling_force_n += f_ext[i];
    st.interface_power_w += f_ext[i].dot(vbar_[i - s.begin]);
  }
  interface_work_j_ += st.interface_power_w * dt;
  return st;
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

// SPDX-License-Identifier: MIT
// The one table of probe kinds: the name a [[probe]] gives as quantity -> the factory of its class.
// The scene schema lists the same names as the choices of probe.quantity (src/scene/scene_schema.cpp;
// tests/unit/run/test_probe_kinds.cpp checks that the two lists agree).
#include "run/probe_kinds/flow_probes.hpp"
#include "run/probe_kinds/force_probes.hpp"
#include "run/probe_kinds/kinetic_energy.hpp"
#include "run/probe_kinds/material_probes.hpp"
#include "run/probe_kinds/pressure_probes.hpp"
#include "run/probe_kinds/probe_kind.hpp"
#include "run/probe_kinds/rigid_body_probes.hpp"

#include <stdexcept>
#include <string_view>

namespace mpsfsi {
namespace {

using namespace probe_kinds;

/// The factory of a kind class built from its ProbeSetup.
template <class K, int Dim>
std::unique_ptr<ProbeKind<Dim>> make(const ProbeSetup<Dim>& s) {
  return std::make_unique<K>(s);
}

template <int Dim>
struct ProbeKindEntry {
  std::string_view name;
  std::unique_ptr<ProbeKind<Dim>> (*make)(const ProbeSetup<Dim>&);
};

template <int Dim>
constexpr ProbeKindEntry<Dim> kTable[] = {
    {"pressure", make_pressure_probe<Dim>},  // fixed, or attached to a solid body
    {"velocity", make<VelocityProbe<Dim>, Dim>},
    {"displacement", make<DisplacementProbe<Dim>, Dim>},
    {"force", make<ForceProbe<Dim>, Dim>},
    {"front_x", make<FrontXProbe<Dim>, Dim>},
    {"deflection", make<DeflectionProbe<Dim>, Dim>},
    {"strain", make<StrainProbe<Dim>, Dim>},
    {"max_pressure", make<MaxPressureProbe<Dim>, Dim>},
    {"impulse", make<ImpulseProbe<Dim>, Dim>},
    {"kinetic_energy", make<KineticEnergyProbe<Dim>, Dim>},
    {"water_height", make<WaterHeightProbe<Dim>, Dim>},
    {"wave_gauge", make<WaveGaugeProbe<Dim>, Dim>},
    {"rigid_body", make<RigidBodyProbe<Dim>, Dim>},
};

}  // namespace

template <int Dim>
std::unique_ptr<ProbeKind<Dim>> make_probe_kind(const ProbeSetup<Dim>& setup) {
  for (const ProbeKindEntry<Dim>& e : kTable<Dim>)
    if (e.name == setup.spec.quantity) return e.make(setup);
  std::string names;
  for (const std::string& n : probe_kind_names()) names += (names.empty() ? "\"" : ", \"") + n + "\"";
  throw std::invalid_argument("probe '" + setup.spec.name + "': unknown quantity '" + setup.spec.quantity +
                              "'; expected one of " + names);
}

std::vector<std::string> probe_kind_names() {
  std::vector<std::string> names;
  for (const ProbeKindEntry<2>& e : kTable<2>) names.emplace_back(e.name);
  return names;
}

template std::unique_ptr<ProbeKind<2>> make_probe_kind<2>(const ProbeSetup<2>&);
template std::unique_ptr<ProbeKind<3>> make_probe_kind<3>(const ProbeSetup<3>&);

}  // namespace mpsfsi

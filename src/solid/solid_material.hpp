// SPDX-License-Identifier: MIT
// The material of a solid body: a law (material_laws.hpp) and a density. The scene
// (Scene::materials, with a name) and the elastic solid share this one description. The solid
// prepares a body's law once (material_model: the constants of the integrated model) and evaluates
// the prepared model per particle through the functions below (one std::visit each).
#pragma once

#include "core/types.hpp"
#include "solid/elastic_constants.hpp"
#include "solid/material_laws.hpp"

#include <stdexcept>
#include <variant>

namespace mpsfsi {

struct SolidMaterial {
  MaterialLaw law;             ///< which law, with its constants
  Real density_kg_m3 = 0;      ///< rho

  friend bool operator==(const SolidMaterial&, const SolidMaterial&) = default;
};

namespace detail {
template <class Laws>
struct ModelsOf;
template <class... Laws>
struct ModelsOf<std::variant<Laws...>> {
  using type = std::variant<typename Laws::Model...>;
};
}  // namespace detail

/// A law prepared for one model (3D, 2D plane strain, 2D plane stress): alternative i is the Model
/// of MaterialLaw's alternative i.
using MaterialModel = typename detail::ModelsOf<MaterialLaw>::type;

/// Throws std::invalid_argument when the law's constants are out of range or the law does not
/// support the model (a law need not implement 2D plane stress).
inline MaterialModel material_model(const SolidMaterial& m, int dimension, PlaneModel plane) {
  return std::visit([&](const auto& law) -> MaterialModel { return law.model(dimension, plane); }, m.law);
}

/// c_p of a prepared law [m/s] for the density rho; throws std::invalid_argument for a bad density.
inline Real dilatational_wave_speed(const MaterialModel& model, Real density_kg_m3) {
  if (!material_ranges::density_kg_m3.contains(density_kg_m3))
    throw std::invalid_argument("solid density must be " + material_ranges::density_kg_m3.str());
  return std::visit([&](const auto& law) { return law.dilatational_wave_speed(density_kg_m3); }, model);
}

/// c_p of the integrated model [m/s]; throws std::invalid_argument for a bad density or law.
inline Real dilatational_wave_speed(const SolidMaterial& m, int dimension, PlaneModel plane) {
  return dilatational_wave_speed(material_model(m, dimension, plane), m.density_kg_m3);
}

/// The small-strain Young's modulus E of the law [Pa] (the hourglass control's stiffness scale).
inline Real youngs_modulus_pa(const SolidMaterial& m) {
  return std::visit([](const auto& law) { return law.youngs_modulus_pa; }, m.law);
}

/// The small-strain Poisson's ratio nu of the law.
inline Real poisson_ratio(const SolidMaterial& m) {
  return std::visit([](const auto& law) { return law.poisson_ratio; }, m.law);
}

/// P = dW/dF [Pa].
template <int Dim>
inline Mat<Dim> first_piola(const MaterialModel& model, const Mat<Dim>& F) {
  return std::visit([&](const auto& law) -> Mat<Dim> { return law.template first_piola<Dim>(F); }, model);
}
/// W [J/m^3].
template <int Dim>
inline Real energy_density(const MaterialModel& model, const Mat<Dim>& F) {
  return std::visit([&](const auto& law) -> Real { return law.template energy_density<Dim>(F); }, model);
}
/// sigma [Pa] (in-plane part in 2D).
template <int Dim>
inline Mat<Dim> cauchy_stress(const MaterialModel& model, const Mat<Dim>& F) {
  return std::visit([&](const auto& law) -> Mat<Dim> { return law.template cauchy_stress<Dim>(F); }, model);
}
/// sigma_zz of a 2D section [Pa].
inline Real out_of_plane_stress(const MaterialModel& model, const Mat<2>& F) {
  return std::visit([&](const auto& law) -> Real { return law.out_of_plane_stress(F); }, model);
}

}  // namespace mpsfsi

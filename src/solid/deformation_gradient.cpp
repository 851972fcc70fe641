// SPDX-License-Identifier: MIT
#include "solid/deformation_gradient.hpp"

#include "core/parallel.hpp"

namespace mpsfsi {

template <int Dim>
void deformation_gradient(const SolidReference<Dim>& ref, std::span<const Vec<Dim>> field, std::span<Mat<Dim>> F) {
  for_each_index(0, ref.size(), [&](Index k) { F[k] = position_gradient<Dim>(ref, field, k); });
}

template void deformation_gradient<2>(const SolidReference<2>&, std::span<const Vec<2>>, std::span<Mat<2>>);
template void deformation_gradient<3>(const SolidReference<3>&, std::span<const Vec<3>>, std::span<Mat<3>>);

}  // namespace mpsfsi

// SPDX-License-Identifier: MIT
#include "interface/interface_layer.hpp"

namespace mpsfsi {

InterfaceCounts count_interface_roles(std::span<const std::uint8_t> ppe_role, Range solid) {
  InterfaceCounts c;
  for (Index i = solid.begin; i < solid.end; ++i) {
    const auto r = static_cast<PpeRole>(ppe_role[i]);
    if (r == PpeRole::Boundary) ++c.interface_rows;
    else if (r == PpeRole::Surface) ++c.surface;
    else ++c.deep;
  }
  return c;
}

}  // namespace mpsfsi

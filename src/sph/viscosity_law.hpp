#pragma once
// The viscosity law slot of the fluid (fluid.viscosity_law), shared by the
// fluid-fluid term and the no-slip part of the fluid-solid coupling:
//   artificial  Monaghan's Pi_ij (sph/artificial_viscosity.hpp): central, added to the
//               pressure term of the pair, kNonCentral = false;
//   morris      Morris's laminar viscosity (sph/morris_viscosity.hpp): along v_ij,
//               kNonCentral = true, the pair loop's non-central part.
// A law is dispatched once per pass with with_viscosity(), as the kernels are
// (kernels/sph_kernel.hpp), so no call per pair is virtual.
#include <utility>
#include <variant>

#include "sph/artificial_viscosity.hpp"
#include "sph/morris_viscosity.hpp"

namespace capsim {

using FluidViscosity = std::variant<ArtificialViscosity, MorrisViscosity>;

template <typename F>
decltype(auto) with_viscosity(const FluidViscosity& v, F&& f) {
  return std::visit(std::forward<F>(f), v);
}

}  // namespace capsim

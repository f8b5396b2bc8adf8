#pragma once
// The smoothing kernel a scene chose (fluid.kernel, fluid.density_kernel), as
// one of the kernel types; the SPH loops are templated on the type and
// dispatched once per pass with with_kernel(), so no call per pair is virtual.
#include <variant>

#include "config/scene_config.hpp"
#include "kernels/lucy_kernel.hpp"
#include "kernels/quadric_kernel.hpp"
#include "kernels/wendland_c2_kernel.hpp"

namespace capsim {

// Kernels with a gradient (forces and density); the quadric kernel has no
// gradient here and is a density kernel only.
using ForceKernel = std::variant<LucyKernel, WendlandC2Kernel>;
using DensityKernelFn = std::variant<LucyKernel, WendlandC2Kernel, QuadricKernel>;

inline ForceKernel make_force_kernel(SphKernel k, double h) {
  if (k == SphKernel::WendlandC2) return WendlandC2Kernel(h);
  return LucyKernel(h);
}

inline DensityKernelFn make_density_kernel(SphKernel k, double h) {
  switch (k) {
    case SphKernel::WendlandC2:
      return WendlandC2Kernel(h);
    case SphKernel::Quadric:
      return QuadricKernel(h);
    case SphKernel::Lucy:
      break;
  }
  return LucyKernel(h);
}

// Calls f(kernel) with the concrete kernel type.
template <typename Variant, typename F>
decltype(auto) with_kernel(const Variant& k, F&& f) {
  return std::visit(std::forward<F>(f), k);
}

}  // namespace capsim

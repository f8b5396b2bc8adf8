#pragma once
// Names of the force terms, as a mask, so a run can evaluate them one at a
// time (blow-up diagnostics, per-term tests).
#include <cstdint>

namespace capsim {

enum ForceTerm : std::uint32_t {
  kTermSph = 1u << 0,         // fluid-fluid pressure and viscosity
  kTermCoupling = 1u << 1,    // fluid-solid virtual particles and repulsion
  kTermBonds = 1u << 2,       // shell springs
  kTermShellPlate = 1u << 3,  // shell-plate repulsion (particle plates)
  kTermWalls = 1u << 4,       // analytic plates
  kTermGravity = 1u << 5,
  kAllTerms = 0xffffffffu,
};

const char* term_name(ForceTerm t);

}  // namespace capsim

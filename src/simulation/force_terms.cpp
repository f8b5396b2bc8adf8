#include "simulation/force_terms.hpp"

namespace capsim {

const char* term_name(ForceTerm t) {
  switch (t) {
    case kTermSph:
      return "SPH fluid-fluid";
    case kTermCoupling:
      return "fluid-solid coupling";
    case kTermBonds:
      return "shell bonds";
    case kTermShellPlate:
      return "shell-plate repulsion";
    case kTermWalls:
      return "wall repulsion";
    case kTermGravity:
      return "gravity";
    default:
      return "all terms";
  }
}

}  // namespace capsim

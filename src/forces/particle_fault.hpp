#pragma once
// A state that a force term cannot evaluate, found on one particle (a particle beyond an analytic
// wall). The term throws it after its pass; Simulation::step makes it a blow-up at that step
// (simulation/blow_up.hpp: the report, the last good state as the final frame, exit status 1).
// Outside a step (a scene that starts in such a state) it is the scene's error.
#include <cstdint>
#include <string>

#include "common/error.hpp"

namespace capsim {

class ParticleFault : public Error {
 public:
  // `what`: the particle and the cause in one line; `cause`: what the term saw, for the report.
  ParticleFault(std::int64_t particle, const std::string& what, std::string cause)
      : Error(what), particle_(particle), cause_(std::move(cause)) {}
  std::int64_t particle() const { return particle_; }
  const std::string& cause() const { return cause_; }

 private:
  std::int64_t particle_;
  std::string cause_;
};

}  // namespace capsim

// Each scene key's default is its SceneConfig field's initialiser: a scene with
// no keys resolves to a default-constructed SceneConfig, field for field, and
// docs/config.md prints those values.
#include <gtest/gtest.h>

#include "config/scene_config.hpp"

using namespace capsim;

namespace {

SceneConfig defaults_read() {
  ConfigSource empty = ConfigSource::empty("defaults");
  return load_scene_config(empty);
}

}  // namespace

TEST(ConfigDefaults, AnEmptySceneResolvesToTheStructInitialisers) {
  const SceneConfig read = defaults_read();
  const SceneConfig init;
#define CAPSIM_EXPECT_DEFAULT(field) EXPECT_EQ(read.field, init.field) << #field
  CAPSIM_EXPECT_DEFAULT(geometry.kind);
  CAPSIM_EXPECT_DEFAULT(geometry.box_side);
  CAPSIM_EXPECT_DEFAULT(capsule.outer_diameter);
  CAPSIM_EXPECT_DEFAULT(capsule.inner_diameter);
  CAPSIM_EXPECT_DEFAULT(lattice.spacing);
  CAPSIM_EXPECT_DEFAULT(fluid.enabled);
  CAPSIM_EXPECT_DEFAULT(fluid.rest_density);
  CAPSIM_EXPECT_DEFAULT(fluid.sound_speed);
  CAPSIM_EXPECT_DEFAULT(fluid.dynamic_viscosity);
  CAPSIM_EXPECT_DEFAULT(fluid.support_ratio);
  CAPSIM_EXPECT_DEFAULT(fluid.viscosity_b);
  CAPSIM_EXPECT_DEFAULT(fluid.alpha);
  CAPSIM_EXPECT_DEFAULT(fluid.particle_mass);
  CAPSIM_EXPECT_DEFAULT(fluid.density_kernel);
  CAPSIM_EXPECT_DEFAULT(shell.layers);
  CAPSIM_EXPECT_DEFAULT(shell.spring_constant);
  CAPSIM_EXPECT_DEFAULT(shell.youngs_modulus);
  CAPSIM_EXPECT_DEFAULT(shell.break_ratio);
  CAPSIM_EXPECT_DEFAULT(shell.particle_mass);
  CAPSIM_EXPECT_DEFAULT(shell.next_nearest_bonds);
  CAPSIM_EXPECT_DEFAULT(shell.damping_ratio);
  CAPSIM_EXPECT_DEFAULT(shell.kb());
  CAPSIM_EXPECT_DEFAULT(repulsion.epsilon);
  CAPSIM_EXPECT_DEFAULT(repulsion.sigma_ratio);
  CAPSIM_EXPECT_DEFAULT(repulsion.exponent_a);
  CAPSIM_EXPECT_DEFAULT(repulsion.exponent_b);
  CAPSIM_EXPECT_DEFAULT(repulsion.shift_force);
  CAPSIM_EXPECT_DEFAULT(coupling.virtual_particles);
  CAPSIM_EXPECT_DEFAULT(coupling.no_slip);
  CAPSIM_EXPECT_DEFAULT(plates.model);
  CAPSIM_EXPECT_DEFAULT(plates.drive);
  CAPSIM_EXPECT_DEFAULT(plates.speed);
  CAPSIM_EXPECT_DEFAULT(plates.mass);
  CAPSIM_EXPECT_DEFAULT(plates.force_rate);
  CAPSIM_EXPECT_DEFAULT(plates.max_force);
  CAPSIM_EXPECT_DEFAULT(plates.damping_time);
  CAPSIM_EXPECT_DEFAULT(plates.width);
  CAPSIM_EXPECT_DEFAULT(plates.layers);
  CAPSIM_EXPECT_DEFAULT(plates.clearance);
  CAPSIM_EXPECT_DEFAULT(settle.gravity);
  CAPSIM_EXPECT_DEFAULT(settle.duration);
  CAPSIM_EXPECT_DEFAULT(integrator.mode);
  CAPSIM_EXPECT_DEFAULT(integrator.dt);
  CAPSIM_EXPECT_DEFAULT(integrator.safety);
  CAPSIM_EXPECT_DEFAULT(integrator.dt_max);
  CAPSIM_EXPECT_DEFAULT(integrator.dt_min);
  CAPSIM_EXPECT_DEFAULT(integrator.skin_ratio);
  CAPSIM_EXPECT_DEFAULT(integrator.max_speed);
  CAPSIM_EXPECT_DEFAULT(integrator.max_step_travel);
  CAPSIM_EXPECT_DEFAULT(run.end_displacement);
  CAPSIM_EXPECT_DEFAULT(run.max_time);
  CAPSIM_EXPECT_DEFAULT(run.max_steps);
  CAPSIM_EXPECT_DEFAULT(run.domain_factor);
  CAPSIM_EXPECT_DEFAULT(output.frame_interval);
  CAPSIM_EXPECT_DEFAULT(output.observable_interval);
  CAPSIM_EXPECT_DEFAULT(output.checkpoint_interval);
#undef CAPSIM_EXPECT_DEFAULT
}

TEST(ConfigDefaults, TheReferencePrintsTheInitialisers) {
  // Two defaults checked in the generated text: a changed initialiser changes docs/config.md.
  const std::string doc = config_reference_markdown();
  EXPECT_NE(doc.find("| `plates.damping_time` | s | " + format_number(PlateParams{}.damping_time) + " |"),
            std::string::npos);
  EXPECT_NE(doc.find("| `shell.spring_constant` | N/m | " + format_number(ShellParams::kValidationSpringConstant) +
                     " unless youngs_modulus is set |"),
            std::string::npos);
}

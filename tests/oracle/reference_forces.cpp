#include "oracle/reference_forces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace capsim::oracle {
namespace {

bool is_solid(Kind k) { return k != Kind::Fluid; }
bool is_plate(Kind k) { return k == Kind::LowerPlate || k == Kind::UpperPlate; }

// Lucy kernel, h the support (kernels/lucy_kernel.hpp):
//   W = 105 / (16 pi h^3) (1 + 3q) (1 - q)^3,  dW/dr = -315 / (4 pi h^4) q (1 - q)^2,  q = r/h < 1.
double lucy_w(double r, double h) {
  const double q = r / h;
  if (q >= 1) return 0;
  return 105.0 / (16.0 * M_PI * std::pow(h, 3)) * (1 + 3 * q) * std::pow(1 - q, 3);
}
double lucy_dw(double r, double h) {
  const double q = r / h;
  if (q >= 1) return 0;
  return -315.0 / (4.0 * M_PI * std::pow(h, 4)) * q * std::pow(1 - q, 2);
}
// Wendland C2 kernel (kernels/wendland_c2_kernel.hpp):
//   W = 21 / (2 pi h^3) (1 - q)^4 (1 + 4q),  dW/dr = -210 / (pi h^4) q (1 - q)^3.
double wendland_w(double r, double h) {
  const double q = r / h;
  if (q >= 1) return 0;
  return 21.0 / (2.0 * M_PI * std::pow(h, 3)) * std::pow(1 - q, 4) * (1 + 4 * q);
}
double wendland_dw(double r, double h) {
  const double q = r / h;
  if (q >= 1) return 0;
  return -210.0 / (M_PI * std::pow(h, 4)) * q * std::pow(1 - q, 3);
}
// dW/dr of the force kernel (fluid.kernel).
double force_dw(const SceneConfig& c, double r) {
  const double h = c.support_radius();
  return c.fluid.kernel == SphKernel::WendlandC2 ? wendland_dw(r, h) : lucy_dw(r, h);
}
// How much the rounding of q = r/h is amplified in the gradient's factor
// (1 - q)^n (Lucy n = 2, Wendland C2 n = 3): 1 + n q / (1 - q). The scale of a
// kernel pair is multiplied by it (oracle_test.cpp explains the tolerance).
double edge_conditioning(const SceneConfig& c, double r) {
  const double q = r / c.support_radius(), n = c.fluid.kernel == SphKernel::WendlandC2 ? 3.0 : 2.0;
  return 1.0 + n * q / (1.0 - q);
}
// Quadric kernel (kernels/quadric_kernel.hpp): W = 3465 / (512 pi h^3) (1 - q^2)^4.
double quadric_w(double r, double h) {
  const double q = r / h;
  if (q >= 1) return 0;
  return 3465.0 / (512.0 * M_PI * std::pow(h, 3)) * std::pow(1 - q * q, 4);
}
double density_w(const SceneConfig& c, double r) {
  const double h = c.support_radius();
  switch (c.fluid.density_kernel) {
    case SphKernel::Quadric:
      return quadric_w(r, h);
    case SphKernel::WendlandC2:
      return wendland_w(r, h);
    case SphKernel::Lucy:
      break;
  }
  return lucy_w(r, h);
}

double tait_b(const SceneConfig& c) { return c.fluid.sound_speed * c.fluid.sound_speed * c.fluid.rest_density / 7.0; }

// Monaghan viscosity (sph/artificial_viscosity.hpp), c_i + c_j = 2 c0:
//   v_ij . r_ij < 0:  mu = h v.r / (r^2 + b h^2),  Pi = -alpha (2 c0) mu / (rho_i + rho_j).
double monaghan_pi(const SceneConfig& c, double v_dot_r, double r_sq, double rho_i, double rho_j) {
  if (!(v_dot_r < 0)) return 0;
  const double h = c.support_radius();
  const double mu = h * v_dot_r / (r_sq + c.fluid.viscosity_b * h * h);
  return -c.alpha() * 2.0 * c.fluid.sound_speed * mu / (rho_i + rho_j);
}

bool morris(const SceneConfig& c) { return c.fluid.viscosity_law == ViscosityLaw::Morris; }

// Morris's laminar viscosity (sph/morris_viscosity.hpp), force on i along v_ij = v_i - v_j:
//   F_i = m_i m_j (2 mu) / (rho_i rho_j) (r dW/dr) / (r^2 + b h^2) v_ij.
Vec3 morris_force(const SceneConfig& c, double mm, const Vec3& v_ij, double r, double dw, double rho_i, double rho_j) {
  const double h = c.support_radius();
  return mm * 2.0 * c.fluid.dynamic_viscosity / (rho_i * rho_j) * (r * dw) / (r * r + c.fluid.viscosity_b * h * h) *
         v_ij;
}

// Eq. 12 (repulsion/repulsive_pair.hpp), optionally shifted by F(sigma) = eps (a - b) / sigma.
struct Eq12 {
  double eps, sigma, a, b, f_sigma;
  explicit Eq12(const SceneConfig& c)
      : eps(c.repulsion.epsilon),
        sigma(c.sigma()),
        a(c.repulsion.exponent_a),
        b(c.repulsion.exponent_b),
        f_sigma(c.repulsion.shift_force ? c.repulsion.epsilon * (a - b) / c.sigma() : 0.0) {}
  double energy(double r) const {
    return eps * (std::pow(sigma / r, a) - std::pow(sigma / r, b)) + (r - sigma) * f_sigma;
  }
  // -dE/dr, N (> 0 repulsive)
  double force(double r) const { return eps / r * (a * std::pow(sigma / r, a) - b * std::pow(sigma / r, b)) - f_sigma; }
  // d2E/dr2, N/m
  double curvature(double r) const {
    return eps / (r * r) * (a * (a + 1) * std::pow(sigma / r, a) - b * (b + 1) * std::pow(sigma / r, b));
  }
  // Tolerance scales: the sums of the magnitudes of the parts each value is the difference of
  // (the shifted form near sigma is F(r) - F(sigma), two numbers of 2.7e-8 N that nearly cancel).
  double force_scale(double r) const {
    return eps / r * (a * std::pow(sigma / r, a) + b * std::pow(sigma / r, b)) + f_sigma;
  }
  double energy_scale(double r) const {
    return eps * (std::pow(sigma / r, a) + std::pow(sigma / r, b)) + std::abs(r - sigma) * f_sigma;
  }
  double curvature_scale(double r) const {
    return eps / (r * r) * (a * (a + 1) * std::pow(sigma / r, a) + b * (b + 1) * std::pow(sigma / r, b));
  }
};

// Adds the pair force F_i = s (x_i - x_j), F_j = -F_i, with its tolerance scale.
void add_pair(Term& t, std::size_t i, std::size_t j, const Vec3& d, double s, double scale) {
  t.force[i] += s * d;
  t.force[j] -= s * d;
  t.force_scale[i] += scale;
  t.force_scale[j] += scale;
}
// A pair force not along d (the Morris viscosity): f on i, -f on j; scale |f| x the kernel's edge conditioning.
void add_pair_force(Term& t, std::size_t i, std::size_t j, const Vec3& f, double conditioning) {
  t.force[i] += f;
  t.force[j] -= f;
  t.force_scale[i] += f.norm() * conditioning;
  t.force_scale[j] += f.norm() * conditioning;
}
void add_stiffness(Term& t, std::size_t i, std::size_t j, double k, double scale) {
  t.stiffness[i] += k;
  t.stiffness[j] += k;
  t.stiffness_scale[i] += scale;
  t.stiffness_scale[j] += scale;
}
// Eq. 12 between i and j at distance r.
void add_repulsion(Term& t, const Eq12& rep, std::size_t i, std::size_t j, const Vec3& d, double r) {
  add_pair(t, i, j, d, rep.force(r) / r, rep.force_scale(r));
  add_stiffness(t, i, j, std::abs(rep.curvature(r)), rep.curvature_scale(r));
  t.energy += rep.energy(r);
  t.energy_scale += rep.energy_scale(r);
}

}  // namespace

void Term::add(const Term& o) {
  for (std::size_t i = 0; i < force.size(); ++i) {
    force[i] += o.force[i];
    stiffness[i] += o.stiffness[i];
    force_scale[i] += o.force_scale[i];
    stiffness_scale[i] += o.stiffness_scale[i];
  }
  energy += o.energy;
  energy_scale += o.energy_scale;
  on_upper += o.on_upper;
  on_lower += o.on_lower;
  upper_stiffness += o.upper_stiffness;
  on_upper_scale += o.on_upper_scale;
  on_lower_scale += o.on_lower_scale;
  upper_stiffness_scale += o.upper_stiffness_scale;
}

double pressure(const SceneConfig& c, double rho) {
  return tait_b(c) * (std::pow(rho / c.fluid.rest_density, 7) - 1.0);
}

std::vector<double> density(const State& s) {
  const ParticleSystem& p = s.particles;
  const SceneConfig& c = s.config;
  const double h_sq = c.support_radius() * c.support_radius();
  std::vector<double> rho(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid || !p.active[i]) continue;
    const double m = p.mass[i];  // every fluid particle, and every virtual one, has the fluid mass
    rho[i] = m * density_w(c, 0.0);
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (j == i || !p.active[j]) continue;
      if (is_solid(p.kind[j]) && !c.coupling.virtual_particles) continue;
      const double r_sq = (p.position[i] - p.position[j]).squaredNorm();
      if (r_sq < h_sq) rho[i] += m * density_w(c, std::sqrt(r_sq));
    }
  }
  return rho;
}

double fluid_internal_energy(const State& s, const std::vector<double>& rho) {
  const ParticleSystem& p = s.particles;
  const double rho0 = s.config.fluid.rest_density, b = tait_b(s.config);
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid || !p.active[i]) continue;
    const double x = rho[i] / rho0;
    e += p.mass[i] * b / rho0 * ((std::pow(x, 6) - 1.0) / 6.0 + 1.0 / x - 1.0);
  }
  return e;
}

Term sph_fluid(const State& s, const std::vector<double>& rho) {
  const ParticleSystem& p = s.particles;
  const SceneConfig& c = s.config;
  const double h = c.support_radius(), b = tait_b(c);
  Term t(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid || !p.active[i]) continue;
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (p.kind[j] != Kind::Fluid || !p.active[j]) continue;
      const Vec3 d = p.position[i] - p.position[j];
      const double r_sq = d.squaredNorm();
      if (!(r_sq < h * h)) continue;
      const double r = std::sqrt(r_sq);
      const double pi_ij =
          morris(c) ? 0.0 : monaghan_pi(c, (s.velocity[i] - s.velocity[j]).dot(d), r_sq, rho[i], rho[j]);
      const double pi = pressure(c, rho[i]), pj = pressure(c, rho[j]);
      const double mm = p.mass[i] * p.mass[j];
      // F_i = -m_i m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W,  grad_i W = dW/dr (x_i - x_j)/r
      const double g = force_dw(c, r) / r;
      const double s_ij = -mm * (pi / (rho[i] * rho[i]) + pj / (rho[j] * rho[j]) + pi_ij) * g;
      // Scale: pressures replaced by |P| + B, the EOS's own scale (P = B (x^7 - 1) cancels near rho0).
      const double scale =
          mm * ((std::abs(pi) + b) / (rho[i] * rho[i]) + (std::abs(pj) + b) / (rho[j] * rho[j]) + std::abs(pi_ij)) *
          std::abs(g) * r * edge_conditioning(c, r);
      add_pair(t, i, j, d, s_ij, scale);
      if (morris(c))
        add_pair_force(t, i, j, morris_force(c, mm, s.velocity[i] - s.velocity[j], r, force_dw(c, r), rho[i], rho[j]),
                       edge_conditioning(c, r));
    }
  }
  return t;
}

Term coupling(const State& s, const std::vector<double>& rho, CouplingPart part) {
  const ParticleSystem& p = s.particles;
  const SceneConfig& c = s.config;
  const double h = c.support_radius(), b = tait_b(c);
  const Eq12 rep(c);
  const bool repel = c.repulsion.epsilon > 0 && part != CouplingPart::Virtual;
  const bool virtuals = c.coupling.virtual_particles && part != CouplingPart::Contact;
  Term t(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid || !p.active[i]) continue;
    const double m = p.mass[i];
    const double pi = pressure(c, rho[i]);
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (!is_solid(p.kind[j]) || !p.active[j]) continue;
      const Vec3 d = p.position[i] - p.position[j];
      const double r_sq = d.squaredNorm();
      const double r = std::sqrt(r_sq);
      if (virtuals && r_sq < h * h) {
        // Virtual particle j: F_i = -m_f^2 (P_i/rho_i^2 + Pi_ij) grad_i W, Pi_ij with v_j and rho_j = rho_i.
        // Morris (D69): the virtual particle with the fluid's mass and viscosity and rho_j = rho_i.
        const double pi_ij = c.coupling.no_slip && !morris(c)
                                 ? monaghan_pi(c, (s.velocity[i] - s.velocity[j]).dot(d), r_sq, rho[i], rho[i])
                                 : 0.0;
        if (c.coupling.no_slip && morris(c))
          add_pair_force(t, i, j,
                         morris_force(c, m * m, s.velocity[i] - s.velocity[j], r, force_dw(c, r), rho[i], rho[i]),
                         edge_conditioning(c, r));
        const double g = force_dw(c, r) / r;
        add_pair(t, i, j, d, -m * m * (pi / (rho[i] * rho[i]) + pi_ij) * g,
                 m * m * ((std::abs(pi) + b) / (rho[i] * rho[i]) + std::abs(pi_ij)) * std::abs(g) * r *
                     edge_conditioning(c, r));
      }
      if (repel && r_sq < rep.sigma * rep.sigma) add_repulsion(t, rep, i, j, d, r);
    }
  }
  return t;
}

// One bond's law (shell.bond_law): force along e = (x_i - x_j)/r (N, < 0 pulls
// i towards j), |d2U/dr2| (N/m) and U (J).
struct Spring {
  double force, stiffness, energy;
};
Spring spring(const SceneConfig& c, double r, double r0) {
  const double kb = c.shell.kb(), x = r - r0;
  if (c.shell.bond_law == BondLaw::Harmonic) return {-2.0 * kb * x, 2.0 * kb, kb * x * x};
  // Bilinear (lsm/bilinear_bond.hpp): harmonic to r_s, then a tension falling linearly to 0 at r_b.
  const double rs = *c.shell.soften_ratio * r0, rb = c.shell.break_ratio * r0;
  const double xs = rs - r0, slope = 2.0 * kb * xs / (rb - rs);  // N/m, of the falling branch
  if (r <= rs) return {-2.0 * kb * x, 2.0 * kb, kb * x * x};
  if (r >= rb) return {0.0, 0.0, kb * xs * xs + 0.5 * 2.0 * kb * xs * (rb - rs)};
  const double tension = slope * (rb - r);
  // U = U(r_s) + area of the trapezoid between r_s and r under the tension.
  return {-tension, slope, kb * xs * xs + 0.5 * (2.0 * kb * xs + tension) * (r - rs)};
}

Term bonds(const State& s) {
  const ParticleSystem& p = s.particles;
  const SceneConfig& c = s.config;
  const double kb = c.shell.kb();
  // Critical damping of one bond: stiffness 2 kb, reduced mass m/2 (lsm/harmonic_bond.hpp).
  const double gamma = c.shell.damping_ratio * 2.0 * std::sqrt(2.0 * kb * 0.5 * c.shell.particle_mass);
  Term t(p.size());
  for (std::size_t bi = 0; bi < s.bonds.size(); ++bi) {
    if (s.bonds.broken_step()[bi] >= 0) continue;
    const std::size_t i = s.bonds.i(bi), j = s.bonds.j(bi);
    if (!p.active[i] || !p.active[j]) continue;  // a particle that left takes its bonds with it
    const Vec3 d = p.position[i] - p.position[j];
    const double r = d.norm(), r0 = s.bonds.r0(bi);
    const Vec3 e = d / r;
    const Spring law = spring(c, r, r0);
    // F_i = law.force e - gamma ((v_i - v_j) . e) e
    const double dashpot = -gamma * (s.velocity[i] - s.velocity[j]).dot(e);
    add_pair(t, i, j, e, law.force + dashpot, std::abs(law.force) + std::abs(dashpot));
    add_stiffness(t, i, j, law.stiffness, law.stiffness);
    t.energy += law.energy;
    t.energy_scale += law.energy;
  }
  return t;
}

// The breaking length of bond bi from the config (shell.break_length, shell.breakable_bonds) and the
// bond's type as the builder laid it.
double breaking_length(const State& s, std::size_t bi) {
  const ShellParams& sh = s.config.shell;
  const bool nearest = s.bonds.type(bi) == BondType::Nearest;
  if (!nearest && sh.breakable_bonds == BreakableBonds::Nearest) return std::numeric_limits<double>::infinity();
  if (sh.break_length == BreakLength::OwnLength) return sh.break_ratio * s.bonds.r0(bi);
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t b = 0; b < s.bonds.size(); ++b)
    if ((s.bonds.type(b) == BondType::Nearest) == nearest) {
      sum += s.bonds.r0(b);
      ++count;
    }
  return sh.break_ratio * sum / double(count);
}

std::vector<std::size_t> bonds_to_break(const State& s) {
  std::vector<std::size_t> out;
  for (std::size_t bi = 0; bi < s.bonds.size(); ++bi) {
    if (s.bonds.broken_step()[bi] >= 0) continue;
    const double r = (s.particles.position[s.bonds.i(bi)] - s.particles.position[s.bonds.j(bi)]).norm();
    if (r > breaking_length(s, bi)) out.push_back(bi);
  }
  return out;
}

Term shell_plate(const State& s) {
  const ParticleSystem& p = s.particles;
  const SceneConfig& c = s.config;
  Term t(p.size());
  if (c.plates.model != PlateModel::Particles || !(c.repulsion.epsilon > 0)) return t;
  const Eq12 rep(c);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Shell || !p.active[i]) continue;
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (!is_plate(p.kind[j]) || !p.active[j]) continue;
      const Vec3 d = p.position[i] - p.position[j];
      const double r_sq = d.squaredNorm();
      if (!(r_sq < rep.sigma * rep.sigma)) continue;
      add_repulsion(t, rep, i, j, d, std::sqrt(r_sq));
    }
  }
  return t;
}

Term walls(const State& s) {
  const ParticleSystem& p = s.particles;
  const SceneConfig& c = s.config;
  Term t(p.size());
  if (c.plates.model != PlateModel::Wall || !(c.repulsion.epsilon > 0)) return t;
  const Eq12 rep(c);
  // Each plate layer k sits k dL behind its contact plane; the particle feels Eq. 12 at its normal distance.
  for (std::size_t i = 0; i < p.size(); ++i) {
    if ((p.kind[i] != Kind::Fluid && p.kind[i] != Kind::Shell) || !p.active[i]) continue;
    const double z = p.position[i].z();
    for (int k = 0; k < c.plates.layers; ++k) {
      const double d_low = z - s.lower_plate_z + k * c.lattice.spacing;
      const double d_up = s.upper_plate_z - z + k * c.lattice.spacing;
      if (d_low < rep.sigma) {
        const double f = rep.force(d_low);
        t.force[i].z() += f;
        t.force_scale[i] += rep.force_scale(d_low);
        t.on_lower -= f;
        t.on_lower_scale += rep.force_scale(d_low);
        t.stiffness[i] += std::abs(rep.curvature(d_low));
        t.stiffness_scale[i] += rep.curvature_scale(d_low);
        t.energy += rep.energy(d_low);
        t.energy_scale += rep.energy_scale(d_low);
      }
      if (d_up < rep.sigma) {
        const double f = rep.force(d_up);
        t.force[i].z() -= f;
        t.force_scale[i] += rep.force_scale(d_up);
        t.on_upper += f;
        t.on_upper_scale += rep.force_scale(d_up);
        t.stiffness[i] += std::abs(rep.curvature(d_up));
        t.stiffness_scale[i] += rep.curvature_scale(d_up);
        t.upper_stiffness += std::abs(rep.curvature(d_up));
        t.upper_stiffness_scale += rep.curvature_scale(d_up);
        t.energy += rep.energy(d_up);
        t.energy_scale += rep.energy_scale(d_up);
      }
    }
  }
  return t;
}

Term gravity(const State& s) {
  const ParticleSystem& p = s.particles;
  Term t(p.size());
  const double g = s.config.settle.gravity;
  if (!(g > 0)) return t;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if ((p.kind[i] != Kind::Fluid && p.kind[i] != Kind::Shell) || !p.active[i]) continue;
    t.force[i].z() -= p.mass[i] * g;
    t.force_scale[i] += p.mass[i] * g;
    t.energy += p.mass[i] * g * p.position[i].z();
    t.energy_scale += std::abs(p.mass[i] * g * p.position[i].z());
  }
  return t;
}

Term all_terms(const State& s, const std::vector<double>& rho) {
  Term t(s.particles.size());
  if (s.particles.fluid.size() > 0) {
    t.add(sph_fluid(s, rho));
    t.add(coupling(s, rho));
  }
  t.add(bonds(s));
  t.add(shell_plate(s));
  t.add(walls(s));
  t.add(gravity(s));
  return t;
}

Term fast_class(const State& s, const std::vector<double>& rho) {
  Term t(s.particles.size());
  if (s.particles.fluid.size() > 0) t.add(coupling(s, rho, CouplingPart::Contact));
  t.add(bonds(s));
  t.add(shell_plate(s));
  t.add(walls(s));
  return t;
}

Term slow_class(const State& s, const std::vector<double>& rho) {
  Term t(s.particles.size());
  if (s.particles.fluid.size() > 0) {
    t.add(sph_fluid(s, rho));
    t.add(coupling(s, rho, CouplingPart::Virtual));
  }
  t.add(gravity(s));
  return t;
}

Limits stability_limits(const State& s, const Term& all, const std::vector<double>& rho, double plate_stiffness) {
  const ParticleSystem& p = s.particles;
  const SceneConfig& c = s.config;
  const bool fluid = p.fluid.size() > 0;
  const double length = fluid ? c.support_radius() : c.lattice.spacing;
  double v_max = 0, a_max = 0, omega_sq = 0, rho_max = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if ((p.kind[i] != Kind::Fluid && p.kind[i] != Kind::Shell) || !p.active[i]) continue;
    v_max = std::max(v_max, p.velocity[i].norm());
    a_max = std::max(a_max, all.force[i].norm() / p.mass[i]);
    omega_sq = std::max(omega_sq, 2.0 * all.stiffness[i] / p.mass[i]);  // Gershgorin bound
    if (p.kind[i] == Kind::Fluid) rho_max = std::max(rho_max, rho[i]);
  }
  if (c.plates.drive == PlateDrive::Force) omega_sq = std::max(omega_sq, 2.0 * plate_stiffness / c.plates.mass);
  Limits l;
  if (fluid) {
    // Sound speed at the densest particle: c^2 = dP/drho = c0^2 x^6 (Tait, gamma = 7), never below c0.
    const double x = rho_max / c.fluid.rest_density;
    const double sound = c.fluid.sound_speed * std::max(1.0, std::pow(x, 3));
    l.acoustic = length / (sound + v_max);
    // The kinematic viscosity the artificial viscosity stands for, Eq. 5: nu = alpha h c0 / 8; Morris's mu / rho0.
    const double nu = morris(c) ? c.fluid.dynamic_viscosity / c.fluid.rest_density
                                : c.alpha() * c.support_radius() * c.fluid.sound_speed / 8.0;
    if (nu > 0) l.viscous = length * length / (8.0 * nu);
  }
  if (omega_sq > 0) l.stiffness = 2.0 / std::sqrt(omega_sq);
  if (a_max > 0) l.force = std::sqrt(length / a_max);
  return l;
}

}  // namespace capsim::oracle

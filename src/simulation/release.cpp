#include "simulation/release.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace capsim {
namespace {

constexpr int kThetaBins = 12, kPhiBins = 24;

int direction_bin(const Vec3& d, double r) {
  const double cos_t = std::clamp(d.z() / r, -1.0, 1.0);
  const int it = std::min(kThetaBins - 1, static_cast<int>((cos_t + 1.0) * 0.5 * kThetaBins));
  const double phi = std::atan2(d.y(), d.x()) + M_PI;
  const int ip = std::min(kPhiBins - 1, static_cast<int>(phi / (2 * M_PI) * kPhiBins));
  return it * kPhiBins + ip;
}

}  // namespace

ReleaseState classify_release(const ParticleSystem& p, double spacing) {
  ReleaseState s;
  s.released.assign(p.size(), 0);
  std::size_t n_shell = 0;
  for (auto i = p.shell.begin; i < p.shell.end; ++i)
    if (p.active[i]) {
      s.shell_centroid += p.position[i];
      ++n_shell;
    }
  if (n_shell == 0) {
    for (auto i = p.fluid.begin; i < p.fluid.end; ++i) s.released[i] = 1;
    s.count = p.fluid.size();
    return s;
  }
  s.shell_centroid /= double(n_shell);
  std::array<double, kThetaBins * kPhiBins> envelope{};
  double mean_r = 0;
  for (auto i = p.shell.begin; i < p.shell.end; ++i) {
    if (!p.active[i]) continue;
    const Vec3 d = p.position[i] - s.shell_centroid;
    const double r = d.norm();
    mean_r += r;
    if (r > 0) envelope[direction_bin(d, r)] = std::max(envelope[direction_bin(d, r)], r);
  }
  mean_r /= double(n_shell);
  for (auto i = p.fluid.begin; i < p.fluid.end; ++i) {
    bool out = !p.active[i];
    if (!out) {
      const Vec3 d = p.position[i] - s.shell_centroid;
      const double r = d.norm();
      const double limit = r > 0 ? envelope[direction_bin(d, r)] : 0.0;
      out = limit > 0 ? r > limit + spacing : r > mean_r;
    }
    s.released[i] = out;
    s.count += out;
  }
  return s;
}

}  // namespace capsim

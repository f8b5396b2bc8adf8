"""The points of the speed-against-error study (docs/convergence.md, `make -C paper
convergence`): every sweep, its points, the `--set` overrides of each point
and the reference point each sweep is measured against.

One numerical or model choice is varied at a time around a base point: the
validation preset (paper/scenes/validation.ini) at full resolution, or the
same capsule at the coarse QUICK spacing. Decisions: paper/DEVIATIONS.md D50-D53.

  convergence_points.py --mode quick --names        the run names (Makefile)
  convergence_points.py --mode quick --sets NAME    that run's --set arguments
"""
import argparse
import collections
import sys

# Validation preset values the resolution scaling is anchored at (D51).
DL_PAPER = 1.07e-6        # m, lattice.spacing of validation.ini
KB_PAPER = 4.67           # N/m
MASS_PAPER = 2.7e-15      # kg, shell particle
EPS_PAPER = 5e-15         # J
SHELL_T0 = 2.5e-6         # m, (31 - 26) um / 2
DL_QUICK = 1.6e-6         # m, the paper stage's QUICK spacing (D15)

# Displacement window of the study (D52): long enough to pass the first
# broken bond (26-32 % of H0) and, at full resolution, the 45 % force point.
END_DISP = {"quick": 0.35, "full": 0.5}

# Output only (the dynamics do not depend on it, src/run/run_scene.cpp):
# observables 4x denser than the default for the smoothed force, and no
# particle frames between the first and the last.
OUTPUT_SETS = {"output.observable_interval": 2.5e-7, "output.frame_interval": 1.0}

# A relative change far below any physical effect: how far do two runs that
# differ only by rounding drift apart (noise floor, D53)? Also the noise twins'
# change of the paper stage (noise_twin.py, D61).
NOISE_REL = 1e-12
PLATE_SPEED = 0.1         # m/s, validation.ini


def sig4(x):
    """x to 4 significant digits: the values a scene file (presets/) can
    state exactly, so a preset and its sweep point are the same run."""
    return float("%.4g" % x)


def resolution_sets(dl):
    """lattice.spacing dl for the same material (D51): E, the shell's density
    and the repulsion's energy density fixed, so kb ~ dL, m ~ dL^3, eps ~ dL^3."""
    dl = sig4(dl)
    s = dl / DL_PAPER
    return collections.OrderedDict([
        ("lattice.spacing", dl),
        ("shell.spring_constant", sig4(KB_PAPER * s)),
        ("shell.particle_mass", sig4(MASS_PAPER * s ** 3)),
        ("repulsion.epsilon", sig4(EPS_PAPER * s ** 3)),
    ])


def window_sets(mode):
    sets = collections.OrderedDict([("run.end_displacement", END_DISP[mode])])
    sets.update(OUTPUT_SETS)
    return sets


def base_sets(mode):
    sets = collections.OrderedDict()
    if mode == "quick":
        sets.update(resolution_sets(DL_QUICK))
    sets.update(window_sets(mode))
    return sets


# A point whose sets hold this key runs that scene file (the presets) with
# only the window and output sets.
SCENE_KEY = "@scene"


class Sweep:
    """One choice varied alone: (value, run name, overrides) per point."""

    def __init__(self, key, title, unit, numerical, ref_value, log_x=True):
        self.key, self.title, self.unit = key, title, unit
        self.numerical = numerical        # part of the Pareto front
        self.ref_value = ref_value
        self.log_x = log_x
        self.points = []                  # (value, run name, dict of sets)

    def add(self, value, name, sets):
        self.points.append((value, name, sets))

    @property
    def ref_name(self):
        for v, n, _ in self.points:
            if v == self.ref_value:
                return n
        raise KeyError("sweep %s has no reference point %r" % (self.key, self.ref_value))


def g(x):
    return "%g" % x


def sweeps(mode):
    """The sweeps of one mode, in display order. The base point is named
    'base' in every sweep it belongs to (one run)."""
    quick = mode == "quick"
    dl_base = DL_QUICK if quick else DL_PAPER
    out = []

    # Fixed timestep, from the paper's 1e-10 s (full) to past the stability
    # limit. The adaptive step's Gershgorin bound (5.7e-9 s full, 8.5e-9 s
    # QUICK) is conservative: QUICK runs at 1.2e-8 s still complete.
    dts = ([1e-9, 2e-9, 4e-9, 6e-9, 8e-9, 1e-8, 1.2e-8, 1.5e-8, 2e-8, 2.5e-8, 3e-8] if quick else
           [1e-10, 3e-10, 1e-9, 2e-9, 4e-9, 6e-9, 8e-9, 1e-8, 1.2e-8, 1.5e-8, 2e-8])
    s = Sweep("dt", "fixed timestep dt", "s", True, dts[0])
    for dt in dts:
        s.add(dt, "dt-" + g(dt), {"integrator.timestep": "fixed", "integrator.dt": dt})
    out.append(s)

    s = Sweep("safety", "adaptive timestep, safety factor", "1", True, 0.125, log_x=False)
    for f in (0.125, 0.25, 0.5, 0.75, 1.0):
        s.add(f, "base" if f == 0.5 else "safety-" + g(f), {"integrator.safety": f})
    out.append(s)

    # Resolution: the 2.5 um shell holds t0/dL lattice layers; 2..5 layers
    # are dL = t0/n (D51). The finest point is the reference.
    if quick:
        dls = [2.5e-6, 2.0e-6, DL_QUICK, SHELL_T0 / 2]
    else:
        dls = [DL_QUICK, SHELL_T0 / 2, DL_PAPER] + [sig4(SHELL_T0 / n) for n in (3, 4, 5)]
    s = Sweep("dl", "lattice spacing dL (t0/dL shell layers)", "m", True, min(dls))
    for dl in dls:
        name = "base" if dl == dl_base else "dl-%.4gum" % (dl * 1e6)
        s.add(dl, name, resolution_sets(dl))
    out.append(s)

    s = Sweep("hdl", "kernel support h/dL", "1", True, 2.2, log_x=False)
    for r in (1.1, 1.5, 1.8, 2.2):
        s.add(r, "base" if r == 1.1 else "hdl-" + g(r), {"fluid.support_ratio": r})
    out.append(s)

    c0s = [1.1, 11, 110, 350, 1100] if quick else [1.1, 3.5, 11, 35, 110, 350, 1100]
    s = Sweep("c0", "speed of sound c0", "m/s", False, 1100)
    for c in c0s:
        s.add(c, "base" if c == 1.1 else "c0-" + g(c), {"fluid.sound_speed": c})
    out.append(s)

    s = Sweep("speed", "plate speed", "m/s", False, 0.025)
    for v in (0.2, 0.1, 0.05, 0.025):
        s.add(v, "base" if v == PLATE_SPEED else "speed-" + g(v), {"plates.speed": v})
    out.append(s)

    s = Sweep("rep", "repulsion exponents a/b", "1", False, 12, log_x=False)
    for a, b in ((12, 6), (8, 4), (4, 2), (1, 0)):
        s.add(a, "base" if a == 12 else "rep-%d-%d" % (a, b),
              {"repulsion.exponent_a": a, "repulsion.exponent_b": b})
    out.append(s)

    # Noise floor: the base point again with one input changed by 1e-12.
    mass = resolution_sets(dl_base)["shell.particle_mass"]
    s = Sweep("noise", "base, one input x (1 + 1e-12)", "-", False, 0, log_x=False)
    s.add(0, "base", {})
    s.add(1, "noise-mass", {"shell.particle_mass": mass * (1 + NOISE_REL)})
    s.add(2, "noise-speed", {"plates.speed": PLATE_SPEED * (1 + NOISE_REL)})
    out.append(s)

    # The presets (presets/*.ini, D54), full resolution only. `paper` and
    # `converged` state exactly the sets of the base and the dL = t0/3 point
    # and are those runs (convergence.py checks that the files resolve to
    # the same configuration); `fast` runs from its own file.
    # Their errors are against the finest resolution point (the finest run
    # so far stands in with convergence-partial).
    if not quick:
        s = Sweep("preset", "preset", "-", False, 4, log_x=False)
        for i, (preset, name) in enumerate(PRESETS.items()):
            sets = ({SCENE_KEY: preset_file(preset)} if name.startswith("preset-") else
                    {} if name == "base" else resolution_sets(DL_CONVERGED))
            s.add(i, name, sets)
        for i, n in ((3, 4), (4, 5)):
            dl = sig4(SHELL_T0 / n)
            s.add(i, "dl-%.4gum" % (dl * 1e6), resolution_sets(dl))
        out.append(s)
    return out


SCENE = "scenes/validation.ini"
DL_CONVERGED = sig4(SHELL_T0 / 3)
# preset -> its run in the full study
PRESETS = collections.OrderedDict([("fast", "preset-fast"), ("paper", "base"),
                                   ("converged", "dl-%.4gum" % (DL_CONVERGED * 1e6))])


def preset_file(preset):
    return "../presets/%s.ini" % preset


def runs(mode):
    """Run name -> (scene file relative to paper/, full --set dict: the base
    sets, then the point's own)."""
    out = collections.OrderedDict()
    for sw in sweeps(mode):
        for _, name, sets in sw.points:
            scene = sets.get(SCENE_KEY, SCENE)
            full = base_sets(mode) if scene == SCENE else window_sets(mode)
            if name != "base":
                full.update((k, v) for k, v in sets.items() if k != SCENE_KEY)
            if name in out and out[name] != (scene, full):
                raise ValueError("run %s defined twice with different sets" % name)
            out[name] = (scene, full)
    return out


def set_value(v):
    return repr(v) if isinstance(v, float) else str(v)


def set_args(sets):
    return " ".join("--set %s=%s" % (k, set_value(v)) for k, v in sets.items())


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--mode", choices=("full", "quick"), required=True)
    g_ = p.add_mutually_exclusive_group(required=True)
    g_.add_argument("--names", action="store_true", help="print the run names")
    g_.add_argument("--sets", metavar="NAME", help="print the --set arguments of one run")
    g_.add_argument("--scene", metavar="NAME", help="print the scene file of one run")
    a = p.parse_args()
    r = runs(a.mode)
    if a.names:
        print(" ".join(r))
        return
    name = a.sets or a.scene
    if name not in r:
        print("error: no convergence point '%s' in mode %s (known: %s)" % (name, a.mode, " ".join(r)),
              file=sys.stderr)
        sys.exit(1)
    scene, sets = r[name]
    print(set_args(sets) if a.sets else scene)


if __name__ == "__main__":
    main()

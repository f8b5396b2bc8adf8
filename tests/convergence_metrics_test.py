#!/usr/bin/python3
"""The speed-against-error study's metrics and presets (paper/scripts/convergence*.py,
DEVIATIONS.md D50, D54), on synthetic runs with known answers:
  - the smoothed force of a linear curve is the line itself (window +-1 % H0);
  - the relative L2 distance of F and 1.1 F is 0.1, of F and F is 0;
  - the peak force is the largest smoothed force up to the first broken bond;
  - a speed past integrator.max_speed ends a run as a blow-up;
  - the Pareto front keeps exactly the non-dominated points;
  - every preset file resolves (capsim check) to the configuration of the
    study point that stands for it.
Usage: convergence_metrics_test.py CAPSIM"""
import json
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "paper", "scripts"))
import convergence as cv  # noqa: E402
import convergence_points as cp  # noqa: E402


def fake_run(root, name, disp, force, first_break, speed=None):
    d = os.path.join(root, name)
    os.makedirs(d)
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump({"status": "completed: reached run.end_displacement", "steps": 100,
                   "first_break_displacement": first_break,
                   "particles": {"fluid": 1, "shell": 2, "plate": 3}}, f)
    with open(os.path.join(d, "cost.json"), "w") as f:
        json.dump({"cpu_seconds": 1.0, "wall_seconds": 2.0}, f)
    with open(os.path.join(d, "observables.csv"), "w") as f:
        f.write("displacement_percent,plate_force_N,max_density_deviation,max_speed_m_per_s\n")
        for x, y, v in zip(disp, force, speed if speed is not None else np.zeros_like(disp)):
            f.write("%.15g,%.17g,0.01,%.6g\n" % (100 * x, y, v))
    with h5py.File(os.path.join(d, "run.h5"), "w") as f:
        f.create_group("/parameters/capsim").attrs["config"] = "[integrator]\nmax_speed = 100\n"
    return cv.Point(root, name)


def check(cond, what, failures):
    if not cond:
        failures.append(what)


def metric_checks(failures):
    # Rows 1/40.5 of the smoothing half-width apart: a window centred on a
    # row holds 40 rows on each side, so a linear force averages exactly.
    step = cv.SMOOTH / 40.5
    d = np.arange(0, 0.5 + step / 2, step)
    k = 1e-4                                       # N per unit displacement
    line = k * d
    # Between rows the window can hold one row more on one side: the
    # average is off by at most half a row's change of the force.
    sampling = k * step / 2
    with tempfile.TemporaryDirectory() as tmp:
        fb = d[1215]                               # first broken bond, 30 % of H0
        ref = fake_run(tmp, "ref", d, line, fb)
        f = ref.smoothed([d[405], d[1012], 0.495])
        check(abs(f[0] - k * d[405]) < 1e-15 and abs(f[1] - k * d[1012]) < 1e-15,
              "smoothed linear force is not the line: %s" % f[:2], failures)
        check(np.isnan(f[2]), "smoothed force defined past the end of the run", failures)
        check(abs(ref.values()["F_pk"] - k * fb) <= sampling,
              "peak force %s != force at the first break %s" % (ref.values()["F_pk"], k * fb), failures)
        scaled = fake_run(tmp, "scaled", d, 1.1 * line, fb)
        e = cv.errors_window(scaled, ref, 0.5)
        check(abs(e["L2"] - 0.1) < 1e-9 and abs(e["L2_pre"] - 0.1) < 1e-9,
              "L2 of 1.1 F against F is %s / %s, not 0.1" % (e["L2"], e["L2_pre"]), failures)
        check(abs(e["F30"] - 0.1) < 1e-9 and e["d_pk"] == 0.0, "F30 / d_pk errors wrong: %s" % e, failures)
        same = cv.errors_window(ref, ref, 0.5)
        check(same["L2"] == 0.0, "L2 of a run against itself is %s" % same["L2"], failures)
        # A speed past integrator.max_speed ends the run there, even if capsim did not stop it.
        fast = np.where(d > 0.2, 1e3, 1.0)
        blown = fake_run(tmp, "blown", d, line, fb, speed=fast)
        check(blown.blew_up and abs(blown.d_end - d[d <= 0.2][-1]) < 1e-12,
              "blow-up at 20 %% not detected (blew_up %s, end %s)" % (blown.blew_up, blown.d_end), failures)
    front = cv.pareto_front([(1, 5), (2, 3), (3, 4), (4, 1), (5, 1)])
    check(front == [0, 1, 3], "Pareto front %s, expected [0, 1, 3]" % front, failures)


def resolved(capsim, scene, sets):
    args = [capsim, "check", scene] + cp.set_args(sets).split()
    out = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         universal_newlines=True, cwd=os.path.join(ROOT, "paper"))
    if out.returncode != 0:
        raise SystemExit("capsim check failed: %s\n%s" % (" ".join(args), out.stdout))
    return out.stdout[out.stdout.index("\n["):]


def preset_checks(capsim, failures):
    runs = cp.runs("full")
    for preset, name in cp.PRESETS.items():
        scene, sets = runs[name]
        want = resolved(capsim, scene, sets)
        got = resolved(capsim, cp.preset_file(preset), cp.window_sets("full"))
        check(got == want, "presets/%s.ini does not resolve to run %s" % (preset, name), failures)
    for mode in ("quick", "full"):
        for sw in cp.sweeps(mode):
            check(sw.ref_name in [n for _, n, _ in sw.points], "sweep %s has no reference" % sw.key, failures)


def main():
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    failures = []
    metric_checks(failures)
    preset_checks(os.path.abspath(sys.argv[1]), failures)
    for f in failures:
        print("FAIL: " + f)
    print("%d failure(s)" % len(failures))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Cross-check capsim against LAMMPS on the empty-shell scene.

Exports the scene (capsim export-lammps), runs it with Debian's `lmp` and
with capsim at the same fixed dt and plate speed, and compares the force on
the upper plate over time. Prints the agreement and each code's time per
step. With --check, exits 1 when the curves differ by more than the
tolerance: max |F_capsim - F_lammps| <= 5 % of the peak force and the mean
<= 1 % (measured: 3.8 % and 0.38 %; the codes agree to four digits until
bonds start to break, then the undamped shell's chaotic motion and LAMMPS's
one-break-per-atom-per-step rule make them drift apart).
"""
import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

SETTINGS = ["lattice.spacing=1.6e-6", "integrator.timestep=fixed", "integrator.dt=1e-9",
            "plates.speed=1", "run.end_displacement=0.25"]
MAX_TOL, MEAN_TOL = 0.05, 0.01


def run(cmd, cwd=None):
    start = time.perf_counter()
    subprocess.run(cmd, cwd=cwd, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def lammps_curve(log):
    rows, inside = [], False
    for line in Path(log).read_text().splitlines():
        if line.strip().startswith("Step"):
            inside = True
            continue
        if line.startswith("Loop time"):
            inside = False
        if inside:
            rows.append([float(v) for v in line.split()])
    return np.array(rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--capsim", default=str(Path(__file__).resolve().parents[1] / "build" / "capsim"))
    ap.add_argument("--scene", default=str(Path(__file__).resolve().parents[1] / "paper" / "scenes" / "empty-shell.ini"))
    ap.add_argument("--lmp", default="lmp")
    ap.add_argument("--check", action="store_true", help="exit 1 if the tolerance is exceeded")
    args = ap.parse_args()
    sets = [x for s in SETTINGS for x in ("--set", s)]
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        run([args.capsim, "export-lammps", args.scene, "-o", str(tmp / "lammps"), *sets])
        t_lmp = run([args.lmp, "-in", "in.capsule", "-log", "log.lammps", "-screen", "none"], cwd=tmp / "lammps")
        t_cap = run([args.capsim, "run", args.scene, "-o", str(tmp / "capsim"), *sets, "--set",
                     "output.observable_interval=7.7e-8", "--set", "output.frame_interval=1e-5",
                     "--threads", "1", "--quiet"])
        lmp = lammps_curve(tmp / "lammps" / "log.lammps")
        cap = np.loadtxt(tmp / "capsim" / "observables.csv", delimiter=",", skiprows=1)
    steps = int(lmp[-1, 0])
    f_cap = np.interp(lmp[:, 1], cap[:, 1], cap[:, 5])
    peak = np.abs(lmp[:, 2]).max()
    diff = np.abs(f_cap - lmp[:, 2]) / peak
    print(f"empty shell, {steps} steps at dt = 1e-9 s: LAMMPS peak {peak:.4e} N, capsim peak {f_cap.max():.4e} N")
    print(f"force difference: max {100 * diff.max():.2f} % of peak (tolerance {100 * MAX_TOL:.0f} %), "
          f"mean {100 * diff.mean():.2f} % (tolerance {100 * MEAN_TOL:.0f} %)")
    print(f"time per step (1 thread, whole run incl. start-up): LAMMPS {1e6 * t_lmp / steps:.1f} us, "
          f"capsim {1e6 * t_cap / steps:.1f} us")
    ok = diff.max() <= MAX_TOL and diff.mean() <= MEAN_TOL
    print("cross-check", "passed" if ok else "FAILED")
    return 0 if (ok or not args.check) else 1


if __name__ == "__main__":
    sys.exit(main())

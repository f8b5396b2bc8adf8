#!/usr/bin/python3
"""ms/step of capsim against LAMMPS on the same exported scene, same particles, same steps.

Exports a scene (`capsim export-lammps`, default paper/scenes/validation.ini:
paper resolution, plates starting at contact) with the settings below, then
runs, interleaved (every configuration once per repeat):
  LAMMPS serial     build-lammps/build/lmp            (scripts/build_lammps)
  LAMMPS omp 2t     build-lammps/build-omp/lmp -sf omp -pk omp 2   (scripts/build_lammps --omp)
  capsim 1t, 2t     capsim bench SCENE --set ... --threads T --warmup 0
each for the same number of steps from contact at the same fixed dt. The
timed part is LAMMPS's "Loop time" (the run loop, thermo output only at its
last step) and capsim bench's timed window (the step loop): start-up and
reading the data file are outside both. Prints ms/step per configuration
(median [min-max] over the repeats) and capsim / (the faster LAMMPS).

Settings (docs/performance.md, "Against LAMMPS"): the physics of the filled
cross-check (scripts/lammps_filled_crosscheck.py: no virtual particles in
the coupling, quadric density kernel, fixed dt = 1e-9 s), with the bench's
plate at 2 m/s and r_max = 1.03 r0 so the window has contact and breakage.

  scripts/bench_vs_lammps.py [--steps 2000] [--repeats 5] [--scene FILE] [--json FILE]
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SETTINGS = ["coupling.virtual_particles=false", "fluid.density_kernel=quadric", "integrator.timestep=fixed",
            "integrator.dt=1e-9", "plates.speed=2", "shell.break_ratio=1.03"]
LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
BENCH = re.compile(r"T=(\d+)\s+N=\s*(\d+)\s+([0-9.]+) ms/step")


def lammps(lmp, folder, steps, omp_threads):
    """ms/step of the run loop and the atom count, from LAMMPS's log."""
    cmd = [lmp, "-in", "in.capsule", "-var", "steps", str(steps), "-var", "thermo_every", str(steps),
           "-log", "log.bench", "-screen", "none"]
    env = dict(os.environ)
    if omp_threads:
        cmd[1:1] = ["-sf", "omp", "-pk", "omp", str(omp_threads)]
        env["OMP_NUM_THREADS"] = str(omp_threads)
    subprocess.run(cmd, cwd=folder, env=env, check=True, stdout=subprocess.DEVNULL)
    m = LOOP.search((Path(folder) / "log.bench").read_text())
    if not m or int(m.group(3)) != steps:
        sys.exit(f"bench_vs_lammps: no 'Loop time ... for {steps} steps' in {folder}/log.bench")
    return 1e3 * float(m.group(1)) / steps, int(m.group(4))


def capsim(exe, scene, steps, threads):
    """ms/step of capsim bench's window (no warm-up: the same steps from contact as LAMMPS) and N."""
    sets = [x for s in SETTINGS for x in ("--set", s)]
    out = subprocess.run([exe, "bench", scene, *sets, "--steps", str(steps), "--warmup", "0", "--repeats", "1",
                          "--threads", str(threads)], check=True, capture_output=True, text=True).stdout
    m = BENCH.search(out)
    if not m:
        sys.exit(f"bench_vs_lammps: no ms/step in capsim bench's output:\n{out}")
    return float(m.group(3)), int(m.group(2))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--capsim", default=str(ROOT / "build" / "capsim"))
    ap.add_argument("--lmp", default=str(ROOT / "build-lammps" / "build" / "lmp"))
    ap.add_argument("--lmp-omp", default=str(ROOT / "build-lammps" / "build-omp" / "lmp"))
    ap.add_argument("--scene", default=str(ROOT / "paper" / "scenes" / "validation.ini"))
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--omp-threads", type=int, default=2)
    ap.add_argument("--json", help="write every run and the medians here")
    a = ap.parse_args()
    for exe in (a.capsim, a.lmp, a.lmp_omp):
        if not os.access(exe, os.X_OK):
            sys.exit(f"bench_vs_lammps: {exe} is not there (scripts/build, scripts/build_lammps [--omp])")
    t = a.omp_threads
    configs = [("capsim 1t", lambda f: capsim(a.capsim, a.scene, a.steps, 1)),
               (f"capsim {t}t", lambda f: capsim(a.capsim, a.scene, a.steps, t)),
               ("LAMMPS serial", lambda f: lammps(a.lmp, f, a.steps, 0)),
               (f"LAMMPS omp {t}t", lambda f: lammps(a.lmp_omp, f, a.steps, t))]
    with tempfile.TemporaryDirectory(prefix="bench_vs_lammps_") as tmp:
        folder = Path(tmp) / "lammps"
        sets = [x for s in SETTINGS for x in ("--set", s)]
        subprocess.run([a.capsim, "export-lammps", a.scene, *sets, "-o", str(folder)], check=True,
                       stdout=subprocess.DEVNULL)
        runs = {name: [] for name, _ in configs}
        particles = {}
        for r in range(a.repeats):
            for name, fn in configs:
                t0 = time.monotonic()
                ms, n = fn(folder)
                runs[name].append(ms)
                particles[name] = n
                print(f"# repeat {r + 1}/{a.repeats} {name:<14} {ms:7.3f} ms/step  N {n}  "
                      f"({time.monotonic() - t0:.1f} s)", file=sys.stderr, flush=True)
    if len(set(particles.values())) != 1:
        sys.exit(f"bench_vs_lammps: the codes ran different particle counts: {particles}")
    med = {name: statistics.median(v) for name, v in runs.items()}
    best = min((name for name in med if name.startswith("LAMMPS")), key=med.get)
    print(f"{os.path.relpath(a.scene, ROOT)} with {' '.join(SETTINGS)}: N = {next(iter(particles.values()))}, "
          f"{a.steps} steps from contact, {a.repeats} interleaved repeats; median [min-max]")
    print(f"| configuration | ms/step | / {best} |")
    print("|---|---|---|")
    for name, v in runs.items():
        print(f"| {name} | {med[name]:.3f} [{min(v):.3f}-{max(v):.3f}] | {med[name] / med[best]:.2f} |")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"scene": a.scene, "settings": SETTINGS, "steps": a.steps, "particles": particles,
                       "ms_per_step": runs, "median": med, "lammps_best": best}, f, indent=1)


if __name__ == "__main__":
    main()

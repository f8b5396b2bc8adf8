#!/usr/bin/python3
"""Time and error of multiple time stepping (integrator.respa = K) on one scene: runs it at each K
and prints, per K, the wall and CPU time, the steps, the fast and the outer dt, and the peak force, the first
broken bond and the rupture against K = 1 (docs/convergence.md, "Multiple time stepping").

  scripts/respa_table.py [--capsim BUILD/capsim] [--scene paper/scenes/validation.ini]
                         [--set KEY=VALUE]... [--k 1,2,4,8] [--threads 1] [--work DIR] [--json FILE]

Default: the validation capsule at QUICK resolution (--set lattice.spacing=1.6e-6). The K = 1 run
is the reference; each error is |value(K) - value(1)|, relative for the forces, in points of H0
for the displacements. A run folder under --work that holds a finished run of the same command is read,
not run again; one of another command is deleted and run again."""
import argparse
import json
import os
import shutil
import subprocess
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))


def run(capsim, scene, settings, k, threads, folder):
    summary = os.path.join(folder, "summary.json")
    cmd = [capsim, "run", scene, "-o", folder, "--threads", str(threads), "--quiet"]
    for s in settings + ["integrator.respa=%d" % k]:
        cmd += ["--set", s]
    stamp = os.path.join(folder, "respa_table.cmd")
    if os.path.exists(summary) and os.path.exists(stamp) and open(stamp).read() == " ".join(cmd):
        return json.load(open(summary))
    if os.path.exists(folder):
        shutil.rmtree(folder)  # another command's run: made again
    before = os.times()
    subprocess.run(cmd, check=False)  # a failed run still writes its summary (its status says how it ended)
    after = os.times()
    # CPU seconds of the run (user + system): on a shared machine a steadier cost than the wall time.
    cpu = (after.children_user - before.children_user) + (after.children_system - before.children_system)
    with open(os.path.join(folder, "respa_table_cpu_s"), "w") as f:
        f.write("%.3f\n" % cpu)
    with open(stamp, "w") as f:
        f.write(" ".join(cmd))
    return json.load(open(summary))


def cpu_seconds(folder):
    path = os.path.join(folder, "respa_table_cpu_s")
    return float(open(path).read()) if os.path.exists(path) else None


def relative(a, b):
    if a is None or b is None or b == 0:
        return None
    return abs(a - b) / abs(b)


def points(a, b):
    if a is None or b is None or a < 0 or b < 0:
        return None
    return 100.0 * abs(a - b)


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--capsim", default=os.path.join(ROOT, "build", "capsim"))
    ap.add_argument("--scene", default=os.path.join(ROOT, "paper", "scenes", "validation.ini"))
    ap.add_argument("--set", action="append", default=None, metavar="KEY=VALUE",
                    help="scene settings of every run (default: lattice.spacing=1.6e-6, QUICK)")
    ap.add_argument("--k", default="1,2,4,8", help="the values of integrator.respa, the first is the reference")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--work", default="/tmp/capsim_respa_table")
    ap.add_argument("--json", help="also write the table as JSON here")
    args = ap.parse_args()
    settings = args.set if args.set is not None else ["lattice.spacing=1.6e-6"]
    ks = [int(k) for k in args.k.split(",")]
    rows = []
    for k in ks:
        folder = os.path.join(args.work, "respa-%d" % k)
        s = run(args.capsim, args.scene, settings, k, args.threads, folder)
        rows.append({"k": k, "status": s["status"], "wall_s": s["wall_seconds"], "cpu_s": cpu_seconds(folder),
                     "steps": s["steps"],
                     "dt_min_s": s["dt_min_s"], "dt_max_s": s["dt_max_s"], "peak_force_N": s.get("peak_force_N"),
                     "first_break_displacement": s.get("first_break_displacement"),
                     "rupture_displacement": s.get("rupture_displacement"),
                     "rupture_force_N": s.get("rupture_force_N"), "stage_seconds": s.get("stage_seconds")})
    ref = rows[0]
    print("scene %s, settings %s, %d thread(s); errors against K = %d" %
          (os.path.relpath(args.scene, ROOT), " ".join(settings), args.threads, ref["k"]))
    print("| K | wall s | CPU s | speed-up (CPU) | fast steps | fast dt (s) | outer dt (s) | peak F (N) | peak F err | "
          "first break (% H0) | err (points) | rupture (% H0) | err (points) | rupture F err |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        r["speed_up"] = ref["cpu_s"] / r["cpu_s"] if ref["cpu_s"] and r["cpu_s"] else None
        r["peak_force_error"] = relative(r["peak_force_N"], ref["peak_force_N"])
        r["first_break_error_points"] = points(r["first_break_displacement"], ref["first_break_displacement"])
        r["rupture_error_points"] = points(r["rupture_displacement"], ref["rupture_displacement"])
        r["rupture_force_error"] = relative(r["rupture_force_N"], ref["rupture_force_N"])
        fb = r["first_break_displacement"]
        ru = r["rupture_displacement"]
        print("| %d | %.1f | %s | %s | %d | %.3g | %.3g | %.4g | %s | %s | %s | %s | %s | %s |" %
              (r["k"], r["wall_s"], fmt(r["cpu_s"], ".1f"), fmt(r["speed_up"], ".2f"), r["steps"], r["dt_min_s"], r["k"] * r["dt_min_s"],
               r["peak_force_N"] or 0.0, fmt(r["peak_force_error"], ".2%"),
               fmt(100 * fb if fb is not None and fb >= 0 else None, ".2f"), fmt(r["first_break_error_points"], ".2f"),
               fmt(100 * ru if ru is not None and ru >= 0 else None, ".2f"), fmt(r["rupture_error_points"], ".2f"),
               fmt(r["rupture_force_error"], ".2%")))
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"scene": args.scene, "settings": settings, "threads": args.threads, "rows": rows}, f, indent=1)
    return 0 if all(r["status"].startswith("completed") for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())

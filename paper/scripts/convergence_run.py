"""Run one point of the speed-against-error study and record its cost.

Writes OUT.tmp, then moves it to OUT when the run ended as it should:
either completed, or stopped by capsim's blow-up guard (a fixed dt past the
stability limit is a result of the study, not an error). Any other failure
(bad input, crash) is an error and leaves OUT.tmp for inspection.

cost.json beside summary.json holds the wall time and the CPU time of the
capsim process (user + system, from getrusage): on a machine shared with
other jobs the CPU time is the better cost measure (D50). With --launch
slurm the run is a SLURM job (launch.py); its CPU time is then sacct's
TotalCPU when the cluster keeps accounting, else wall x threads, and
cost.json says which (cpu_source). An interrupted run keeps OUT.tmp and
the next call continues it from its checkpoint.
"""
import argparse
import json
import os
import resource
import shlex
import shutil
import subprocess
import sys
import time

import launch as ln
import run_folder as rf


def sacct_cpu_seconds(job):
    """TotalCPU of a SLURM job from sacct, None without accounting."""
    if not shutil.which("sacct"):
        return None
    p = subprocess.run(["sacct", "-n", "-P", "-X", "-j", str(job), "-o", "TotalCPU"], capture_output=True, text=True)
    t = p.stdout.strip().splitlines()[0] if p.returncode == 0 and p.stdout.strip() else ""
    if not t:
        return None
    days, _, hms = t.rpartition("-")
    parts = [float(x) for x in hms.split(":")]
    while len(parts) < 3:
        parts.insert(0, 0.0)
    return (float(days) if days else 0.0) * 86400 + parts[0] * 3600 + parts[1] * 60 + parts[2]


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--capsim", required=True)
    p.add_argument("--scene", required=True)
    p.add_argument("--out", required=True, help="run directory to create")
    p.add_argument("--sets-line", required=True, help="the --set arguments, one shell-quoted line")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--launch", default="local", help="local or slurm (launch.py)")
    a = p.parse_args()

    sets = shlex.split(a.sets_line)
    tmp = a.out + ".tmp"
    cmd = [a.capsim, "run", a.scene, "-o", tmp, "--threads", str(a.threads), "--quiet"] + sets
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    try:
        rc = ln.launch(a.launch, a.capsim, tmp, a.threads, [a.scene] + sets)
    except ln.LaunchError as e:
        sys.exit("convergence_run.py: error: %s: %s" % (a.out, e))
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    cpu_source = "getrusage of the capsim process"
    if a.launch == "slurm":
        record = rf.read_json(os.path.join(tmp, ln.RECORD), missing_ok=True) or {}
        s = rf.read_summary(tmp, missing_ok=True) or {}
        wall = float(s.get("wall_seconds", wall))
        jobs = record.get("jobs", [])
        cpu = sacct_cpu_seconds(jobs[-1]["id"]) if jobs else None
        cpu_source = "sacct TotalCPU"
        if cpu is None or len(jobs) != 1:
            cpu, cpu_source = wall * a.threads, "wall x threads (no SLURM accounting, or several jobs)"

    if not os.path.exists(os.path.join(tmp, rf.SUMMARY)):
        sys.exit("error: %s wrote no summary.json (exit %d)" % (a.out, rc))
    status = rf.read_summary(tmp).get("status", "")
    blew_up = status.startswith("failed: blow-up")
    if not (status.startswith("completed") or blew_up):
        sys.exit("error: run %s ended with status '%s' (exit %d); see %s" % (a.out, status, rc, tmp))
    with open(os.path.join(tmp, rf.COST), "w") as f:
        json.dump({"wall_seconds": wall, "cpu_seconds": cpu, "cpu_source": cpu_source, "threads": a.threads,
                   "launch": a.launch, "exit_code": rc, "command": cmd}, f, indent=2)
    shutil.rmtree(a.out, ignore_errors=True)
    os.rename(tmp, a.out)
    print("point %s: %s, %.0f s CPU, %.0f s wall" % (os.path.basename(a.out), status, cpu, wall), flush=True)


if __name__ == "__main__":
    main()

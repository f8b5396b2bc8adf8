"""Run one point of the speed-against-error study and record its cost.

Writes OUT.tmp, then moves it to OUT when the run ended as it should:
either completed, or stopped by capsim's blow-up guard (a fixed dt past the
stability limit is a result of the study, not an error). Any other failure
(bad input, crash) is an error and leaves OUT.tmp for inspection.

cost.json beside summary.json holds the wall time and the CPU time of the
capsim process (user + system, from getrusage): on a machine shared with
other jobs the CPU time is the better cost measure (D50).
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


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--capsim", required=True)
    p.add_argument("--scene", required=True)
    p.add_argument("--out", required=True, help="run directory to create")
    p.add_argument("--sets-line", required=True, help="the --set arguments, one shell-quoted line")
    p.add_argument("--threads", type=int, default=1)
    a = p.parse_args()

    sets = shlex.split(a.sets_line)
    tmp = a.out + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    cmd = [a.capsim, "run", a.scene, "-o", tmp, "--threads", str(a.threads), "--quiet"] + sets
    print(" ".join(shlex.quote(c) for c in cmd), flush=True)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    rc = subprocess.call(cmd)
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)

    summary_path = os.path.join(tmp, "summary.json")
    if not os.path.exists(summary_path):
        sys.exit("error: %s wrote no summary.json (exit %d)" % (a.out, rc))
    with open(summary_path) as f:
        status = json.load(f).get("status", "")
    blew_up = status.startswith("failed: blow-up")
    if not (status.startswith("completed") or blew_up):
        sys.exit("error: run %s ended with status '%s' (exit %d); see %s" % (a.out, status, rc, tmp))
    with open(os.path.join(tmp, "cost.json"), "w") as f:
        json.dump({"wall_seconds": wall, "cpu_seconds": cpu, "threads": a.threads,
                   "exit_code": rc, "command": cmd}, f, indent=2)
    shutil.rmtree(a.out, ignore_errors=True)
    os.rename(tmp, a.out)
    print("point %s: %s, %.0f s CPU, %.0f s wall" % (os.path.basename(a.out), status, cpu, wall), flush=True)


if __name__ == "__main__":
    main()

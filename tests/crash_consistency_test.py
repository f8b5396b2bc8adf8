#!/usr/bin/env python3
"""SIGKILL at many moments, inside file writes as well as between them: every
killed run must leave an OUTDIR that `capsim run --restart` continues to the
uninterrupted run's end state, bit for bit (2 threads).

The kill moments are chosen at the level of system calls: strace (Debian's
strace) runs capsim and delivers SIGKILL on entry to the N-th pwrite64 (HDF5's
writes of run.h5 and checkpoint.h5), write (observables.csv, run.xdmf,
summary.json), fsync or rename. A first traced run counts each call; the
moments are spread evenly over each count, plus a few drawn with a fixed
seed. A moment before the first checkpoint must be refused by the restart with
its message (there is nothing to continue); every other one must restart.
After each kill, before the restart, run.h5 must open (as a SWMR reader) and
read back every row up to the checkpoint's step.

usage: crash_consistency_test.py CAPSIM_BINARY [--moments N]
"""
import argparse
import os
import random
import re
import shutil
import subprocess
import tempfile

import h5py
import numpy as np

from fault_runs import ELEMENTS, SCENE, SYSCALLS, checkpoint_step, compare, fail



def count_calls(capsim, out):
    """Runs once under strace -c; returns {syscall: count}."""
    summary = out + ".strace"
    subprocess.run(["strace", "-f", "-c", "-o", summary, "-e", "trace=" + ",".join(SYSCALLS), capsim, "run", *SCENE,
                    "-o", out], check=True)
    counts = {}
    with open(summary) as f:
        for line in f:
            m = re.match(r"\s*[\d.]+\s+[\d.]+\s+\d+\s+(\d+)\s+(?:\d+\s+)?(\w+)\s*$", line)
            if m and m.group(2) in SYSCALLS:
                counts[m.group(2)] = int(m.group(1))
    if any(s not in counts for s in SYSCALLS):
        fail("strace -c did not count every one of %s: %s" % (SYSCALLS, counts))
    return counts


def moments(counts, total):
    """(syscall, n) pairs: evenly spread over each call's count, plus seeded random ones."""
    share = {"pwrite64": 0.55, "write": 0.2, "fsync": 0.125, "rename": 0.125}
    rng = random.Random(20261215)
    chosen = []
    for call, frac in share.items():
        k = max(2, int(round(total * frac)))
        c = counts[call]
        picks = {max(1, int(round(c * (i + 0.5) / k))) for i in range(k - 1)} | {rng.randint(1, c)}
        chosen += [(call, n) for n in sorted(picks)]
    return chosen


def open_run_file(path):
    try:
        return h5py.File(path, "r")
    except OSError:
        pass
    try:
        return h5py.File(path, "r", swmr=True)  # a run killed while appending
    except OSError as e:
        fail("%s does not open after the kill: %s" % (path, e))


def check_readable(out, step):
    """run.h5 after the kill: opens and reads back every row up to step."""
    with open_run_file(os.path.join(out, "run.h5")) as f:
        groups = ["/particles/capsule/" + e for e in ELEMENTS] + ["/observables/" + o for o in f["/observables"]]
        for g in groups:
            try:
                steps = f[g + "/step"][:]
                have = int(np.searchsorted(steps, step, side="right"))
                f[g + "/value"][:have]
                f[g + "/time"][:have]
            except (OSError, KeyError) as e:
                fail("%s of run.h5 does not read back after the kill: %s" % (g, e))
            if have == 0:
                fail("%s: no row up to checkpoint step %d after the kill" % (g, step))


def kill_at(capsim, call, n, out):
    """Runs capsim with SIGKILL injected on entry to the n-th `call`; returns its exit status."""
    cmd = ["strace", "-f", "-o", "/dev/null", "-e", "trace=" + call, "-e", "inject=%s:signal=KILL:when=%d" % (call, n),
           capsim, "run", *SCENE, "-o", out]
    return subprocess.run(cmd, stderr=subprocess.DEVNULL).returncode


def main():
    p = argparse.ArgumentParser()
    p.add_argument("capsim")
    p.add_argument("--moments", type=int, default=48, help="about how many kill moments")
    a = p.parse_args()
    if shutil.which("strace") is None:
        fail("strace is not installed (scripts/setup installs it)")
    with tempfile.TemporaryDirectory() as tmp:
        ref = os.path.join(tmp, "ref")
        counts = count_calls(a.capsim, ref)
        print("calls in one run: %s" % counts, flush=True)
        tally = {"restarted": 0, "before first checkpoint": 0, "completed before the kill": 0}
        for i, (call, n) in enumerate(moments(counts, a.moments)):
            out = os.path.join(tmp, "cut%03d" % i)
            label = "kill at %s #%d" % (call, n)
            rc = kill_at(a.capsim, call, n, out)
            if rc == 0:
                tally["completed before the kill"] += 1
                compare(ref, out, label + " (no kill)")
                continue
            if rc not in (-9, 137):
                fail("%s: capsim exited %d, expected a SIGKILL" % (label, rc))
            step = checkpoint_step(os.path.join(out, "checkpoint.h5"))
            if step is not None:
                check_readable(out, step)
            r = subprocess.run([a.capsim, "run", "--restart", out, "--quiet"], capture_output=True, text=True)
            if step is None:
                if r.returncode != 2 or "checkpoint.h5 to restart from" not in r.stderr:
                    fail("%s (before the first checkpoint): restart exited %d: %s" % (label, r.returncode, r.stderr))
                tally["before first checkpoint"] += 1
                continue
            if r.returncode != 0:
                fail("%s (checkpoint step %d): restart exited %d: %s" % (label, step, r.returncode, r.stderr))
            compare(ref, out, label)
            tally["restarted"] += 1
        total = sum(tally.values())
        print("PASS: %d kill moments (%s); every restart ended bit for bit in the uninterrupted state"
              % (total, ", ".join("%d %s" % (v, k) for k, v in tally.items())))
        if tally["restarted"] < total // 2:
            fail("fewer than half of the moments fell after the first checkpoint; the test shows too little")


if __name__ == "__main__":
    main()

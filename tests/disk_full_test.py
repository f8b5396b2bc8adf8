#!/usr/bin/env python3
"""A full disk (or a failing one) is a fault like a kill: ENOSPC, and EIO at a
few moments, injected with strace (Debian's strace, `-e inject=CALL:error=ENOSPC:when=N`)
at the N-th pwrite64, write, fsync and rename of a QUICK run, the moments spread
over each call's count. After each the run must

  - exit with the I/O status 3 (never a signal, never a crash at exit) and a
    message that names a file of the run folder and says "no space left"
    (EIO: "Input/output error");
  - say so in run.h5's status (or, where run.h5 could not take it, in summary.json);
  - leave no temporary (NAME.tmp, NAME.final) and a checkpoint.h5 that reads back;
  - continue, once the fault is gone (a run without injection), with
    `capsim run --restart` to the uninterrupted run's end state bit for bit; a
    moment before the first checkpoint must be refused by the restart with its message.

Then the same for the other commands that write (render, analyze in place and
with -o, export-lammps, bench --json -o): each fault at every one of their few
writes, fsyncs and renames ends with status 3 and "no space left", or (a fault
on a write to the terminal) with status 0 and complete outputs; never with a
half-written file under a final name.

Last, a real small filesystem when the machine lets this process mount one
(tmpfs with size=, as root): a run fills it, must end with status 3 and the
message, and after the filesystem is grown (`mount -o remount,size=`) its
restart must end bit for bit in the uninterrupted state. Where mounting is
refused this part says so and is skipped; the strace part stands alone.

usage: disk_full_test.py CAPSIM_BINARY [--moments N]
"""
import argparse
import hashlib
import json
import os
import re
import shutil
import subprocess
import tempfile

import h5py
from fault_runs import SCENE, SYSCALLS, checkpoint_step, compare, fail

TEMPORARY = re.compile(r"\.(tmp|final|restart)$")


def count_calls(argv, out_file, cwd=None):
    """Runs argv once under strace -c; returns {syscall: count}."""
    subprocess.run(["strace", "-f", "-c", "-o", out_file, "-e", "trace=" + ",".join(SYSCALLS), *argv], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=cwd)
    counts = {s: 0 for s in SYSCALLS}
    with open(out_file) as f:
        for line in f:
            m = re.match(r"\s*[\d.]+\s+[\d.]+\s+\d+\s+(\d+)\s+(?:\d+\s+)?(\w+)\s*$", line)
            if m and m.group(2) in SYSCALLS:
                counts[m.group(2)] = int(m.group(1))
    return counts


def spread(count, k):
    """k call numbers spread evenly over 1..count (all of them when count <= k)."""
    if count <= k:
        return list(range(1, count + 1))
    return sorted({max(1, int(round(count * (i + 0.5) / k))) for i in range(k)})


def inject(argv, call, n, error, cwd=None):
    cmd = ["strace", "-f", "-o", "/dev/null", "-e", "trace=" + call, "-e",
           "inject=%s:error=%s:when=%d" % (call, error, n), *argv]
    return subprocess.run(cmd, capture_output=True, text=True, cwd=cwd)


def reason_of(error):
    return "no space left" if error == "ENOSPC" else "Input/output error"


def check_fault_exit(label, p, error, folder):
    if p.returncode != 3:
        fail("%s: exit %d, expected the I/O status 3\n%s" % (label, p.returncode, p.stderr))
    if reason_of(error) not in p.stderr:
        fail("%s: the message does not say %r:\n%s" % (label, reason_of(error), p.stderr))
    if not re.search(re.escape(folder) + r"/[\w.]+: [^\n]*" + reason_of(error), p.stderr):
        fail("%s: no message names a file of %s with %r:\n%s" % (label, folder, reason_of(error), p.stderr))


def leftovers(folder):
    return sorted(n for n in os.listdir(folder) if TEMPORARY.search(n)) if os.path.isdir(folder) else []


def run_status(out):
    """run.h5's status, or summary.json's where run.h5 still says 'running'."""
    with h5py.File(os.path.join(out, "run.h5"), "r", swmr=True) as f:
        status = f["/parameters/capsim"].attrs["status"]
    status = status.decode() if isinstance(status, bytes) else status
    summary = os.path.join(out, "summary.json")
    if status == "running" and os.path.exists(summary):
        with open(summary) as f:
            status = json.load(f)["status"]
    return status


def restart_and_compare(capsim, ref, out, label, tally):
    step = checkpoint_step(os.path.join(out, "checkpoint.h5"))
    r = subprocess.run([capsim, "run", "--restart", out, "--quiet"], capture_output=True, text=True)
    if step is None:
        if r.returncode != 2 or "checkpoint.h5 to restart from" not in r.stderr:
            fail("%s (before the first checkpoint): restart exited %d: %s" % (label, r.returncode, r.stderr))
        tally["before the first checkpoint"] += 1
        return
    if r.returncode != 0:
        fail("%s (checkpoint step %d): restart exited %d: %s" % (label, step, r.returncode, r.stderr))
    compare(ref, out, label)
    tally["restarted bit for bit"] += 1


def run_moments(capsim, tmp, ref, moments):
    counts = count_calls([capsim, "run", *SCENE, "-o", os.path.join(tmp, "counted")], os.path.join(tmp, "run.strace"))
    print("run: calls in one run: %s" % counts, flush=True)
    share = {"pwrite64": 0.4, "write": 0.2, "fsync": 0.2, "rename": 0.2}
    chosen = []
    for call, frac in share.items():
        chosen += [(call, n, "ENOSPC") for n in spread(counts[call], max(2, int(round(moments * frac))))]
    # EIO (a failing disk) at a few of the same kind of moments.
    chosen += [("pwrite64", counts["pwrite64"] // 2, "EIO"), ("fsync", counts["fsync"] // 3, "EIO")]
    tally = {"restarted bit for bit": 0, "before the first checkpoint": 0, "completed (terminal write)": 0}
    for i, (call, n, error) in enumerate(chosen):
        out = os.path.join(tmp, "fault%03d" % i)
        label = "run: %s at %s #%d" % (error, call, n)
        p = inject([capsim, "run", *SCENE, "-o", out], call, n, error)
        if p.returncode == 0:  # the fault hit the one line capsim prints at the end (--quiet)
            compare(ref, out, label + " (no file fault)")
            tally["completed (terminal write)"] += 1
            continue
        check_fault_exit(label, p, error, out)
        if leftovers(out):
            fail("%s: temporaries left in the run folder: %s" % (label, leftovers(out)))
        status = run_status(out)
        if not status.startswith("failed: I/O"):
            fail("%s: the run's status is %r, expected 'failed: I/O: ...'" % (label, status))
        restart_and_compare(capsim, ref, out, label, tally)
    print("run: %d fault moments (%s)" % (len(chosen), ", ".join("%d %s" % (v, k) for k, v in tally.items())),
          flush=True)
    if tally["restarted bit for bit"] < len(chosen) // 2:
        fail("fewer than half of the run's fault moments restarted; the test shows too little")
    return len(chosen), tally


def digest(path):
    if not os.path.lexists(path):
        return None
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def command_moments(capsim, tmp, name, argv, finals, setup, per_call, check_final):
    """Faults at the writes of one command. setup(folder) prepares a fresh folder
    (returning the command's cwd); finals are the output paths relative to it;
    check_final(path) says whether a complete output is at path."""
    counted = os.path.join(tmp, name + "-counted")
    setup(counted)
    counts = count_calls([capsim, *argv], os.path.join(tmp, name + ".strace"), cwd=counted)
    moments = [(c, n) for c in SYSCALLS for n in spread(counts[c], per_call)]
    seen = {"status 3": 0, "status 0": 0}
    for i, (call, n) in enumerate(moments):
        folder = os.path.join(tmp, "%s-fault%02d" % (name, i))
        setup(folder)
        before = {f: digest(os.path.join(folder, f)) for f in finals}
        p = inject([capsim, *argv], call, n, "ENOSPC", cwd=folder)
        label = "%s: ENOSPC at %s #%d" % (name, call, n)
        if "Segmentation" in p.stderr or p.returncode < 0 or p.returncode > 128:
            fail("%s: ended by a signal (exit %d)" % (label, p.returncode))
        if p.returncode == 0:
            seen["status 0"] += 1
            for f in finals:
                if not check_final(os.path.join(folder, f)):
                    fail("%s: exit 0 but %s is not complete" % (label, f))
        else:
            if p.returncode != 3 or "no space left" not in p.stderr:
                fail("%s: exit %d, expected 3 and 'no space left':\n%s" % (label, p.returncode, p.stderr))
            seen["status 3"] += 1
            for f in finals:
                path = os.path.join(folder, f)
                if digest(path) != before[f] and not check_final(path):
                    fail("%s: %s is neither as it was nor complete" % (label, f))
        for root, _, files in os.walk(folder):
            stray = [x for x in files if TEMPORARY.search(x)]
            if stray:
                fail("%s: temporaries left: %s" % (label, stray))
    print("%s: %d fault moments over %s (%s)" % (name, len(moments), counts,
                                                 ", ".join("%d %s" % (v, k) for k, v in seen.items())), flush=True)
    if seen["status 3"] == 0:
        fail(name + ": no fault reached a file; the test shows nothing")
    return len(moments)


def is_png(path):
    with open(path, "rb") as f:
        return f.read(8) == b"\x89PNG\r\n\x1a\n" and os.path.getsize(path) > 100


def other_commands(capsim, tmp, small_run):
    total = 0

    def copy_run(folder):
        shutil.rmtree(folder, ignore_errors=True)
        shutil.copytree(small_run, os.path.join(folder, "r"))

    def has_analysis(path):
        if path.endswith("summary.json"):
            with open(path) as f:
                return "fracture_mode" in json.load(f)
        with h5py.File(path, "r") as f:
            return "/analysis" in f

    render = subprocess.run([capsim, "render", "--help"], capture_output=True)
    if render.returncode == 0:
        total += command_moments(capsim, tmp, "render", ["render", "r", "--size", "64x64", "-o", "x.png"],
                                 ["x.png"], copy_run, 3, is_png)
    else:
        print("render: this capsim has no renderer; skipped")
    total += command_moments(capsim, tmp, "analyze", ["analyze", "r", "--quiet"], ["r/run.h5", "r/summary.json"],
                             copy_run, 3, has_analysis)
    total += command_moments(capsim, tmp, "analyze-o", ["analyze", "r", "-o", "a", "--quiet"],
                             ["a/summary.json", "a/analysis.h5"], copy_run, 3, has_analysis)

    def fresh(folder):
        shutil.rmtree(folder, ignore_errors=True)
        os.makedirs(folder)

    def lammps_file_complete(path):
        with open(path) as f:
            text = f.read()
        return text.rstrip().endswith("run ${steps}") if path.endswith("in.capsule") else "Atoms" in text

    total += command_moments(capsim, tmp, "export-lammps",
                             ["export-lammps", "--defaults", "--set", "lattice.spacing=2e-6", "-o", "e"],
                             ["e/capsule.data", "e/in.capsule"], fresh, 3, lammps_file_complete)

    def bench_complete(path):
        with open(path) as f:
            lines = [json.loads(line) for line in f if line.strip()]
        return len(lines) == 1 and "scene" in lines[0]

    total += command_moments(capsim, tmp, "bench",
                             ["bench", "--defaults", "--set", "lattice.spacing=2e-6", "--steps", "2", "--warmup", "0",
                              "--repeats", "1", "--threads", "1", "--json", "-o", "b.json"],
                             ["b.json"], fresh, 3, bench_complete)
    return total


def real_filesystem(capsim, tmp, ref):
    """A run on a tmpfs of 1 MiB (run.h5 grows to about 3 MiB); then the tmpfs is grown and the run restarted."""
    mnt = os.path.join(tmp, "small-fs")
    os.makedirs(mnt)
    m = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=1m", "tmpfs", mnt], capture_output=True, text=True)
    if m.returncode != 0:
        print("real filesystem: mounting a small tmpfs was refused (%s); covered by the strace moments only"
              % (m.stderr.strip() or "exit %d" % m.returncode))
        return 0
    try:
        out = os.path.join(mnt, "r")
        p = subprocess.run([capsim, "run", *SCENE, "-o", out], capture_output=True, text=True)
        check_fault_exit("real full tmpfs", p, "ENOSPC", out)
        if leftovers(out):
            fail("real full tmpfs: temporaries left in the run folder: %s" % leftovers(out))
        step = checkpoint_step(os.path.join(out, "checkpoint.h5"))
        subprocess.run(["mount", "-o", "remount,size=64m", mnt], check=True)
        tally = {"restarted bit for bit": 0, "before the first checkpoint": 0}
        restart_and_compare(capsim, ref, out, "real full tmpfs", tally)
        print("real filesystem: a 1 MiB tmpfs filled at checkpoint step %s (%s); grown to 64 MiB, the restart "
              "ended bit for bit in the uninterrupted state" % (step, p.stderr.strip().splitlines()[0]))
        return 1
    finally:
        subprocess.run(["umount", mnt])


def main():
    p = argparse.ArgumentParser()
    p.add_argument("capsim")
    p.add_argument("--moments", type=int, default=14, help="about how many ENOSPC moments of the run")
    a = p.parse_args()
    if shutil.which("strace") is None:
        fail("strace is not installed (scripts/setup installs it)")
    with tempfile.TemporaryDirectory() as tmp:
        ref = os.path.join(tmp, "ref")
        subprocess.run([a.capsim, "run", *SCENE, "-o", ref], check=True, stderr=subprocess.DEVNULL)
        n_run, tally = run_moments(a.capsim, tmp, ref, a.moments) if a.moments > 0 else (0, {"restarted bit for bit": 0})
        small = os.path.join(tmp, "small")
        subprocess.run([a.capsim, "run", "--defaults", "--set", "lattice.spacing=2e-6", "--set", "run.max_steps=5",
                        "--quiet", "-o", small], check=True, stderr=subprocess.DEVNULL)
        os.remove(os.path.join(small, "capsim.lock"))
        n_other = other_commands(a.capsim, tmp, small)
        n_real = real_filesystem(a.capsim, tmp, ref)
        print("PASS: %d run fault moments (%d restarted bit for bit), %d moments of the other commands, %d real "
              "full filesystem" % (n_run, tally["restarted bit for bit"], n_other, n_real))


if __name__ == "__main__":
    main()

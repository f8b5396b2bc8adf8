#!/usr/bin/env python3
"""The output-folder contract (docs/file-format.md, "The output folder"):
a run never replaces another run's results unless told to, a second process
refuses a folder in use without harming the first, and a file that cannot be
written ends the run with exit status 3, a message naming it, and a run.h5
whose status says so. No step depends on timing: the long runs are stopped
with SIGINT once the test has done what it checks.

usage: output_folder_test.py CAPSIM_BINARY
"""
import os
import signal
import subprocess
import sys
import tempfile
import time

import h5py

FAST = ["--set", "lattice.spacing=2e-6", "--set", "output.frame_interval=2e-8", "--set", "output.observable_interval=1e-8",
        "--quiet"]
LONG = FAST + ["--set", "run.max_steps=100000000", "--set", "run.end_displacement=0.99",
               "--set", "run.max_time=1"]
checks = []


def check(ok, what, detail=""):
    checks.append(ok)
    print(("ok:   " if ok else "FAIL: ") + what + ("" if ok else "\n      " + detail), flush=True)


def run(capsim, *args):
    return subprocess.run([capsim, "run", *args], capture_output=True, text=True, timeout=300)


def status_of(out):
    with h5py.File(os.path.join(out, "run.h5"), "r") as f:
        s = f["/parameters/capsim"].attrs["status"]
    return s.decode() if isinstance(s, bytes) else s


def start_long(capsim, out):
    """A run that would go on for long; returns once it has written its first checkpoint."""
    proc = subprocess.Popen([capsim, "run", *LONG, "--defaults", "-o", out], stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 300
    while not os.path.exists(os.path.join(out, "checkpoint.h5")):
        if proc.poll() is not None or time.time() > deadline:
            sys.exit("FAIL: the long run ended or stalled before its first checkpoint: %s" % proc.stderr.read())
        time.sleep(0.02)
    return proc


def block(path):
    """A folder where the run writes a temporary file; the run may be writing
    that very file at this instant, so wait until its rename has freed the name."""
    deadline = time.time() + 60
    while True:
        try:
            os.mkdir(path)
            return
        except FileExistsError:
            if time.time() > deadline:
                sys.exit("FAIL: %s stayed in the way for a minute" % path)
            time.sleep(0.001)


def stop(proc):
    proc.send_signal(signal.SIGINT)
    err = proc.communicate(timeout=300)[1]
    return proc.returncode, err


def test_existing_runs(capsim, tmp):
    done = os.path.join(tmp, "done")
    r = run(capsim, "--defaults", *FAST, "--set", "run.max_steps=20", "-o", done)
    check(r.returncode == 0, "a first run completes", r.stderr)
    with open(os.path.join(done, "notes.txt"), "w") as f:
        f.write("mine\n")
    before = os.path.getmtime(os.path.join(done, "run.h5"))
    r = run(capsim, "--defaults", *FAST, "--set", "run.max_steps=20", "-o", done)
    check(r.returncode == 2 and "holds a run (status: completed" in r.stderr and "--overwrite" in r.stderr
          and "another -o" in r.stderr, "a second run into a completed run's folder is refused (exit 2)",
          "exit %d: %s" % (r.returncode, r.stderr))
    check(os.path.getmtime(os.path.join(done, "run.h5")) == before, "the refused run left run.h5 untouched")
    r = run(capsim, "--defaults", *FAST, "--set", "run.max_steps=30", "-o", done, "--overwrite")
    check(r.returncode == 0, "--overwrite replaces it", r.stderr)
    with h5py.File(os.path.join(done, "run.h5"), "r") as f:
        steps = int(f["/observables/plate_force/step"][-1])
    check(steps == 30, "the replacing run's run.h5 is the new one (last step %d)" % steps)
    check(open(os.path.join(done, "notes.txt")).read() == "mine\n", "--overwrite leaves other files alone")
    r = run(capsim, "--restart", done, "--overwrite")
    check(r.returncode == 2 and "--overwrite" in r.stderr, "--restart with --overwrite is refused", r.stderr)

    killed = os.path.join(tmp, "killed")
    r = run(capsim, "--defaults", *FAST, "--set", "run.max_steps=200", "--crash-after-steps", "50", "-o", killed)
    check(r.returncode == 137, "a run killed as by kill -9 (exit 137)", "exit %d" % r.returncode)
    r = run(capsim, "--defaults", *FAST, "-o", killed)
    check(r.returncode == 2 and "running, or killed" in r.stderr and "--restart " + killed in r.stderr,
          "a new run into a killed run's folder is refused and points to --restart", r.stderr)
    r = run(capsim, "--restart", killed)
    check(r.returncode == 0, "the killed run's checkpoint survived the refusal: --restart completes it", r.stderr)


def test_concurrent_runs(capsim, tmp):
    out = os.path.join(tmp, "shared")
    first = start_long(capsim, out)
    r = run(capsim, "--defaults", *FAST, "-o", out)
    check(r.returncode == 2 and "in use by another capsim run (pid %d)" % first.pid in r.stderr,
          "a second process into a folder in use is refused, naming the first's pid", r.stderr)
    r = run(capsim, "--defaults", *FAST, "-o", out, "--overwrite")
    check(r.returncode == 2 and "in use by another capsim run" in r.stderr,
          "--overwrite does not take a folder in use either", r.stderr)
    r = run(capsim, "--restart", out)
    check(r.returncode == 2 and "in use by another capsim run" in r.stderr,
          "--restart of a run still going is refused", r.stderr)
    rc, err = stop(first)
    check(rc == 130, "the first run, stopped with SIGINT, exits 130", "exit %d: %s" % (rc, err))
    check(status_of(out) == "interrupted: SIGINT", "the first run's run.h5 is whole and says it was interrupted",
          status_of(out))


def test_unwritable_files(capsim, tmp):
    out = os.path.join(tmp, "nosummary")
    proc = start_long(capsim, out)
    block(os.path.join(out, "summary.json.tmp"))  # a folder in the way of the summary's temporary
    rc, err = stop(proc)
    check(rc == 3 and "summary.json.tmp" in err and "cannot create" in err,
          "a summary.json that cannot be written: exit 3, naming the file", "exit %d: %s" % (rc, err))
    st = status_of(out)
    check(st.startswith("failed: I/O:") and "summary.json.tmp" in st and "interrupted: SIGINT" in st,
          "run.h5's status says the summary could not be written, and how the run itself ended", st)

    out = os.path.join(tmp, "noxdmf")
    proc = start_long(capsim, out)
    block(os.path.join(out, "run.xdmf.tmp"))  # the next frame's XDMF cannot be written
    err = proc.communicate(timeout=300)[1]
    check(proc.returncode == 3 and "run.xdmf.tmp" in err, "a run.xdmf that cannot be written stops the run: exit 3",
          "exit %d: %s" % (proc.returncode, err))
    st = status_of(out)
    check(st.startswith("failed: I/O:") and "run.xdmf.tmp" in st, "run.h5's status names the I/O failure", st)
    check(os.path.exists(os.path.join(out, "summary.json")), "the summary is still written")


def main():
    capsim = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        test_existing_runs(capsim, tmp)
        test_concurrent_runs(capsim, tmp)
        test_unwritable_files(capsim, tmp)
    failed = checks.count(False)
    print("%d passed, %d failed" % (len(checks) - failed, failed))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()

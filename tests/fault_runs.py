"""What the fault tests (crash_consistency_test.py, disk_full_test.py) share: the small run they
interrupt, the system calls they count, and the bit-for-bit comparison of a continued run with the
uninterrupted one."""
import os
import sys

import h5py
import numpy as np

# A run short enough to interrupt at every one of its write calls, with frames and rows to compare.
SCENE = ["--defaults", "--set", "lattice.spacing=2e-6", "--set", "plates.speed=2", "--set", "shell.break_ratio=1.03",
         "--set", "run.max_steps=240", "--set", "output.frame_interval=2e-8",
         "--set", "output.observable_interval=5e-9", "--threads", "2", "--quiet"]
SYSCALLS = ["pwrite64", "write", "fsync", "rename"]
ELEMENTS = ["position", "velocity", "density", "active", "intact_bonds"]


def fail(msg):
    sys.exit("FAIL: " + msg)


def checkpoint_step(ckpt):
    """The step of the checkpoint at CKPT, None when there is none; a checkpoint that does not read
    back fails the test."""
    if not os.path.exists(ckpt):
        return None
    try:
        with h5py.File(ckpt, "r") as f:
            return int(f.attrs["step"])
    except (OSError, KeyError) as e:
        fail("%s does not read back after the fault: %s" % (ckpt, e))


def same_bits(a, b, what):
    a, b = np.ascontiguousarray(a), np.ascontiguousarray(b)
    if a.shape != b.shape or a.tobytes() != b.tobytes():
        fail("%s differs from the uninterrupted run (shapes %s, %s)" % (what, a.shape, b.shape))


def compare(ref, out, label):
    """Every frame, broken bond and observable of run OUT bit for bit those of the uninterrupted REF."""
    with h5py.File(os.path.join(ref, "run.h5"), "r") as fa, h5py.File(os.path.join(out, "run.h5"), "r") as fb:
        for e in ELEMENTS:
            el = "/particles/capsule/%s/value" % e
            same_bits(fa[el][:], fb[el][:], "%s: every frame of %s" % (label, e))
        for name in ["bond_break_step", "bond_break_time"]:
            same_bits(fa["/connectivity/" + name][:], fb["/connectivity/" + name][:], label + ": " + name)
        for name in fa["/observables"]:
            same_bits(fa["/observables/%s/value" % name][:], fb["/observables/%s/value" % name][:],
                      label + ": observable " + name)
    with open(os.path.join(ref, "observables.csv")) as a, open(os.path.join(out, "observables.csv")) as b:
        if a.read() != b.read():
            fail(label + ": observables.csv differs from the uninterrupted run")

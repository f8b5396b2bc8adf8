#!/usr/bin/python3
"""One run of the readings study: RUNDIR/readings/READING/NAME from
scenes/NAME.ini with READING's overrides (paper/readings.tsv), or for a
preset from its own scene file scenes/READING/NAME.ini, which holds them.
A RUN_SETS key that the reading sets itself (the output intervals of a
faster plate) is left out. Written to NAME.tmp and moved into place only
when complete, like the paper stage's runs. The literal reading links to
the paper stage's own run instead. The run goes through launch.py (here,
or with --launch slurm as a SLURM job); an interrupted run (exit status
other than 0 and 1) keeps NAME.tmp, and the next call continues it from
its checkpoint.

usage: reading_run.py [--launch local|slurm] CAPSIM RUNDIR READING/NAME THREADS [RUN_SETS...]
"""
import os
import shutil
import sys

import launch as ln
import readings as rd


def run_sets_without(run_sets, reading_sets):
    """run_sets (--set k=v pairs and other arguments) without the keys reading_sets has."""
    own = {s.split("=", 1)[0] for s in reading_sets}
    out, i = [], 0
    while i < len(run_sets):
        if run_sets[i] == "--set" and i + 1 < len(run_sets) and run_sets[i + 1].split("=", 1)[0] in own:
            i += 2
            continue
        out.append(run_sets[i])
        i += 1
    return out


def main():
    args = sys.argv[1:]
    mode = "local"
    if args[:1] == ["--launch"]:
        mode, args = args[1], args[2:]
    try:
        ln.check_mode(mode)
    except ln.LaunchError as e:
        sys.exit("reading_run.py: error: %s" % e)
    capsim, rundir, stem, threads = args[:4]
    run_sets = args[4:]
    reading, name = stem.split("/")
    r = rd.reading(reading)
    out = os.path.join(rundir, "readings", reading, name)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    if reading == "literal":
        if os.path.islink(out) or os.path.exists(out):
            os.remove(out) if os.path.islink(out) else shutil.rmtree(out)
        os.symlink(os.path.join("..", "..", name), out)
        return
    tmp = out + ".tmp"
    scene_args = run_sets_without(run_sets, r["sets"])
    if rd.is_preset(reading):
        scene_args.insert(0, os.path.join("scenes", reading, name + ".ini"))
    else:
        scene_args.insert(0, os.path.join("scenes", name + ".ini"))
        for s in r["sets"]:
            scene_args += ["--set", s]
    # launch.py removes a NAME.tmp of another run, continues an interrupted one of this run from its
    # checkpoint, and does not repeat a finished one.
    try:
        rc = ln.launch(mode, capsim, tmp, threads, scene_args, name="%s-%s" % (reading, name))
    except ln.LaunchError as e:
        sys.exit("reading_run.py: error: reading %s, run %s: %s" % (reading, name, e))
    summary = os.path.join(tmp, "summary.json")
    # Exit 0 (done) or 1 (numerical failure, a blow-up: a result of its reading, kept with its status)
    # move into place; bad input, I/O, memory, internal errors and signals (interrupted) do not. An
    # interrupted run keeps NAME.tmp with its checkpoint: the next call continues it.
    if rc not in (0, 1) or not os.path.exists(summary):
        resumable = os.path.exists(os.path.join(tmp, "checkpoint.h5"))
        sys.exit("error: reading %s, run %s: exit %d%s; left in %s%s" % (
            reading, name, rc, "" if os.path.exists(summary) else ", no summary", tmp,
            " (run again to continue it from its checkpoint)" if resumable else ""))
    shutil.rmtree(out, ignore_errors=True)
    os.rename(tmp, out)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""`make -C paper reference`: keeps the current paper stage as the reference
outputs in paper/reference/ (committed, D61).

Always: MODE/values.json (every table value and claim, scripts/reference_values.py)
and MODE/provenance.md (the commit, the binary, the machine, the date, the
runs' CPU time). At the paper's resolution also the report (reference/REPORT.md)
with every image it shows (under reference/figures/, as the report links them,
so they resolve in the repository), the tables as Markdown and TSV, and each run's
observables.csv (reference/full/observables/{literal,PRESET}/RUN.csv, a few tens of kB each)
so that a reviewer can plot the curves without running anything.

usage: keep_reference.py stage --mode M --figdir D --preset P --report REPORT.md --runs R
                               --preset-runs PR --capsim CAPSIM --out reference
       keep_reference.py readings --figdir D --capsim CAPSIM --out reference
"""
import argparse
import datetime
import hashlib
import os
import re
import shutil
import subprocess
import sys

from PIL import Image  # Debian python3-pil (matplotlib's own dependency)

import capsim_runs as cr
import run_folder as rf
import report

TABLES = ["table1.md", "table1.tsv", "table2.md", "table2.tsv", "claims.tsv", "claims.json"]
PRESET_TABLES = ["table2.md", "table2.tsv", "claims.tsv", "claims.json"]
REFERENCE_WIDTH = 1400  # px, of the committed figures


def git(*args):
    r = subprocess.run(["git", "-C", report.REPO] + list(args), stdout=subprocess.PIPE,
                       stderr=subprocess.DEVNULL, universal_newlines=True)
    return r.stdout.rstrip("\n") if r.returncode == 0 else None


def cpu_seconds(rundir, names):
    """Thread-seconds of the runs (wall time x threads, from summary.json)."""
    total = 0.0
    for n in names:
        s = rf.Run(rundir, n).summary
        total += s["wall_seconds"] * s["threads"]
    return total


def changed_inputs(out):
    """The tracked files that differ from HEAD, other than the reference outputs under OUT themselves
    (a stage kept first and its readings second would otherwise mark each other's copies as changes)."""
    outputs = os.path.relpath(os.path.abspath(out), git("rev-parse", "--show-toplevel") or ".") + os.sep
    status = git("status", "--porcelain", "--untracked-files=no") or ""
    return sorted({l[3:] for l in status.splitlines() if not l[3:].startswith(outputs)})


def provenance(a):
    head = (git("rev-parse", "HEAD") or "unknown (not a git checkout)").strip()
    dirty = changed_inputs(a.out)
    lines = ["# Reference outputs (%s): where they come from" % a.mode, "",
             "- made: %s by `make -C paper%s reference`" % (
                 datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
                 " QUICK=1" if a.mode == "quick" else ""),
             "- commit: %s%s" % (head, " with uncommitted changes to: " + ", ".join(dirty) if dirty else ""),
             "- runs: %.0f s (literal stage) + %.0f s (preset %s) of run time, one thread a run (wall time "
             "as measured, so longer on a shared machine: see the load average below)" % (
                 cpu_seconds(a.runs, cr.ALL_RUNS), cpu_seconds(a.preset_runs, cr.ALL_RUNS), a.preset)]
    with open(a.capsim, "rb") as f:
        lines.append("- binary sha256: %s" % hashlib.sha256(f.read()).hexdigest())
    lines += ["- %s: %s" % kv for kv in report.machine(a.capsim)]
    return "\n".join(lines) + "\n"


def report_images(path):
    with open(path) as f:
        return re.findall(r"!\[[^\]]*\]\(([^)]+)\)", f.read())


def small_png(src, dst, width=REFERENCE_WIDTH):
    """A repository copy of a figure: at most WIDTH pixels wide, 256 colours (a tenth to a third of
    the size; the stage's own PNGs and PDFs stay full size)."""
    im = Image.open(src).convert("RGB")
    if im.width > width:
        im = im.resize((width, round(im.height * width / im.width)), Image.Resampling.LANCZOS)
    im.quantize(colors=256, method=Image.Quantize.MEDIANCUT).save(dst, "PNG", optimize=True)


def keep_observables(a):
    """Each run's observables.csv beside the figures (the stage's and the preset's runs)."""
    for label, rundir in (("literal", a.runs), (a.preset, a.preset_runs)):
        dst = os.path.join(a.out, a.mode, "observables", label)
        os.makedirs(dst, exist_ok=True)
        for name in sorted(os.listdir(rundir)):
            src = os.path.join(rundir, name, "observables.csv")
            if os.path.isfile(src) and os.path.isfile(os.path.join(rundir, name, "summary.json")):
                shutil.copyfile(src, os.path.join(dst, name + ".csv"))


def keep_full(a):
    """The report and what it shows, under OUT with the report's own relative links."""
    keep_observables(a)
    base = os.path.dirname(os.path.abspath(a.report))
    for img in report_images(a.report):
        if os.path.isabs(img) or img.startswith(".."):
            cr.die("%s links %s, outside the paper folder; it would not resolve under %s" % (a.report, img, a.out))
        dst = os.path.join(a.out, img)
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        small_png(os.path.join(base, img), dst)
    shutil.copyfile(a.report, os.path.join(a.out, "REPORT.md"))
    rel = os.path.relpath(a.figdir, base)
    for sub, names in (("", TABLES), (a.preset, PRESET_TABLES)):
        for n in names:
            dst = os.path.join(a.out, rel, sub, n)
            os.makedirs(os.path.dirname(dst), exist_ok=True)
            shutil.copyfile(os.path.join(a.figdir, sub, n), dst)


READINGS_FILES = ("readings.md", "readings.tsv", "readings.json", "readings-noise.md", "readings-noise.json",
                  "inverse.md")


def keep_readings(figdir, capsim, out):
    """`make -C paper reference-readings`: the readings study alone (its tables, its noise floor, the inverse
    reading and a small copy of its figure) as the reference's readings, with where they come from."""
    head = (git("rev-parse", "HEAD") or "unknown").strip()
    dirty = changed_inputs(out)  # before the copies below change the tree
    for name in READINGS_FILES:
        src = os.path.join(figdir, name)
        if not os.path.exists(src):
            cr.die("%s is missing: make -C paper readings first" % src)
        shutil.copyfile(src, os.path.join(out, name))
    small_png(os.path.join(figdir, "readings.png"), os.path.join(out, "readings.png"))
    version = subprocess.run([capsim, "--version"], capture_output=True, text=True).stdout.strip()
    lines = ["# The readings study kept as the reference: where it comes from", "",
             "- made: %s by `make -C paper reference-readings`" % datetime.datetime.now(
                 datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
             "- commit: %s%s" % (head, " with uncommitted changes to: " + ", ".join(dirty) if dirty else ""),
             "- binary: %s" % version,
             "- READINGS: %s" % (os.environ.get("READINGS") or "(all)"),
             "- READING_CAPSULES: %s" % (os.environ.get("READING_CAPSULES") or "(all of each reading)")]
    lines += ["- %s: %s" % kv for kv in report.machine(capsim)]
    with open(os.path.join(out, "readings-provenance.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("kept the readings study in %s" % out)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="what", required=True)
    stage = sub.add_parser("stage", help="the paper stage of one mode (make -C paper reference)")
    for k in ("--mode", "--figdir", "--preset", "--report", "--runs", "--preset-runs", "--capsim", "--out"):
        stage.add_argument(k, required=True)
    study = sub.add_parser("readings", help="the readings study alone (make -C paper reference-readings)")
    for k in ("--figdir", "--capsim", "--out"):
        study.add_argument(k, required=True)
    a = p.parse_args()
    if a.what == "readings":
        keep_readings(a.figdir, a.capsim, a.out)
        return
    d = os.path.join(a.out, a.mode)
    os.makedirs(d, exist_ok=True)
    text = provenance(a)  # the tree's state before the copies below change it
    shutil.copyfile(os.path.join(a.figdir, "values.json"), os.path.join(d, "values.json"))
    with open(os.path.join(d, "provenance.md"), "w") as f:
        f.write(text)
    if a.mode == "full":
        keep_full(a)
    print("kept the %s stage as the reference in %s" % (a.mode, a.out))


if __name__ == "__main__":
    main()

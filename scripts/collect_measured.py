#!/usr/bin/python3
"""Collect the paper stage's run times from the runs' own summary.json files into docs/measured.json.

  scripts/collect_measured.py [--mode full|quick]... [--paper paper] [--file docs/measured.json]

For each mode (default both) it reads paper/runs[-quick]/NAME/summary.json of the 11 runs and
paper/runs[-quick]/readings/READING/NAME/summary.json of the readings study, and writes:

  runs.MODE.NAME.wall_s / .steps / .threads       one run of the paper stage (the literal reading)
  readings.MODE.READING.NAME.wall_s               one run of the readings study
  claims.MODE.CN.core_s                           a claim's runs (claims.py --runs-of CN), summed
  totals.MODE.literal.core_s / .runs              the 11 runs of `make -C paper runs`
  totals.MODE.preset.core_s / .runs               the preset's 11 runs (readings/PRESET, part of `all`)
  totals.MODE.readings_extra.core_s / .runs       the readings study's other runs (not literal, not
                                                  the preset): what `make -C paper` adds over
                                                  SKIP_READINGS=1

  scripts/collect_measured.py --bench FILE [--command "capsim bench ... --json -o FILE"]

reads instead the JSON lines of `capsim bench --json -o FILE` and writes, per scene and thread count,
bench.SCENE.tTHREADS.ms_per_step and .particle_steps_per_second (the median of the repeats), with
the command given (it is not in the file) and the binary's commit from the file.

core_s is wall_seconds x threads, the core-seconds a run held (summary.json has no CPU time); a
total is written only when every run it sums has completed, and a run only when its status is
"completed". Each entry's date is when its summary.json was written, its commit the binary's
(summary.json "provenance"), its machine this one: run the collector where the runs ran.
Entries of the mode that no longer have a run are removed, so the file says what the runs say.
"""
import argparse
import datetime
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import measured  # noqa: E402

GRID = [f"grid-kb{kb}-rmax{r}" for kb in ("1.56", "4.67", "14") for r in ("1.03", "1.2", "1.27")]
RUNS = ["validation", "empty-shell"] + GRID
PRESET = "c0-1100-plate-1"  # paper/Makefile PRESET
CLAIMS = [f"C{i}" for i in range(1, 16)]
RUNDIR = {"full": "runs", "quick": "runs-quick"}


def read_run(folder):
    """summary.json of a completed run, or None."""
    path = os.path.join(folder, "summary.json")
    try:
        with open(path, encoding="utf-8") as f:
            s = json.load(f)
    except (OSError, ValueError):
        return None
    if not str(s.get("status", "")).startswith("completed"):
        return None
    s["_date"] = datetime.datetime.fromtimestamp(os.path.getmtime(path), datetime.timezone.utc).strftime(
        "%Y-%m-%dT%H:%M:%SZ")
    return s


def run_commit(s):
    p = s.get("provenance") or {}
    return (p.get("commit") or "unknown") + ("-dirty" if p.get("dirty") else "")


def claim_runs(paper):
    """{claim: [run names]} from claims.py, the one place that says which runs a claim needs."""
    out = {}
    for c in CLAIMS:
        r = subprocess.run([sys.executable, "-B", os.path.join(paper, "scripts", "claims.py"), "--runs-of", c],
                           capture_output=True, text=True, check=True, cwd=paper)
        out[c] = r.stdout.split()
    return out


def reading_runs(paper, rundir):
    """[(reading, run name)] of the whole readings study, from paper/scripts/readings.py."""
    code = ("import sys; sys.path.insert(0, 'scripts'); import readings; "
            f"print(' '.join(readings.run_targets({rundir!r})))")
    env = dict(os.environ)
    env.pop("READINGS", None)  # the whole study, not a subset
    r = subprocess.run([sys.executable, "-B", "-c", code], capture_output=True, text=True, check=True,
                       cwd=paper, env=env)
    return [tuple(t.split("/")[2:4]) for t in r.stdout.split()]


def collect(paper, mode, info):
    """{key: entry} of one mode."""
    rundir = os.path.join(paper, RUNDIR[mode])
    quick = " QUICK=1" if mode == "quick" else ""
    figures = {}

    def put(key, value, unit, command, s, note=None):
        figures[key] = measured.entry(value, unit, command, date=s["_date"], machine_info=info,
                                      commit_id=run_commit(s), note=note)

    literal = {}
    for name in RUNS:
        s = read_run(os.path.join(rundir, name))
        if s is None:
            continue
        literal[name] = s
        cmd = f"make -C paper{quick} {RUNDIR[mode]}/{name}/summary.json"
        put(f"runs.{mode}.{name}.wall_s", round(s["wall_seconds"], 1), "s", cmd, s)
        put(f"runs.{mode}.{name}.steps", s["steps"], "steps", cmd, s)
        put(f"runs.{mode}.{name}.threads", s["threads"], "threads", cmd, s)

    readings = {}
    rdir = os.path.join(rundir, "readings")
    for reading in sorted(os.listdir(rdir)) if os.path.isdir(rdir) else []:
        for name in RUNS:
            s = read_run(os.path.join(rdir, reading, name))
            if s is None:
                continue
            readings[(reading, name)] = s
            put(f"readings.{mode}.{reading}.{name}.wall_s", round(s["wall_seconds"], 1), "s",
                f"make -C paper{quick} {RUNDIR[mode]}/readings/{reading}/{name}/summary.json", s)

    def total(key, runs, command, note):
        if not runs or any(s is None for s in runs):
            return
        latest = max(runs, key=lambda s: s["_date"])
        commits = sorted({run_commit(s) for s in runs})
        e = measured.entry(round(sum(s["wall_seconds"] * s["threads"] for s in runs), 1), "s", command,
                           date=latest["_date"], machine_info=info, commit_id=" ".join(commits),
                           note=note + "; wall seconds x threads summed over the runs")
        figures[key + ".core_s"] = e
        figures[key + ".runs"] = dict(e, value=len(runs), unit="runs", note=note)

    for c, names in claim_runs(paper).items():
        total(f"claims.{mode}.{c}", [literal.get(n) for n in names], f"make -C paper{quick} claim-{c}",
              f"the runs of {c}: {' '.join(names)}")
    total(f"totals.{mode}.literal", [literal.get(n) for n in RUNS], f"make -C paper{quick} runs",
          "the paper stage's 11 runs")
    total(f"totals.{mode}.preset", [readings.get((PRESET, n)) for n in RUNS], f"make -C paper{quick} preset",
          f"the preset {PRESET}'s 11 runs")
    study = [k for k in reading_runs(paper, RUNDIR[mode]) if k[0] not in ("literal", PRESET)]
    total(f"totals.{mode}.readings_extra", [readings.get(k) for k in study], f"make -C paper{quick} readings",
          "the readings study's runs other than the literal reading's (the paper stage's own) and the "
          "preset's (part of `all`)")
    return figures


def collect_bench(path, command, info):
    """{key: entry} of one `capsim bench --json` output file (one JSON object a line)."""
    date = datetime.datetime.fromtimestamp(os.path.getmtime(path), datetime.timezone.utc).strftime(
        "%Y-%m-%dT%H:%M:%SZ")
    figures = {}
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                b = json.loads(line)
                scene = os.path.splitext(os.path.basename(b["scene"]))[0]
                key = f"bench.{scene}.t{b['threads']}"
                values = (("ms_per_step", round(b["ms_per_step"], 4), "ms/step"),
                          ("particle_steps_per_second", round(b["particle_steps_per_second"]), "particle-steps/s"))
            except (ValueError, KeyError, TypeError) as e:
                raise SystemExit(f"collect_measured: {path}:{n}: not a capsim bench --json line ({e})")
            for name, value, unit in values:
                figures[f"{key}.{name}"] = measured.entry(value, unit, command, date=date, machine_info=info,
                                                          commit_id=run_commit(b),
                                                          note=f"median of {b.get('repeats')} repeats of "
                                                               f"{b.get('steps')} steps")
    return figures


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--mode", action="append", choices=sorted(RUNDIR))
    p.add_argument("--paper", default=os.path.join(measured.ROOT, "paper"))
    p.add_argument("--file", default=measured.DEFAULT_FILE)
    p.add_argument("--bench", help="a `capsim bench --json -o FILE` output to collect instead of the runs")
    p.add_argument("--command", help="with --bench: the command that wrote it")
    a = p.parse_args()
    data = measured.load(a.file)
    info = measured.machine()
    if a.bench:
        new = collect_bench(a.bench, a.command or f"capsim bench --json -o {os.path.basename(a.bench)}", info)
        data["figures"].update(new)
        measured.save(data, a.file)
        print(f"collect_measured: {a.bench}: {len(new)} entries", file=sys.stderr)
        return 0
    for mode in a.mode or sorted(RUNDIR):
        prefixes = tuple(f"{kind}.{mode}." for kind in ("runs", "readings", "claims", "totals"))
        data["figures"] = {k: v for k, v in data["figures"].items() if not k.startswith(prefixes)}
        new = collect(os.path.abspath(a.paper), mode, info)
        data["figures"].update(new)
        print(f"collect_measured: {mode}: {len(new)} entries", file=sys.stderr)
    measured.save(data, a.file)
    return 0


if __name__ == "__main__":
    sys.exit(main())

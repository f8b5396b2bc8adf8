#!/usr/bin/python3
"""The tables of times in ARTIFACT.md, written from docs/measured.json between the markers
<!-- begin measured:NAME --> and <!-- end measured:NAME --> (NAME: stages, claims, runs).

  scripts/measured_tables.py [--check] [--doc ARTIFACT.md] [--measured docs/measured.json]

Rewrites the blocks in place; --check only says which block is not what the file would give (exit 1),
as ctest measured_figures does. Each figure is written with its <!-- m:KEY --> marker, so
scripts/check_measured_figures.py checks it like any other; a figure with no entry yet reads "not
measured yet". After new runs: scripts/collect_measured.py && scripts/measured_tables.py.
"""
import argparse
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import collect_measured  # noqa: E402
import measured  # noqa: E402

NOT_YET = "not measured yet"


def fig(figures, key, unit="s"):
    """A figure with its marker: seconds as s (or min above 10 min), MiB, steps, counts."""
    e = figures.get(key)
    if e is None:
        return NOT_YET
    v = e["value"]
    if unit == "s":
        text = f"{v / 60:.1f} min" if v >= 600 else (f"{v:.0f} s" if v >= 100 else f"{v:.1f} s")
    elif unit == "MiB":
        return f"{v:.0f} MiB"  # not a time: no marker (the table is checked as a whole, --check)
    else:
        return f"{v:,}" if isinstance(v, int) else f"{v}"
    return f"{text}<!-- m:{key} -->"


def when(figures, key):
    e = figures.get(key)
    if e is None:
        return "-"
    load = e.get("load_average")
    load_text = f", load average {load['before']} at the start, {load['after']} at the end" if isinstance(load, dict) else ""
    return f"{e['date'][:10]}, {str(e['commit'])[:7]}{load_text}"


def stages(figures):
    def total(command, what, key):
        return (command, what, "-", "-", fig(figures, key), "-", when(figures, key))
    rows = [
        ("`make -C paper QUICK=1 -j2 all`, from empty folders",
         "the 11 runs and the preset's 11 at dL = 1.6 um, figures, tables, REPORT-quick",
         fig(figures, "quick_stage.wall_s"), fig(figures, "quick_stage.cpu_s"), "-",
         fig(figures, "quick_stage.peak_rss_mib", "MiB"), when(figures, "quick_stage.wall_s")),
        ("`make -C paper QUICK=1 experiments`, after the QUICK stage",
         "its 12 points, one at a time, then the theory figures and tables", fig(figures, "quick_experiments.wall_s"),
         fig(figures, "quick_experiments.cpu_s"), "-", fig(figures, "quick_experiments.peak_rss_mib", "MiB"),
         when(figures, "quick_experiments.wall_s")),
        ("`capsim run paper/scenes/validation.ini --threads 1` at dL = 1.6 um (QUICK)",
         "the QUICK validation run alone, as the stage makes it", fig(figures, "quick_validation_run.wall_s"),
         fig(figures, "quick_validation_run.cpu_s"), "-", fig(figures, "quick_validation_run.peak_rss_mib", "MiB"),
         when(figures, "quick_validation_run.wall_s")),
        ("`scripts/build --target capsim` in a fresh clone", "the binary and the renderer it links, no ccache",
         fig(figures, "build_capsim.wall_s"), fig(figures, "build_capsim.cpu_s"), "-",
         fig(figures, "build_capsim.peak_rss_mib", "MiB"), when(figures, "build_capsim.wall_s")),
        total("`make -C paper QUICK=1 runs`", "its 11 runs", "totals.quick.literal.core_s"),
        total("`make -C paper QUICK=1 preset`", "its preset's 11 runs", "totals.quick.preset.core_s"),
        total("`make -C paper runs` (full resolution)", "the 11 runs", "totals.full.literal.core_s"),
        total("`make -C paper preset` (full)", "the preset's 11 runs (part of `all`)", "totals.full.preset.core_s"),
        total("`make -C paper readings` (full), beyond the two above",
              "the readings study's runs other than the literal reading's and the preset's (what `make -C paper` adds to `SKIP_READINGS=1`)",
              "totals.full.readings_extra.core_s"),
    ]
    out = ["| command | what it runs | wall | CPU | the runs' wall x threads, summed | peak memory of one process | "
           "measured (date, commit, load) |", "|---|---|---|---|---|---|---|"]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return out


def claims(figures):
    out = ["| claim | runs | wall x threads, full resolution | wall x threads, QUICK |", "|---|---:|---:|---:|"]
    for c in collect_measured.CLAIMS:
        runs = figures.get(f"claims.full.{c}.runs") or figures.get(f"claims.quick.{c}.runs")
        out.append(f"| {c} | {runs['value'] if runs else '-'} | {fig(figures, f'claims.full.{c}.core_s')} | "
                   f"{fig(figures, f'claims.quick.{c}.core_s')} |")
    return out


def runs(figures):
    out = ["| run | steps, full | wall, full | steps, QUICK | wall, QUICK |", "|---|---:|---:|---:|---:|"]
    for r in collect_measured.RUNS:
        out.append(f"| {r} | {fig(figures, f'runs.full.{r}.steps', 'steps')} | {fig(figures, f'runs.full.{r}.wall_s')} | "
                   f"{fig(figures, f'runs.quick.{r}.steps', 'steps')} | {fig(figures, f'runs.quick.{r}.wall_s')} |")
    return out


BLOCKS = {"stages": stages, "claims": claims, "runs": runs}
BLOCK = re.compile(r"(<!-- begin measured:(\w+) -->\n)(.*?)(<!-- end measured:\2 -->)", re.S)


def render(text, figures):
    def one(m):
        if m.group(2) not in BLOCKS:
            raise ValueError(f"unknown block measured:{m.group(2)} (known: {', '.join(BLOCKS)})")
        return m.group(1) + "\n".join(BLOCKS[m.group(2)](figures)) + "\n" + m.group(4)
    return BLOCK.sub(one, text)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--check", action="store_true")
    p.add_argument("--doc", default=os.path.join(measured.ROOT, "ARTIFACT.md"))
    p.add_argument("--measured", default=measured.DEFAULT_FILE)
    a = p.parse_args()
    figures = measured.load(a.measured)["figures"]
    with open(a.doc, encoding="utf-8") as f:
        text = f.read()
    new = render(text, figures)
    if a.check:
        if new != text:
            print(f"{a.doc}: the measured tables are not docs/measured.json's: run scripts/measured_tables.py")
            return 1
        return 0
    if new != text:
        with open(a.doc, "w", encoding="utf-8") as f:
            f.write(new)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Every number and category the paper stage's tables and claims hold, as one
flat JSON map, for `make -C paper compare` (scripts/compare.py) and the noise
floor (scripts/noise_floor.py).

Names: `claims/C4/value`, `claims/C4/result` (claims.json), `table1/<parameter>`
(table1.tsv, the validation run's configuration), `table2/<run>/<column>`
(table2.tsv); the preset's claims and table 2 under `<preset>/`. Values are
unrounded numbers, strings, booleans or null (a value the run does not have,
e.g. no rupture by 70 %); a list is split into `name[0]`, `name[1]`, ...

usage: reference_values.py --figdir FIGDIR --preset PRESET --out VALUES.json
"""
import argparse
import json
import os

import capsim_runs as cr
import tables as tb


def parse_cell(text):
    """A TSV cell as the JSON value it stands for."""
    if text == "" or text == "None":
        return None
    if text in ("True", "False"):
        return text == "True"
    try:
        return float(text)
    except ValueError:
        return text


def put(values, name, v):
    if isinstance(v, list):
        for i, x in enumerate(v):
            put(values, "%s[%d]" % (name, i), x)
    else:
        values[name] = v


def claims_values(path, prefix, values):
    with open(path) as f:
        for c in json.load(f)["claims"]:
            if "value" not in c:
                cr.die("%s: claim %s has no 'value' (made by an older claims.py; rerun make)" % (path, c["claim"]))
            put(values, "%sclaims/%s/value" % (prefix, c["claim"]), c["value"])
            values["%sclaims/%s/result" % (prefix, c["claim"])] = c["result"]


def table1_values(path, prefix, values):
    for row in cr.read_tsv(path):
        values["%stable1/%s" % (prefix, row["parameter"])] = row["capsim"]


def table2_values(path, prefix, values):
    for row in cr.read_tsv(path):
        run = row.pop("run")
        for col, cell in row.items():
            if not col.startswith("paper_"):  # the paper's values are inputs, not results
                values["%stable2/%s/%s" % (prefix, run, col)] = parse_cell(cell)


def collect(figdir, preset):
    """The values of the literal stage (FIGDIR) and of the preset (FIGDIR/PRESET)."""
    values = {}
    claims_values(os.path.join(figdir, "claims.json"), "", values)
    table1_values(os.path.join(figdir, "table1.tsv"), "", values)
    table2_values(os.path.join(figdir, "table2.tsv"), "", values)
    pdir = os.path.join(figdir, preset)
    claims_values(os.path.join(pdir, "claims.json"), preset + "/", values)
    table2_values(os.path.join(pdir, "table2.tsv"), preset + "/", values)
    return values


def load(path, mode):
    """The values of a values.json made by this script for MODE."""
    if not os.path.exists(path):
        cr.die("%s: not found (make -C paper%s values, or the reference: make -C paper%s reference)"
               % (path, " QUICK=1" if mode == "quick" else "", " QUICK=1" if mode == "quick" else ""))
    with open(path) as f:
        d = json.load(f)
    if d.get("mode") != mode:
        cr.die("%s holds mode %s, not %s" % (path, d.get("mode"), mode))
    return d["values"]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--figdir", required=True)
    p.add_argument("--preset", required=True)
    p.add_argument("--mode", required=True, choices=["quick", "full"])
    p.add_argument("--out", required=True)
    a = p.parse_args()
    values = collect(a.figdir, a.preset)
    tb.write_json(a.out, {"mode": a.mode, "values": values}, sort_keys=True, final_newline=True)
    print("wrote %s: %d values" % (a.out, len(values)))


if __name__ == "__main__":
    main()

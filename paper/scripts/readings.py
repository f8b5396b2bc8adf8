#!/usr/bin/python3
"""Which reading of the paper reproduces it: every claim of
reference_data/claims.tsv under every reading of paper/readings.tsv, with
the report's tolerances unchanged, each reading's cost, and the force
curves against the paper's four stated points.

Definitions, the same for every reading (reference_data/README.md says why):
- "broke at X %" (C1, C3) is the rupture (summary.json rupture_displacement:
  > 1 % of the fluid out of the shell; for the empty shell > 1 % of the
  bonds broken; D16), never the first broken bond, which on the
  r_max = 1.03 capsule is geometric.
- "at F mN" (C2, C4) is the breaking load: the largest plate force up to
  the rupture row. The force at the rupture row is shown beside it. A run
  that never ruptured did not break: FAIL. (Both as claims.py defines them
  for the paper stage's own report.)
- Claims that need the 3 x 3 grid (C5-C9) are evaluated only where a
  reading has the grid (capsules "G" in readings.tsv; the literal reading:
  the paper stage's runs); for the others they are "not run".

The best reading, by the rule paper/PREREGISTRATION.md fixed before the shell
readings' runs: among the ranked readings (not the calibrated or fitted
ones), the highest score over the claim groups of
reference_data/claim_groups.tsv (each group the fraction of its claims that
pass, so linked claims count once), on the claims every ranked reading ran,
C15 left out; among equals the smallest total error, the sum over C1-C4 of
|capsim / paper - 1| (a claim without a value counts 1). The margin to the
second is reported beside the error's noise floor (--noise); inside it, no
single best is named. Each reading's runs are read under its force
definition (plate, both plates, or the applied load).

Environment: READINGS="a b" only those readings (and those whose runs they read); READING_CAPSULES="V,B,E"
only those capsules of every reading (a study without the grid: the grid's claims are then "not run").

usage: readings.py --runs RUNDIR --mode full|quick --ref REFDIR --out FIGDIR/readings
"""
import os

import numpy as np

import capsim_runs as cr
import claims as cl
import run_folder as rf
import tables as tb

HERE = os.path.dirname(os.path.abspath(__file__))
COLUMNS = ("name", "label", "sets", "capsules", "empty_from", "force", "rank", "runs_from", "block", "quote")
RANKS = ("ranked", "calibrated", "fitted")
TABLE = os.path.join(HERE, "..", "readings.tsv")
# Claims whose value is a rupture displacement (fraction of H0); none when the run did not rupture.
RUPTURE_CLAIMS = ("C1", "C3")
CAPSULES = {"V": ["validation"], "B": ["grid-kb4.67-rmax1.03"], "E": ["empty-shell"],
            "G": [n for n in cr.GRID_RUNS if n != "grid-kb4.67-rmax1.03"]}


def readings(select=True):
    """The readings of paper/readings.tsv, or (select) those named in $READINGS (space-separated)."""
    only = os.environ.get("READINGS", "").split() if select else []
    # READING_CAPSULES="V,B,E": a study of only those capsules (no grid), whatever the table says.
    kinds = set(os.environ.get("READING_CAPSULES", "").split(",")) - {""} or set(CAPSULES)
    if kinds - set(CAPSULES):
        cr.die("READING_CAPSULES=%s: expected some of %s" % (",".join(sorted(kinds)), ",".join(CAPSULES)))
    out = []
    with open(TABLE) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            cells = line.rstrip("\n").split("\t")
            if len(cells) != len(COLUMNS):
                cr.die("paper/readings.tsv: %d columns in the line of '%s', expected %d (%s)" % (
                    len(cells), cells[0], len(COLUMNS), ", ".join(COLUMNS)))
            r = dict(zip(COLUMNS, cells))
            if r["force"] not in rf.FORCE_DEFINITIONS or r["rank"] not in RANKS:
                cr.die("paper/readings.tsv, reading '%s': force '%s' (one of %s), rank '%s' (one of %s)" % (
                    r["name"], r["force"], ", ".join(rf.FORCE_DEFINITIONS), r["rank"], ", ".join(RANKS)))
            r["sets"] = [] if r["sets"] == "-" else r["sets"].split()
            r["capsules"] = [n for c in r["capsules"].split(",") if c in kinds for n in CAPSULES[c]]
            r["runs_from"] = r["name"] if r["runs_from"] == "-" else r["runs_from"]
            r["block"] = int(r["block"])
            out.append(r)
    unknown = (set(only) | {r["runs_from"] for r in out}) - {r["name"] for r in out}
    if unknown:
        cr.die("READINGS or a runs_from names %s, which paper/readings.tsv does not have" % " ".join(sorted(unknown)))
    if only:
        keep = set(only) | {r[k] for r in out if r["name"] in only for k in ("empty_from", "runs_from")}
        out = [r for r in out if r["name"] in keep]
    return out


def reading(name):
    for r in readings():
        if r["name"] == name:
            return r
    cr.die("paper/readings.tsv has no reading '%s'" % name)


def run_targets(rundir):
    """RUNDIR/readings/READING/NAME/summary.json of every run of the study (for the Makefile); a reading
    that reads another's runs (runs_from) adds none of its own."""
    return sorted({"%s/readings/%s/%s/%s" % (rundir, r["runs_from"], c, rf.SUMMARY)
                   for r in readings() for c in r["capsules"]})


def is_preset(name):
    """A reading with scene files of its own (scenes/NAME/, scripts/preset_scenes.py)."""
    return os.path.isdir(os.path.join(HERE, "..", "scenes", name))


def sets_stamp(name):
    """What a reading's runs depend on besides their scene file (the Makefile's .sets stamp)."""
    r = reading(name)
    return "%s\n%s\n" % (" ".join(r["sets"]) or "-", "preset" if is_preset(name) else "sets")


def core_pressure_at_breaking_load(run):
    """(breaking load N, mean core pressure Pa at that row) of a run that ruptured, else None."""
    load, _ = cl.breaking_load(run)
    if load is None:
        return None
    upto = run.rows_up_to_rupture()
    i = upto[np.argmax(run.force_N[upto])]
    return load, float(run.series(rf.MEAN_FLUID_PRESSURE)[i])


def pressure_reason(results, cid, paper_force):
    """Why no reading carries the paper's breaking load: the core pressure that load needs over the
    contact area capsim's own capsule presents (F / p at its breaking load), against the pressure at
    which capsim's shell gives way."""
    name = cl.NEEDS[cid][0][0]
    seen = []
    for res in results:
        run = res["runs"].get(name)
        got = core_pressure_at_breaking_load(run) if run is not None else None
        if got is not None and got[1] > 0:
            seen.append((got[0], got[1], res["reading"]["name"]))
    if not seen:
        return ""
    load, p, who = max(seen)
    area = load / p
    pmax, pwho = max((x[1], x[2]) for x in seen)
    return (" Why: at its breaking load under `%s` the core's mean pressure is %.3g MPa and F / p, the contact "
            "area that pressure acts on, is %.3g um^2; the paper's %.3g mN over that area needs %.3g MPa, %.1f x "
            "that. The highest core pressure at a breaking load under any reading is %.3g MPa (`%s`): the shell "
            "(kb, r_max) of every reading gives way below the %.3g MPa the paper's force needs over that area "
            "(%.1f x the highest)." % (who, p / 1e6, area * 1e12, 1e3 * paper_force, paper_force / area / 1e6,
                                       paper_force / area / p, pmax / 1e6, pwho, paper_force / area / 1e6,
                                       paper_force / area / pmax))


def early_break_reason(results, paper_force):
    """C2: the r_max = 1.03 capsule's breaking load comes early, before its core carries load."""
    best = None
    for res in results:
        run = res["runs"].get("grid-kb4.67-rmax1.03")
        got = core_pressure_at_breaking_load(run) if run is not None else None
        if got is not None and (best is None or got[0] > best[0]):
            best = got + (res, run)
    if best is None:
        return ""
    load, p, res, run = best
    d, f = run.disp_percent, run.force_N
    at = float(d[np.argmax(np.where(d <= 100 * run.s("rupture_displacement") + 1e-9, f, -np.inf))])
    v = res["runs"].get("validation")
    f45 = float(np.interp(45.0, v.disp_percent, v.force_N)) if v is not None else float("nan")
    return (" Why: under `%s` the r_max = 1.03 capsule's first bonds break at %s and its largest force before "
            "rupture comes at %.1f %% of H0 (core mean pressure %.3g MPa): its shell starts failing (the "
            "geometric bond failure of reference_data/README.md) long before 45 %%. To break at 45 %% with "
            "%.3g mN the shell would have to hold to 45 %%; the r_max = 1.2 capsule, which does, carries %.3g mN "
            "there under the same reading (%.2g x the paper's C2)." % (
                res["reading"]["name"], cr.pct(run.s("first_break_displacement")), at, p / 1e6,
                1e3 * paper_force, 1e3 * f45, f45 / paper_force))


def plate_is_literal(reading):
    """The reading keeps the paper's displacement-driven 0.1 m/s plate."""
    return not any(x.startswith(("plates.speed=", "plates.drive=")) for x in reading["sets"])


def exponent_reason(results):
    """C10: capsim's elastic force is linear in the displacement (a thin shell), not Hertz's 3/2; a fast
    plate's first contact is an impact, which lowers the fitted exponent further."""
    slow, fast = [], []
    for res in results:
        if res["rows"]["C10"]["result"] == "not run":
            continue
        if res.get("recorded"):
            continue
        k = res["rows"]["C10"].get("value")
        if k is not None:
            (slow if plate_is_literal(res["reading"]) else fast).append(k)
    if not slow:
        return ""
    text = (" Why: with the paper's 0.1 m/s plate the fitted exponent is %.2f-%.2f under every reading: the force "
            "of a shell whose thickness is %.2g of its radius (t = 2.5 um, R = 14.25 um at mid-surface) grows "
            "linearly with the displacement at small loads, as Reissner's thin-shell law has it; delta^(3/2) is "
            "Hertz's law for a solid sphere, which the paper quotes. No reading of the fluid changes the shell."
            % (min(slow), max(slow), 2.5 / 14.25))
    if fast:
        text += (" The faster plates give %.2f-%.2f: their first contact is an impact whose force does not grow "
                 "with the displacement." % (min(fast), max(fast)))
    return text


def reading_runs(rundir, r):
    """The Run objects one reading's claims read, by the names claims.py uses, each under the reading's
    force definition."""
    base = os.path.join(rundir, "readings", r["runs_from"])
    force = r["force"]
    runs = {}
    for name in r["capsules"]:
        runs[name] = rf.Run(base, name, force)
    if "validation" in runs:  # the validation capsule is kb 4.67 / r_max 1.2
        runs.setdefault("grid-kb4.67-rmax1.2", runs["validation"])
    if "empty-shell" not in runs:
        runs["empty-shell"] = rf.Run(os.path.join(rundir, "readings", r["empty_from"]), "empty-shell", force)
    if r["runs_from"] == "literal":
        for name in cr.GRID_RUNS:
            if os.path.exists(os.path.join(rundir, name, rf.SUMMARY)):
                runs.setdefault(name, rf.Run(rundir, name, force))
    return runs


def evaluate_reading(r, runs, claims, tols, pv, noise=None):
    """Every claim under reading R: claims.py's row, its verdict beside the noise floor (pass, FAIL or
    unresolved) in 'result' and claims.py's own in 'result_alone'."""
    rows = {}
    for c in claims:
        cid = c["claim"]
        need = cl.NEEDS[cid][0]
        if any(n not in runs for n in need):
            rows[cid] = {"claim": cid, "result": "not run", "capsim": "needs %s" % ", ".join(
                n for n in need if n not in runs), "difference": "-"}
            continue
        row = cl.evaluate(cid, c, tols[cid], runs, pv)
        if cid in RUPTURE_CLAIMS and row.get("value") is None:
            row["end_point"] = float(np.max(runs[need[0]].disp_percent)) / 100.0
        paper = cr.paper_value(pv, c["paper_value_ref"]) if c["paper_value_ref"] else None
        row["result_alone"] = row["result"]
        row["result"] = verdict(row, tols[cid], paper, noise, r)
        rows[cid] = row
    return rows


def recorded_results(path, have, claims):
    """The readings an earlier study recorded (its readings.tsv) that this one has not evaluated: each
    claim's pass/FAIL and the C1-C4 error as recorded, with no runs. Their claims this study adds
    (C16) are 'not run'."""
    if path is None:
        return []
    table = {r["name"]: r for r in readings(select=False)}
    out = []
    for row in cr.read_tsv(path):
        name = row["reading"]
        if name in have:
            continue
        if name not in table:
            cr.die("%s: reading '%s' is not in paper/readings.tsv" % (path, name))
        rows = {c["claim"]: {"claim": c["claim"], "result": row.get(c["claim"], "not run"),
                             "capsim": "(recorded)", "difference": "-"} for c in claims}
        out.append({"reading": table[name], "runs": {}, "rows": rows, "recorded": True, "paper": None,
                    "passed": sum(v["result"] == "pass" for v in rows.values()),
                    "error": float(row["c1_c4_error"]), "steps": int(row["steps"]), "cpu_s": float(row["cpu_s"])})
    return out


def total_error(rows, pv, claims):
    err = 0.0
    by_id = {c["claim"]: c for c in claims}
    for cid in ("C1", "C2", "C3", "C4"):
        row = rows[cid]
        paper = cr.paper_value(pv, by_id[cid]["paper_value_ref"])
        val = row.get("metric")
        err += 1.0 if val is None else abs(val / paper - 1.0)
    return err


def claim_groups(refdir):
    """{group: [claims]} of reference_data/claim_groups.tsv; the group 'excluded' is never ranked."""
    return {row["group"]: row["claims"].split(",") for row in cr.read_tsv(os.path.join(refdir, "claim_groups.tsv"))}


def ranked_claims(results, groups):
    """The claims every ranked reading ran, without the excluded ones."""
    excluded = set(groups.get("excluded", []))
    ranked = [res for res in results if res["reading"]["rank"] == "ranked"]
    ids = [cid for cid in results[0]["rows"] if cid not in excluded]
    return [cid for cid in ids if all(res["rows"][cid]["result"] != "not run" for res in ranked)]


def group_score(rows, groups, common):
    """Sum over the groups of the fraction of their ranked claims that pass (each group counts once)."""
    score = 0.0
    for group, members in groups.items():
        if group == "excluded":
            continue
        ran = [c for c in members if c in common]
        if ran:
            score += sum(rows[c]["result"] == "pass" for c in ran) / len(ran)
    return score


def floor_reading(r, noise):
    """Whose twins give reading R's noise floor: its own when they were run; a block-1 reading on the
    paper's plate and fluid, the literal reading's; a block-2 reading (the best fluid reading with a shell
    reading), the best reading's; else none (paper/PREREGISTRATION.md)."""
    if noise is None:
        return None
    have = {k.split("/", 1)[0] for k in noise["floors"]}
    if r["name"] in have:
        return r["name"]
    if r["block"] == 1 and plate_is_literal(r) and "literal" in have:
        return "literal"
    if r["block"] == 2:
        return next((x for x in have if x != "literal"), None)
    return None


def floor_of(noise, r, key):
    """The floor entry of KEY (e.g. claims/C4/value) for reading R, or None when not measured."""
    who = floor_reading(r, noise)
    return None if who is None else noise["floors"].get("%s/%s" % (who, key))


def error_floor(noise, r, paper):
    """The noise floor of a reading's C1-C4 error (sum of |floor / paper| of C1-C4); None when it is not
    measured or a twin disagrees in kind (a rupture in one, none in another)."""
    total = 0.0
    for cid in ("C1", "C2", "C3", "C4"):
        fl = floor_of(noise, r, "claims/%s/value" % cid)
        if fl is None or fl.get("floor") is None:
            return None
        total += abs(fl["floor"] / paper[cid])
    return total


def edges(row, tol, paper):
    """The tolerance's edges a metric is judged against (empty for categories)."""
    t = tol["tolerance"]
    if tol["kind"] == "rel":
        return [paper * (1 - float(t)), paper * (1 + float(t))]
    if tol["kind"] == "abs":
        return [paper - float(t), paper + float(t)]
    if tol["kind"] in ("greater", "atleast") and not isinstance(row.get("value"), list):
        return [float(t)]
    return []


def verdict(row, tol, paper, noise, r):
    """pass, FAIL or unresolved: unresolved when the twins disagree on the claim's result or value in kind,
    or its metric lies within its floor of a tolerance edge."""
    if row["result"] == "not run" or noise is None:
        return row["result"]
    cid = row["claim"]
    # Another reading's twins (a proxy floor) lend the size of their scatter, not their own verdict:
    # that the literal twins disagree on the literal result says nothing of another reading's result.
    own = floor_reading(r, noise) == r["name"]
    keys = ["claims/%s/result" % cid] if own else []
    for key in keys + ["claims/%s/value" % cid]:
        fl = floor_of(noise, r, key)
        if fl is not None and "unresolved" in fl:
            return "unresolved"
    fl = floor_of(noise, r, "claims/%s/value" % cid)
    v = row.get("value")
    if fl is not None and isinstance(v, float) and any(abs(v - e) <= fl["floor"] for e in edges(row, tol, paper)):
        return "unresolved"
    # No rupture by the end point: a twin could rupture as early as the end point less the floor.
    end = row.get("end_point")
    if fl is not None and v is None and end is not None and any(e >= end - fl["floor"] for e in edges(row, tol, paper)):
        return "unresolved"
    if cid == "C16":
        for d, f, lo, hi in row.get("points", []):
            fl = floor_of(noise, r, "hertz/force_at_%g" % d)
            if fl is not None and ("unresolved" in fl or min(abs(f - lo), abs(f - hi)) <= fl["floor"]):
                return "unresolved"
    return row["result"]


def rank(results, groups, noise=None):
    """Pre-registered rule (paper/PREREGISTRATION.md): ranked readings only; the claims every ranked
    reading ran, linked claims grouped and counted once, C15 left out; the highest group score, then the
    smallest C1-C4 error. Returns (ordered ranked results, the ranked claims, the margin to the second)."""
    common = ranked_claims(results, groups)
    for res in results:
        res["score"] = group_score(res["rows"], groups, common)
    order = sorted([r for r in results if r["reading"]["rank"] == "ranked"], key=lambda x: (-x["score"], x["error"]))
    margin = None
    if len(order) > 1:
        a, b = order[0], order[1]
        fa, fb = (error_floor(noise, x["reading"], x["paper"]) for x in (a, b))
        floor = None if fa is None or fb is None else fa + fb
        margin = {"score": a["score"] - b["score"], "error": b["error"] - a["error"], "error_floor": floor,
                  "resolved": a["score"] != b["score"] or (floor is not None and b["error"] - a["error"] > floor)}
    return order, common, margin


def cost(runs, r):
    if r["runs_from"] != r["name"]:
        return 0, 0.0  # reads another reading's runs: no runs of its own
    steps = wall = 0.0
    for name in r["capsules"]:
        s = runs[name].summary
        steps += s.get("steps", 0)
        wall += s.get("wall_seconds", 0) * s.get("threads", 1)
    return int(steps), wall


BLOCK_TITLES = {0: "block 0:\nfluid, drive", 1: "block 1:\nshell, force", 2: "block 2:\nbest fluid + shell"}
# Colours of the readings (matplotlib's tab20 without its greys, which the literal reading has).
PALETTE = ["#1f77b4", "#aec7e8", "#ff7f0e", "#ffbb78", "#2ca02c", "#98df8a", "#d62728", "#ff9896", "#9467bd",
           "#c5b0d5", "#8c564b", "#c49c94", "#e377c2", "#f7b6d2", "#bcbd22", "#dbdb8d", "#17becf", "#9edae5"]


def figure(results, out):
    """Force curves of the r_max = 1.03 and validation capsules, one row per pre-registration block (the
    literal reading in grey in every row), against the paper's two stated breaking points."""
    import plot_style as ps
    plt = ps.mpl()
    blocks = sorted({res["reading"]["block"] for res in results})
    fig = ps.figure(plt, 5.5 * len(blocks) + 1.0)
    axes = fig.subplots(len(blocks), 2, sharey=True, sharex=True, squeeze=False)
    panels = [("grid-kb4.67-rmax1.03", "%s = 1.03 $r_0$" % ps.RMAX, (45.0, 0.54)),
              ("validation", "%s = 1.2 $r_0$ (validation)" % ps.RMAX, (54.0, 1.46))]
    fig.suptitle("The readings' force curves, %s = 4.67 N/m" % ps.KB)
    literal = next((res for res in results if res["reading"]["name"] == "literal"), None)
    for row, block in zip(axes, blocks):
        members = [res for res in results if res["reading"]["block"] == block and res is not literal]
        for ax, (name, _, (d, f)) in zip(row, panels):
            if literal is not None and name in literal["runs"]:
                run = literal["runs"][name]
                ax.plot(run.disp_percent, 1e3 * run.force_N, lw=1.2, color="0.6", label="literal")
            for k, res in enumerate(members):
                run = res["runs"].get(name)
                r = res["reading"]
                if run is not None:
                    ax.plot(run.disp_percent, 1e3 * run.force_N, lw=0.8, color=PALETTE[k % len(PALETTE)],
                            label=r["name"].split(BLOCK2_JOIN)[-1] + ("" if r["rank"] == "ranked" else " (%s)" % r["rank"]))
            ax.plot([d], [f], "k*", ms=8, label="the paper's breaking point")
            ax.set_yscale("log")
            ax.set_ylim(1e-4, 5.0)
            ax.grid(alpha=0.3)
        row[0].set_ylabel("%s\n%s" % (BLOCK_TITLES.get(block, "block %d" % block), ps.label("plate force", "mN")))
        row[1].legend(loc="center left", bbox_to_anchor=(1.02, 0.5), fontsize=ps.MIN_FONT_PT, frameon=False)
    for ax, (_, title, _) in zip(axes[0], panels):
        ax.set_title(title)
    for ax in axes[-1]:
        ax.set_xlabel(ps.DISPLACEMENT)
    cr.save(ps.freeze(fig), out)


def main():
    p = cr.common_args(__doc__, out_required=True)
    p.add_argument("--noise", default=None, help="readings-noise.json of the readings' twins (scripts/readings_noise.py)")
    p.add_argument("--recorded", default=None, help="readings.tsv of an earlier study: the readings not run now")
    a = p.parse_args()
    cr.ensure_outdir(a.out)
    pv = cr.paper_values(a.ref)
    tols = cr.tolerances(a.ref, a.mode)
    claims = cr.claims(a.ref)
    noise = rf.read_json(a.noise) if a.noise else None
    paper = {c["claim"]: cr.paper_value(pv, c["paper_value_ref"]) for c in claims
             if c["claim"] in ("C1", "C2", "C3", "C4")}
    results = []
    for r in readings():
        runs = reading_runs(a.runs, r)
        rows = evaluate_reading(r, runs, claims, tols, pv, noise)
        for cid in ("C1", "C2", "C3", "C4"):
            rows[cid]["metric"] = rows[cid].get("value")
        steps, cpu = cost(runs, r)
        npass = sum(v["result"] == "pass" for v in rows.values())
        results.append({"reading": r, "runs": runs, "rows": rows, "passed": npass, "paper": paper,
                        "error": total_error(rows, pv, claims), "steps": steps, "cpu_s": cpu})
    for res in recorded_results(a.recorded, {res["reading"]["name"] for res in results}, claims):
        res["paper"] = paper
        results.append(res)
    groups = claim_groups(a.ref)
    order, common, margin = rank(results, groups, noise)
    best = order[0]
    write_tables(results, best, claims, a, ranking_lines(order, results, common, margin) + group_lines(
        results, groups, margin, order) + force_gap_lines(results, a, tols) + hertz_lines(results, a, tols) + block2_lines(results, noise) +
        block2_result_lines(results, noise, paper["C4"]))
    figure([res for res in results if not res.get("recorded")], a.out)
    print("wrote %s.{md,tsv,json,png}: best reading %s (%d claims pass, C1-C4 error %.2f)"
          % (a.out, best["reading"]["name"], best["passed"], best["error"]))


def validation_load(res):
    """(the validation capsule's breaking load N, or its peak force when it did not rupture; which)."""
    run = res["runs"]["validation"]
    got = cl.breaking_load(run)[0]
    return (got, "breaking load") if got is not None else (run.s("peak_force_N"), "peak, no rupture")


BLOCK2_JOIN = "+"  # a block-2 reading is named BEST+SHELL (paper/readings.tsv)


def block2_result_lines(results, noise, paper_load):
    """Block 2's answer: each shell reading's validation load with the literal fluid and drive (block 1)
    and with the best fluid reading (block 2), the factor the fluid adds, and the load against the
    paper's, beside the best reading's C4 floor."""
    fresh = {res["reading"]["name"]: res for res in results
             if not res.get("recorded") and "validation" in res["runs"]}
    pairs = [(name.split(BLOCK2_JOIN, 1), res) for name, res in fresh.items()
             if res["reading"]["block"] == 2 and BLOCK2_JOIN in name]
    if not pairs:
        return []
    fl = floor_of(noise, pairs[0][1]["reading"], "claims/C4/value")
    floor = None if fl is None or fl.get("floor") is None else fl["floor"]
    rows, top = [], None
    for (best, shell), res in [(("literal", "c0-1100-plate-1"), None)] + pairs:
        one = fresh.get(shell if res is not None else "literal")
        two = res if res is not None else fresh.get("c0-1100-plate-1")
        if one is None or two is None:
            continue
        (l1, k1), (l2, k2) = validation_load(one), validation_load(two)
        label = "(no shell change: `literal` and `c0-1100-plate-1`)" if res is None else "`%s`" % shell
        rows.append([label, "%s (%s)" % (cr.mN(l1), k1), "%s (%s)" % (cr.mN(l2), k2), "%.2f" % (l2 / l1),
                     "%+.3g mN" % (1e3 * (l2 - l1)), "%.2f" % (l2 / paper_load), two["rows"]["C4"]["result"]])
        if res is not None and (top is None or l2 > top[1]):
            top = (two["reading"]["name"], l2)
    lines = ["## Block 2: the best fluid reading with each shell reading", "",
             "Each block-2 reading is `c0-1100-plate-1` (c0 = 1100 m/s, plate 1 m/s) with one block-1 shell "
             "reading (paper/PREREGISTRATION.md, \"Block 2\"). The validation capsule's load with the literal "
             "fluid and drive (the shell reading of block 1) and with the best fluid reading (block 2), the factor "
             "the fluid reading adds, and the load over the paper's %s. C4 floor of the best reading: %s." % (
                 cr.mN(paper_load), "not measured" if floor is None else cr.mN(floor)), ""]
    lines += tb.markdown_table(["shell reading", "literal fluid (block 1)", "best fluid (block 2)", "factor",
                                "change", "/ paper", "C4 (block 2)"], rows) + [""]
    if top is not None:
        lines += ["The largest block-2 load is %s under `%s`, %.2f x the paper's." % (
            cr.mN(top[1]), top[0], top[1] / paper_load), ""]
    return lines


def force_gap_lines(results, a, tols):
    """Where the paper's force is lost: per reading run now, the elastic force at 10 % of H0 against Hertz
    with the paper's E, the validation capsule's breaking load (or its peak when it did not rupture)
    against the paper's 1.46 mN, and the factor each moves from the literal reading."""
    E = cr.paper_value(cr.paper_values(a.ref), "youngs_modulus_E")
    tol = float(tols["C16"]["tolerance"])
    fresh = [res for res in results if not res.get("recorded") and "validation" in res["runs"]]
    lit = next((res for res in fresh if res["reading"]["name"] == "literal"), None)
    if lit is None:
        return []

    def elastic(res):
        d, f, _, hi = res["rows"]["C16"]["points"][-1]
        return f, f / (hi / (1 + tol))

    load = validation_load
    f_lit, _ = elastic(lit)
    l_lit, _ = load(lit)
    rows, best = [], {}
    for res in fresh:
        f, ratio = elastic(res)
        value, kind = load(res)
        rows.append([res["reading"]["name"], res["reading"]["rank"], cr.mN(f), "%.2f" % ratio, "%.2f" % (f / f_lit),
                     "%s (%s)" % (cr.mN(value), kind), "%.2f" % (value / 1.46e-3), "%.2f" % (value / l_lit)])
        if res["reading"]["rank"] == "ranked" and value > best.get(kind, ("", 0.0))[1]:
            best[kind] = (res["reading"]["name"], value)
    top = ["the largest %s of a ranked reading is %s under `%s` (%.2f x the paper's)" % (
        kind, cr.mN(best[kind][1]), best[kind][0], best[kind][1] / 1.46e-3)
        for kind in ("breaking load", "peak, no rupture") if kind in best]
    lines = ["## The force gap", "",
             "Per reading run by this study: the validation capsule's force at 10 %% of H0 against Hertz between "
             "two plates with the paper's E = %.3g MPa (nu = 0.5), and its breaking load against the paper's "
             "1.46 mN, each also over the literal reading's. The literal capsule carries %s at 10 %% (%.2f x "
             "Hertz) and %s at its breaking point; %s." % (E / 1e6, cr.mN(f_lit), elastic(lit)[1], cr.mN(l_lit),
                                                         "; ".join(top).replace("peak, no rupture", "peak of a capsule that did not rupture")), ""]
    return lines + tb.markdown_table(["reading", "rank", "F at 10 %", "/ Hertz", "/ literal", "validation load",
                                      "/ 1.46 mN", "/ literal"], rows) + [""]


def block2_lines(results, noise):
    """Block 2's readings by the rule fixed before block 1's runs (paper/PREREGISTRATION.md): the best
    fluid reading combined with each block-1 shell reading whose C4 value moved from the literal one by
    more than the literal C4 floor (a rupture where literal has none, or none where it has one, moves)."""
    lit = next((res for res in results if res["reading"]["name"] == "literal" and not res.get("recorded")), None)
    if lit is None:
        return []
    fl = floor_of(noise, lit["reading"], "claims/C4/value")
    floor = None if fl is None else fl.get("floor")
    v0 = lit["rows"]["C4"].get("value")
    rows, moved = [], []
    for res in results:
        r = res["reading"]
        if r["block"] != 1 or r["force"] != "plate" or res.get("recorded") or r["runs_from"] != r["name"]:
            continue
        v = res["rows"]["C4"].get("value")
        if v is None or v0 is None:
            d, m = "-", (v is None) != (v0 is None)
        else:
            d, m = "%+.3g mN" % (1e3 * (v - v0)), floor is not None and abs(v - v0) > floor
        rows.append([r["name"], "-" if v is None else cr.mN(v), d, "yes" if m else "no"])
        if m:
            moved.append(r["name"])
    return ["## Block 2 by its rule", "",
            "Block-1 shell readings whose C4 (the validation capsule's breaking load) moved from the literal "
            "reading's %s by more than the literal C4 floor (%s); each becomes a block-2 reading combined with "
            "the best fluid reading." % ("-" if v0 is None else cr.mN(v0),
                                         "not measured" if floor is None else cr.mN(floor)), ""] + \
        tb.markdown_table(["reading", "C4 value", "change from literal", "moved beyond the floor"], rows) + \
        ["", "Moved: %s." % (", ".join("`%s`" % m for m in moved) or "none"), ""]


def group_lines(results, groups, margin, order):
    """The answer in one table (REPORT.md opens with it): each claim group, the ranked readings that pass
    all of its claims, and for a group no reading passes, why (the measured reason of the section below)."""
    lines = ["## Claim groups: which readings pass", "",
             "Each group of reference_data/claim_groups.tsv, the readings that pass every claim of it (verdicts "
             "beside the noise floor: a claim within its floor of a tolerance edge is unresolved, not passed), "
             "and the readings for which it is unresolved.", ""]
    rows = []
    for group, members in groups.items():
        if group == "excluded":
            continue
        ran = [res for res in results if any(res["rows"][c]["result"] != "not run" for c in members)]
        ok = [res["reading"]["name"] for res in ran if all(res["rows"][c]["result"] == "pass" for c in members)]
        unres = [res["reading"]["name"] for res in ran
                 if any(res["rows"][c]["result"] == "unresolved" for c in members)]
        why = "; ".join("%s: %s" % (c, no_pass_reason(results, c)) for c in members
                        if no_pass_reason(results, c)) if not ok else ""
        rows.append([group, ", ".join(members), "%d" % len(ran), ", ".join("`%s`" % n for n in ok) or "**none**",
                     ", ".join("`%s`" % n for n in unres) or "-", why or "-"])
    lines += tb.markdown_table(["group", "claims", "readings that ran it", "pass", "unresolved",
                                "why none passes (measured)"], rows)
    if margin is not None:
        lines += ["", ("Best by the pre-registered rule: **%s**." % order[0]["reading"]["name"]) if margin["resolved"]
                  else "By the pre-registered rule the top two (`%s`, `%s`) are not separated by more than the noise "
                       "floor (or it is not measured): no single best reading is named." % (
                           order[0]["reading"]["name"], order[1]["reading"]["name"])]
    return lines + [""]


def ranking_lines(order, results, common, margin):
    """The grouped ranking with its margin beside the noise floor (a section of readings.md)."""
    lines = ["## Ranking by the pre-registered rule", "",
             "Rule: paper/PREREGISTRATION.md. Claims ranked (every ranked reading ran them; C15 and the grid's claims of readings without the "
             "grid left out): %s. Groups: reference_data/claim_groups.tsv." % ", ".join(common), ""]
    lines += tb.markdown_table(["rank", "reading", "group score", "C1-C4 error", "block", "runs"], [
        ["%d" % (k + 1), res["reading"]["name"], "%.2f" % res["score"], "%.2f" % res["error"],
         "%d" % res["reading"]["block"], "recorded by an earlier study" if res.get("recorded") else "this study"]
        for k, res in enumerate(order)])
    lines.append("")
    if margin is not None:
        a0, a1 = order[0]["reading"]["name"], order[1]["reading"]["name"]
        fl = "not measured (no noise floor of these readings)" if margin["error_floor"] is None \
            else "%.2f" % margin["error_floor"]
        lines.append("Margin of `%s` over `%s`: group score %+.2f, C1-C4 error %.2f; the error's noise floor %s." % (
            a0, a1, margin["score"], margin["error"], fl))
        lines.append("")
        lines.append("Best: **%s**." % a0 if margin["resolved"] else
                     "The top two are inside the noise floor (or it is not measured): no single best reading.")
    unranked = [res for res in results if res["reading"]["rank"] != "ranked"]
    if unranked:
        lines += ["", "Reported, not ranked: " + ", ".join("`%s` (%s, group score %.2f)" % (
            r["reading"]["name"], r["reading"]["rank"], r["score"]) for r in unranked) + "."]
    return lines + [""]


def hertz_lines(results, a, tols):
    """C16 under each reading, and beside it the empty shell's small-deflection stiffness against
    Reissner's thin-shell law with the lattice's own E and thickness (a check that needs no paper)."""
    import shell_theory as st
    import theory_compare as tc
    E = cr.paper_value(cr.paper_values(a.ref), "youngs_modulus_E")
    tol = float(tols["C16"]["tolerance"])
    rows = []
    for res in results:
        run = res["runs"].get("validation")
        if run is None:
            continue
        points = res["rows"]["C16"]["points"]
        empty = res["runs"].get("empty-shell")
        ratio = "-"
        if empty is not None:
            lat = tc.lattice(empty)
            d, f = empty.disp_percent, empty.force_N
            sel = (d >= tc.FIT_WINDOW[0]) & (d <= tc.FIT_WINDOW[1])
            if sel.sum() >= 3:
                k = float(np.polyfit(d[sel] / 100.0 * empty.H0, f[sel], 1)[0])
                ratio = "%.2f" % (k / st.reissner_force(lat["E"], lat["t"], lat["R"], tc.NU, 1.0))
        rows.append([res["reading"]["name"]] + ["%s (band %s-%s)" % (cr.mN(f), cr.mN(lo), cr.mN(hi))
                                                for _, f, lo, hi in points] +
                    [res["rows"]["C16"]["result"], ratio])
    lines = ["## C16: the elastic region against Hertz, and the empty shell against Reissner", "",
             "C16: the validation capsule's force at 5 and 10 %% of H0 against Hertz between two plates with the "
             "paper's E = %.3g MPa, R = 15.5 um, within [%.0f %% of nu = 0.3's, %.0f %% of nu = 0.5's] "
             "(paper/PREREGISTRATION.md). Reissner: the empty shell's stiffness dF/d(delta) over %g-%g %% of H0 "
             "over Reissner's 2 E t^2 / (R sqrt(3 (1 - nu^2))) with the lattice's own E = 5 kb / dL, t (its "
             "particle volume over the mid-surface) and nu = %g (docs/theory.md; for the quad-mesh sphere E = "
             "5 kb / dL is the cubic lattice's relation, not derived for that mesh)." % (
                 E / 1e6, 100 * (1 - tol), 100 * (1 + tol), tc.FIT_WINDOW[0], tc.FIT_WINDOW[1], tc.NU), ""]
    lines += tb.markdown_table(["reading", "F at 5 %", "F at 10 %", "C16", "empty shell / Reissner"], rows) + [""]
    return lines + kb_hertz_lines(results, E, tol)


def kb_hertz_lines(results, E, tol):
    """The calibrated kb-hertz reading's kb by its pre-registered rule, from the literal run, beside the
    value its row in readings.tsv sets."""
    lit = next((res for res in results if res["reading"]["name"] == "literal" and "validation" in res["runs"]), None)
    row = next((res["reading"] for res in results if res["reading"]["name"] == "kb-hertz"), None)
    if lit is None or row is None:
        return []
    run = lit["runs"]["validation"]
    d, f, _, hi = lit["rows"]["C16"]["points"][-1]
    kb = run.kb * (hi / (1 + tol)) / f
    used = [x.split("=", 1)[1] for x in row["sets"] if x.startswith("shell.spring_constant=")]
    return ["`kb-hertz` (calibrated): kb = %.3g N/m x Hertz(%.0f %%, nu = 0.5) / F_literal(%.0f %%) = %.3g x %s / %s "
            "= %.3g N/m by its rule; its row sets %s N/m." % (run.kb, 100 * d, 100 * d, run.kb, cr.mN(hi / (1 + tol)),
                                                             cr.mN(f), kb, used[0] if used else "no kb"), ""]


def no_pass_reason(results, cid, detail=True):
    """Why no reading passes claim CID ("" when one does or none ran it): the closest value (C1-C4) or an
    example, with (detail) the measured reason."""
    if any(res["rows"][cid]["result"] == "pass" for res in results):
        return ""
    ran = [res for res in results if res["rows"][cid]["result"] != "not run"]
    if not ran:
        return ""
    if cid not in ("C1", "C2", "C3", "C4"):
        return "fails under all %d readings that ran it; e.g. `%s`: %s.%s" % (
            len(ran), ran[0]["reading"]["name"], ran[0]["rows"][cid]["capsim"],
            exponent_reason(results) if cid == "C10" and detail else "")
    best_r = min(ran, key=lambda res: abs((res["rows"][cid].get("metric") or 0) / res["paper"][cid] - 1))
    v = best_r["rows"][cid].get("metric")
    text = "closest %s under `%s`, paper %s (%s)." % (
        "none" if v is None else ("%.3g mN" % (1e3 * v) if cid in ("C2", "C4") else "%.1f %%" % (100 * v)),
        best_r["reading"]["name"], best_r["rows"][cid].get("paper", "-"),
        "no reading ruptured" if v is None else "%.2g x the paper's value" % (v / best_r["paper"][cid]))
    if detail:
        text += {"C2": lambda: early_break_reason(results, best_r["paper"][cid]),
                 "C4": lambda: pressure_reason(results, cid, best_r["paper"][cid])}.get(cid, lambda: "")()
    return text


def write_tables(results, best, claims, a, ranking):
    ids = [c["claim"] for c in claims]
    lines = ["# Readings of the paper: every claim under every reading (%s)" % a.mode, "",
             "Rule fixed before the runs (paper/PREREGISTRATION.md): the highest score over claim groups, each "
             "group once, then the smallest C1-C4 error (sum of |capsim / paper - 1|). First by the rule: **%s** "
             "(%s); whether it is named best beside the noise floor: \"Ranking by the pre-registered rule\" below." % (
                 best["reading"]["name"], best["reading"]["label"]),
             ""]
    shown = {"pass": "pass", "FAIL": "FAIL", "unresolved": "unres.", "not run": "-"}
    lines += tb.markdown_table(["reading"] + ids + ["passed", "C1-C4 error", "steps", "CPU s"], [
        [res["reading"]["name"]] + [shown[res["rows"][cid]["result"]] for cid in ids] +
        ["%d" % res["passed"], "%.2f" % res["error"], "%d" % res["steps"], "%.0f" % res["cpu_s"]]
        for res in results])
    lines += [""] + ranking
    lines += ["## C1-C4 under each reading", ""]
    lines += tb.markdown_table(["reading", "C1 rupture % (paper 45)", "C2 breaking load (paper 0.54 mN)",
                                "C3 rupture % (paper 54)", "C4 breaking load (paper 1.46 mN)"], [
        [res["reading"]["name"]] + [res["rows"][c]["capsim"] for c in ("C1", "C2", "C3", "C4")]
        for res in results])
    lines += ["", "## What no reading reaches", ""]
    for cid in ids:
        reason = no_pass_reason(results, cid)
        if reason:
            lines.append("- %s: %s" % (cid, reason))
    lines += ["", "## Readings", ""]
    for res in results:
        r = res["reading"]
        lines.append("- `%s`: %s; `%s`" % (r["name"], r["label"], " ".join(r["sets"]) or "(defaults)"))
    tb.write_text(a.out + ".md", lines)
    tb.write_tsv(a.out + ".tsv", ["reading"] + ids + ["passed", "c1_c4_error", "steps", "cpu_s"], [
        [res["reading"]["name"]] + [res["rows"][c]["result"] for c in ids] +
        ["%d" % res["passed"], "%.4f" % res["error"], "%d" % res["steps"], "%.1f" % res["cpu_s"]]
        for res in results])
    tb.write_json(a.out + ".json", {"mode": a.mode, "best": best["reading"]["name"], "readings": [
        {"reading": res["reading"]["name"], "passed": res["passed"], "c1_c4_error": res["error"],
         "steps": res["steps"], "cpu_s": res["cpu_s"],
         "claims": {c: {k: v for k, v in res["rows"][c].items() if k != "metric"} for c in ids}}
        for res in results]})


if __name__ == "__main__":
    main()

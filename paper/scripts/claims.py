#!/usr/bin/python3
"""Check every claim of reference_data/claims.tsv (the paper's
reported results, docs/model.md) against the runs, with the tolerances of
reference_data/claim_tolerances.tsv for the mode (full or quick).

capsim's value comes from summary.json and the run.h5 observables as capsim
wrote them; the only analysis here is reading off, interpolating, ordering,
fitting a power law to the early force curve (C10) and counting cracks
(the solver's crack count from summary.json, read by fracture_mode.py). How
each claim is measured: paper/DEVIATIONS.md D16.

Writes OUT.tsv and OUT.json (all claims), or with --only CN prints one
claim; --runs-of CN prints the runs claim CN needs (for the Makefile).
A failed claim is a result, not an error: the exit status is 0 either way.
"""
import math
import sys
from typing import NamedTuple, Optional

import numpy as np

import capsim_runs as cr
import fracture_mode as fm
import run_folder as rf
import tables as tb

K = lambda kb, r: cr.grid_name(kb, r)
KB47 = 4.67

# claim -> (runs needed, deviations that bear on it)
NEEDS = {
    "C1": ([K(KB47, 1.03)], "D1, D5, D7"),
    "C2": ([K(KB47, 1.03)], "D1, D5, D7"),
    # kb 4.67 / r_max 1.2 is the validation capsule: its own run (to 75 % of H0, D67), not the grid's copy of
    # it (to 70 %), so that C3 and C4 read the same rupture as C11 and C14 (one group) and the readings study.
    "C3": (["validation"], "D1, D5, D7"),
    "C4": (["validation"], "D1, D5, D7"),
    "C5": (cr.GRID_RUNS, "D5, D10"),
    "C6": (cr.GRID_RUNS, "D5, D10"),
    "C7": ([K(kb, r) for kb in (1.56, 14.0) for r in cr.GRID_RMAX], "D5, D10"),
    "C8": ([K(14.0, r) for r in cr.GRID_RMAX], "D6, D10, D20, D23"),
    "C9": ([K(1.56, r) for r in cr.GRID_RMAX], "D6, D10, D20, D23"),
    "C10": (["validation"], "D6, D7"),
    "C11": (["validation"], "D5"),
    "C12": (["validation", "empty-shell"], "D2, D5"),
    "C13": (["validation"], "D2, D5"),
    "C14": (["validation"], "D5, D11"),
    "C15": (["validation"], "D7"),
    "C16": (["validation"], "D7, D10"),
}


def no_rupture(run):
    return "no rupture by %.0f %% (peak force %s at %s)" % (
        100 * run.s("final_displacement"), cr.mN(run.s("peak_force_N")),
        cr.pct(run.s("displacement_at_peak")))


# Each returns (capsim text, metric, extra condition ok, note)
def c_rupture_disp(runs, name):
    r = runs[name]
    rd = r.s("rupture_displacement")
    if rd is None:
        return no_rupture(r), None, True, ""
    return "%s (%s)" % (cr.pct(rd), name), rd, True, "first broken bond at %s" % cr.pct(r.s("first_break_displacement"))


def breaking_load(run):
    """(largest force up to the rupture row, force at the rupture row), N; None, None without rupture."""
    upto = run.rows_up_to_rupture()
    if upto is None:
        return None, None
    return float(run.force_N[upto].max()), run.s("rupture_force_N")


def c_breaking_load(runs, name):
    """The load that initiated the breakage (reference_data/README.md): a run that never ruptured did not break."""
    r = runs[name]
    peak, at = breaking_load(r)
    if peak is None:
        return (no_rupture(r), None, True,
                "did not break; largest force %s" % cr.mN(float(np.max(r.force_N))))
    return ("%s (breaking load: largest force up to rupture, %s)" % (cr.mN(peak), name), peak, True,
            "force at the rupture row %s, rupture at %s" % (cr.mN(at), cr.pct(r.s("rupture_displacement"))))


def c_order(runs, what):
    """C5/C6: rupture displacement or breaking load increases with r_max for every kb; a run that
    never ruptured did not break by its end, so it counts as later and stronger than any that did."""
    value = {"rupture": lambda r: r.s("rupture_displacement"), "load": lambda r: breaking_load(r)[0]}[what]
    ok_all, parts = True, []
    for kb in cr.GRID_KB:
        vals = [value(runs[K(kb, rm)]) for rm in cr.GRID_RMAX]
        vals = [math.inf if v is None else v for v in vals]
        fmt = (lambda v: "%.1f %%" % (100 * v)) if what == "rupture" else (lambda v: "%.3g mN" % (1e3 * v))
        txt = ", ".join("none" if math.isinf(v) else fmt(v) for v in vals)
        ok = all(vals[i] < vals[i + 1] for i in range(2))
        ok_all &= ok
        parts.append("kb %g: %s (%s)" % (kb, txt, "ordered" if ok else "not ordered"))
    nr = sum(runs[n].s("rupture_displacement") is not None for n in cr.GRID_RUNS)
    note = "values for r_max = 1.03, 1.2, 1.27 r0; %d of 9 runs ruptured (none: no rupture by the end)" % nr
    if what == "load":
        note += "; breaking load = the largest force up to rupture"
    return "; ".join(parts), ok_all, True, note


def c_spread(runs):
    spread = {}
    for kb in (1.56, 14.0):
        f = [runs[K(kb, r)].s("peak_force_N") for r in cr.GRID_RMAX]
        spread[kb] = (f[2] - f[0]) / f[2]
    ratio = spread[14.0] / spread[1.56] if spread[1.56] != 0 else math.inf
    nr = sum(runs[K(kb, r)].s("rupture_displacement") is not None for kb in (1.56, 14.0) for r in cr.GRID_RMAX)
    return ("relative peak-force spread over r_max: %.3g at kb 14, %.3g at kb 1.56; ratio %.3g"
            % (spread[14.0], spread[1.56], ratio)), ratio, True, \
        "(F(1.27) - F(1.03)) / F(1.27); %d of these 6 runs ruptured" % nr


def c_cracks(runs, kb):
    ms = [fm.fracture_mode(runs[K(kb, r)]) for r in cr.GRID_RMAX]
    txt = "; ".join("r_max %g: %s (%d)" % (r, m["mode"], m["cracks"]) for r, m in zip(cr.GRID_RMAX, ms))
    return txt, [m["cracks"] for m in ms], True, \
        "the solver's crack count: crack = cluster of >= %d broken bonds (area t^2), counted where it opened (D20)" \
        % ms[0]["min_crack_bonds"]


def c_exponent(runs):
    r = runs["validation"]
    d, f = r.disp_percent, r.force_N
    hi = 10.0
    fb = r.s("first_break_displacement")
    if fb is not None:
        hi = min(hi, 100 * fb)
    sel = (d >= 1.0) & (d <= hi) & (f > 0)
    if sel.sum() < 5:
        return "too few points in 1-%.1f %% for a fit" % hi, None, True, ""
    k, _ = np.polyfit(np.log(d[sel]), np.log(f[sel]), 1)
    return ("%.2f (fit over %.1f-%.1f %% of H0, %d points)" % (k, d[sel].min(), d[sel].max(), sel.sum()),
            k, True, "")


# C16 (paper/PREREGISTRATION.md): the elastic region against Hertz between two plates with the paper's E.
HERTZ_POINTS = (0.05, 0.10)       # fractions of H0
HERTZ_NU = (0.3, 0.5)             # the paper states no Poisson ratio: this bracket
HERTZ_RADIUS = 15.5e-6            # m, the outer radius (Table 1: 31 um diameter)


def hertz_force(E, nu, radius, approach):
    """Hertz, an elastic sphere between two rigid plates: F = (sqrt 2 / 3) E / (1 - nu^2) sqrt(R) delta^(3/2),
    delta the total approach of the plates (m); N."""
    return math.sqrt(2.0) / 3.0 * E / (1.0 - nu * nu) * math.sqrt(radius) * approach ** 1.5


def hertz_check(run, E, tol):
    """C16 on one run: [(d, capsim's smoothed F(d), low edge, high edge)] at 5 and 10 % of H0, and whether
    every point lies in [(1 - tol) F(nu = 0.3), (1 + tol) F(nu = 0.5)] (tol: claim_tolerances.tsv)."""
    points, ok = [], True
    for d in HERTZ_POINTS:
        f = float(cr.smoothed_force(run.disp_percent / 100.0, run.force_N, d)[0])
        lo = (1 - tol) * hertz_force(E, HERTZ_NU[0], HERTZ_RADIUS, d * run.H0)
        hi = (1 + tol) * hertz_force(E, HERTZ_NU[1], HERTZ_RADIUS, d * run.H0)
        points.append((d, f, lo, hi))
        ok &= lo <= f <= hi
    return points, bool(ok)


def c_hertz(runs, E, tol):
    """C16: the validation capsule's force at 5 and 10 % of H0 inside the Hertz band; the metric is the
    force at 10 % over Hertz's with nu = 0.5 (1: Hertz's stiffer edge)."""
    points, ok = hertz_check(runs["validation"], E, tol)
    text = "; ".join("%s at %.0f %% (band %s-%s)" % (cr.mN(f), 100 * d, cr.mN(lo), cr.mN(hi))
                     for d, f, lo, hi in points)
    d, f, _, hi = points[-1]
    return text, f / (hi / (1 + tol)), ok, "E = %.3g MPa, R = %.3g um" % (E / 1e6, 1e6 * HERTZ_RADIUS), \
        {"points": points}


def c_regions(runs):
    r = runs["validation"]
    f = r.force_N
    i = int(np.argmax(f))
    drop = 1.0 - (f[i:].min() / f[i]) if i < len(f) - 1 and f[i] > 0 else 0.0
    fb, rd = r.s("first_break_displacement"), r.s("rupture_displacement")
    inelastic = fb is not None and rd is not None and fb < rd
    txt = "first break %s, rupture %s, force drop after the peak %.0f %% of the peak" % (
        cr.pct(fb), cr.pct(rd) if rd is not None else "none", 100 * drop)
    note = "" if rd is not None else "no rupture: the third region (rupture and collapse) is missing"
    return txt, drop, inelastic, note


def c_empty(runs):
    v, e = runs["validation"], runs["empty-shell"]
    at = 50.0
    if v.disp_percent.max() < at or e.disp_percent.max() < at:
        return "a run ended before 50 %", None, True, ""
    fv = np.interp(at, v.disp_percent, v.force_N)
    fe = np.interp(at, e.disp_percent, e.force_N)
    ratio = fv / fe if fe > 0 else math.inf
    return ("F_filled / F_empty at 50 %% of H0 = %.3g / %.3g mN = %.2f"
            % (1e3 * fv, 1e3 * fe, ratio)), ratio, True, ""


def _ranks(x):
    r = np.empty(len(x))
    r[np.argsort(x, kind="mergesort")] = np.arange(len(x))
    return r


def c_pressure_rises(runs):
    r = runs["validation"]
    d, p = r.disp_percent, r.series(rf.MEAN_FLUID_PRESSURE)
    rd = r.s("rupture_displacement")
    sel = d <= (100 * rd if rd is not None else d.max())
    rho = float(np.corrcoef(_ranks(d[sel]), _ranks(p[sel]))[0, 1])
    p0, p1 = p[0], p[sel][-1]
    return ("Spearman %.2f up to %s; mean fluid pressure %.3g Pa -> %.3g Pa"
            % (rho, "rupture" if rd is not None else "the end", p0, p1)), rho, p1 > p0, ""


def c_pressure_falls(runs):
    r = runs["validation"]
    p = r.series(rf.MEAN_FLUID_PRESSURE)
    rd = r.s("rupture_displacement")
    i = int(np.argmax(p))
    drop = 1.0 - p[-1] / p[i] if p[i] > 0 else 0.0
    txt = "max %.3g Pa at %.1f %%, end %.3g Pa (drop %.0f %%)" % (p[i], r.disp_percent[i], p[-1], 100 * drop)
    if rd is None:
        return txt + "; no rupture", drop, False, "the shell never broke open (> 1 % fluid out)"
    return txt + "; rupture at %s" % cr.pct(rd), drop, True, ""


def c_convention(runs):
    r = runs["validation"]
    return ("displacement_percent = plate travel since contact / H0, H0 = %.3g um"
            % (1e6 * r.H0)), None, True, "by construction"


class Context(NamedTuple):
    """What a claim's check may read besides the runs: the paper's value of it (paper_values.tsv; None for
    a claim without one) and its tolerance (claim_tolerances.tsv's cell, as written)."""
    paper: Optional[float]
    tolerance: str


def runs_only(check):
    """A check that reads the runs alone, called as every check is: check(runs, context)."""
    return lambda R, _ctx: check(R)


# Every check: (runs, Context) -> (text, metric, extra verdict, note[, fields its row adds]).
FUNCS = {
    "C1": runs_only(lambda R: c_rupture_disp(R, K(KB47, 1.03))),
    "C2": runs_only(lambda R: c_breaking_load(R, K(KB47, 1.03))),
    "C3": runs_only(lambda R: c_rupture_disp(R, "validation")),
    "C4": runs_only(lambda R: c_breaking_load(R, "validation")),
    "C5": runs_only(lambda R: c_order(R, "rupture")),
    "C6": runs_only(lambda R: c_order(R, "load")),
    "C7": runs_only(c_spread),
    "C8": runs_only(lambda R: c_cracks(R, 14.0)),
    "C9": runs_only(lambda R: c_cracks(R, 1.56)),
    "C10": runs_only(c_exponent),
    "C11": runs_only(c_regions),
    "C12": runs_only(c_empty),
    "C13": runs_only(c_pressure_rises),
    "C14": runs_only(c_pressure_falls),
    "C15": runs_only(c_convention),
    "C16": lambda R, ctx: c_hertz(R, ctx.paper, float(ctx.tolerance)),
}


def evaluate(cid, claim, tol, runs, pv):
    kind, t = tol["kind"], tol["tolerance"]
    paper = cr.paper_value(pv, claim["paper_value_ref"]) if claim["paper_value_ref"] else None
    text, metric, extra, note, *fields = FUNCS[cid](runs, Context(paper, t))
    diff = "-"
    if kind == "abs":
        ok = metric is not None and abs(metric - paper) <= float(t)
        if metric is not None:
            diff = "%+.1f points of H0" % (100 * (metric - paper)) if "displacement" in claim["paper_value_ref"] \
                else "%+.3g" % (metric - paper)
        tol_txt = ("+/- %g points of H0" % (100 * float(t))) if "displacement" in claim["paper_value_ref"] \
            else "+/- %g" % float(t)
    elif kind == "rel":
        ok = metric is not None and abs(metric / paper - 1) <= float(t)
        if metric is not None:
            diff = "%+.0f %% (%s)" % (100 * (metric / paper - 1), cr.mN(metric - paper))
        tol_txt = "+/- %g %%" % (100 * float(t))
    elif kind == "order":
        ok = bool(metric)
        tol_txt = "strict ordering"
    elif kind == "greater":
        ok = metric is not None and metric > float(t)
        diff = "-" if metric is None else "%.3g vs > %g" % (metric, float(t))
        tol_txt = "> %g" % float(t)
    elif kind == "atleast" and isinstance(metric, list):
        ok = all(v >= float(t) for v in metric)
        diff = "cracks %s vs >= %g" % (metric, float(t))
        tol_txt = ">= %g in every run" % float(t)
    elif kind == "atleast":
        ok = metric is not None and metric >= float(t)
        diff = "-" if metric is None else "%.3g vs >= %g" % (metric, float(t))
        tol_txt = ">= %g" % float(t)
    elif kind == "equal":
        vals = metric if isinstance(metric, list) else [metric]
        ok = all(v == int(t) for v in vals)
        diff = "cracks %s vs %s" % (vals, t)
        tol_txt = "== %s in every run" % t
    elif kind == "convention":
        ok = True
        tol_txt = "convention"
    elif kind == "band":
        ok = True  # the band test is the claim's own (extra)
        diff = "-" if metric is None else "%.2f x Hertz (nu = 0.5) at 10 %%" % metric
        tol_txt = "[%g x Hertz(nu = 0.3), %g x Hertz(nu = 0.5)] at 5 and 10 %%" % (1 - float(t), 1 + float(t))
    else:
        cr.die("claim_tolerances.tsv: unknown kind '%s' for %s" % (kind, cid))
    ok = bool(ok and extra)
    return {
        "claim": cid, "statement": claim["statement"], "source": claim["source"],
        "runs": ", ".join(NEEDS[cid][0]) if len(NEEDS[cid][0]) < 4 else "%d grid runs" % len(NEEDS[cid][0]),
        "paper": claim["paper_value"], "capsim": text, "difference": diff,
        "tolerance": tol_txt, "tolerance_reason": tol["reason"],
        "result": "pass" if ok else "FAIL", "deviations": NEEDS[cid][1], "note": note,
        "value": metric_value(metric), **(fields[0] if fields else {}),
    }


def metric_value(metric):
    """The claim's metric as JSON (a number, a list, a truth value or None), unrounded, for
    `make compare` (scripts/compare.py)."""
    if isinstance(metric, (list, tuple)):
        return [metric_value(m) for m in metric]
    if hasattr(metric, "item"):  # a numpy scalar
        metric = metric.item()
    if isinstance(metric, bool) or metric is None:
        return metric
    return float(metric) if isinstance(metric, (int, float)) else str(metric)


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--runs-of":
        cid = sys.argv[2]
        if cid not in NEEDS:
            cr.die("unknown claim %s (C1-C%d)" % (cid, len(NEEDS)))
        print(" ".join(NEEDS[cid][0]))
        return
    p = cr.common_args(__doc__, out_required=False)
    p.add_argument("--only", default=None)
    a = p.parse_args()
    cr.ensure_outdir(a.out)
    pv = cr.paper_values(a.ref)
    tols = cr.tolerances(a.ref, a.mode)
    claims = cr.claims(a.ref)
    ids = [c["claim"] for c in claims]
    if set(ids) != set(FUNCS):
        cr.die("claims.tsv lists %s, claims.py checks %s" % (sorted(ids), sorted(FUNCS)))
    if not a.only and not a.out:
        cr.die("--out is required without --only")
    if a.only:
        claims = [c for c in claims if c["claim"] == a.only]
        if not claims:
            cr.die("unknown claim %s" % a.only)
    need = sorted({n for c in claims for n in NEEDS[c["claim"]][0]})
    runs = rf.load_runs(a.runs, need)
    res = []
    for c in claims:
        if c["claim"] not in tols:
            cr.die("claim_tolerances.tsv has no %s for mode %s" % (c["claim"], a.mode))
        res.append(evaluate(c["claim"], c, tols[c["claim"]], runs, pv))
    if a.only:
        r = res[0]
        print("%s %s [%s]: %s\n  paper:      %s\n  capsim:     %s\n  difference: %s\n  tolerance:  %s\n  deviations: %s%s"
              % (r["claim"], r["result"], a.mode, r["statement"], r["paper"], r["capsim"],
                 r["difference"], r["tolerance"], r["deviations"],
                 ("\n  note:       " + r["note"]) if r["note"] else ""))
        return
    cols = ["claim", "result", "statement", "paper", "capsim", "difference", "tolerance",
            "deviations", "runs", "note", "source", "tolerance_reason"]
    tb.write_tsv(a.out + ".tsv", cols, [[r[c] for c in cols] for r in res])
    tb.write_json(a.out + ".json", {"mode": a.mode, "claims": res})
    npass = sum(r["result"] == "pass" for r in res)
    print("wrote %s.tsv, %s.json: %d of %d claims pass (%s)" % (a.out, a.out, npass, len(res), a.mode))
    for r in res:
        print("  %-4s %-4s %s" % (r["claim"], r["result"], r["capsim"]))


if __name__ == "__main__":
    main()

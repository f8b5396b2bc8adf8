#!/usr/bin/python3
"""The readings' noise floor at the paper's resolution (paper/PREREGISTRATION.md):
the validation and r_max = 1.03 capsules of each named reading, run again with
one input that every scene states alike times 1 + 1e-12 (NOISE=mass, epsilon,
density: scripts/noise_twin.py), and once at 2 threads (NOISE=threads2).

A claim value's floor is the largest difference of a 1-thread twin from the
original; the 2-thread difference is reported beside it, not folded in (the
reference is made at 1 thread). A value that is a number in one run and absent
in another (a rupture in one twin, none in the other), or a category that the
twins change, is "unresolved": no verdict on it can be trusted.

Writes NOISE.json: {"floors": {"READING/claims/CID/value": {"floor": x} |
{"unresolved": [..]}, "READING/claims/CID/result": ...}, "threads": {same keys:
the 2-thread difference}, "twins": [...]} and NOISE.md, its table.

usage: readings_noise.py --runs RUNDIR --mode M --ref REFDIR --readings R.. --twins T..
                         --threads-twin NAME --out NOISE.json
"""
import os

import capsim_runs as cr
import claims as cl
import noise_floor as nf
import readings as rd
import run_folder as rf
import tables as tb

CAPSULES = ("validation", "grid-kb4.67-rmax1.03")


def twin_runs(base_dir, twin_dir, reading):
    """The runs claims.py reads for READING, its filled capsules from TWIN_DIR (the empty shell is
    the original's: no twin input reaches it, or it is not twinned)."""
    r = rd.reading(reading)
    runs = {}
    for name in CAPSULES:
        runs[name] = rf.Run(os.path.join(twin_dir, "readings", r["runs_from"]), name, r["force"])
    runs["grid-kb4.67-rmax1.2"] = runs["validation"]
    runs["empty-shell"] = rf.Run(os.path.join(base_dir, "readings", r["empty_from"]), "empty-shell", r["force"])
    return runs


def claim_values(runs, claims, tols, pv, E):
    """{CID/value: v, CID/result: pass|FAIL} of every claim the runs can decide, C16's two forces too."""
    out = {}
    for c in claims:
        cid = c["claim"]
        if any(n not in runs for n in cl.NEEDS[cid][0]):
            continue
        row = cl.evaluate(cid, c, tols[cid], runs, pv)
        out["claims/%s/value" % cid] = row["value"]
        out["claims/%s/result" % cid] = row["result"]
    points, _ = cl.hertz_check(runs["validation"], E, float(tols["C16"]["tolerance"]))
    for d, f, _, _ in points:
        out["hertz/force_at_%g" % d] = f
    return out


def floors_of(base, twins):
    floors = {}
    for key, v in base.items():
        values = [t.get(key) for t in twins]
        if isinstance(v, list) or any(isinstance(x, list) for x in values):
            floors[key] = nf.floor_of(str(v), [str(x) for x in values])
        else:
            floors[key] = nf.floor_of(v, values)
    return floors


def thread_differences(base, other):
    out = {}
    for key, v in base.items():
        w = other.get(key)
        if nf.is_number(v) and nf.is_number(w):
            out[key] = abs(w - v)
        else:
            out[key] = "same" if v == w else "differs: %s / %s" % (v, w)
    return out


def shown(floor):
    if "unresolved" in floor:
        return "unresolved (%s)" % " / ".join(str(v) for v in floor["unresolved"])
    return "%.3g" % floor["floor"] if floor["floor"] else "0 (exact)"


def table(noise, readings):
    lines = ["# The readings' noise floor (%s)" % noise["mode"], "",
             "Twins: %s at 1 thread (one input times 1 + 1e-12 each)%s." % (
                 ", ".join(noise["twins"]), ", and the original inputs at 2 threads" if noise["threads_twin"]
                 else "; the 2-thread twin was not run"), ""]
    rows = []
    for r in readings:
        for key in sorted(k for k in noise["floors"] if k.startswith(r + "/") and k.endswith("/value")
                          or k.startswith(r + "/hertz/")):
            v, d = noise["originals"].get(key), noise["threads"].get(key, "-")
            rows.append([r, key[len(r) + 1:], "%.4g" % v if nf.is_number(v) else str(v), shown(noise["floors"][key]),
                         "%.3g" % d if nf.is_number(d) else str(d)])
    return lines + tb.markdown_table(["reading", "value", "original (1 thread)", "floor (1 thread)",
                                      "|2 threads - 1 thread|"], rows) + [
        "", "Units: displacements as fractions of H0, forces in N, C10 an exponent, C11-C14 their ratios "
        "(reference_data/claim_tolerances.tsv); C16 the force at 10 % over Hertz's (nu = 0.5).", ""]


def main():
    p = cr.common_args(__doc__, out_required=True)
    p.add_argument("--readings", nargs="+", required=True)
    p.add_argument("--twins", nargs="+", required=True)
    p.add_argument("--threads-twin", default=None, help="the 2-thread twin's NOISE name (none: not reported)")
    a = p.parse_args()
    pv = cr.paper_values(a.ref)
    tols = cr.tolerances(a.ref, a.mode)
    claims = cr.claims(a.ref)
    E = cr.paper_value(pv, "youngs_modulus_E")
    floors, threads, originals = {}, {}, {}
    for r in a.readings:
        values = lambda d: claim_values(twin_runs(a.runs, d, r), claims, tols, pv, E)
        base = values(a.runs)
        originals.update({"%s/%s" % (r, k): v for k, v in base.items()})
        twins = [values("%s-noise-%s" % (a.runs, t)) for t in a.twins]
        for key, fl in floors_of(base, twins).items():
            floors["%s/%s" % (r, key)] = fl
        if a.threads_twin:
            for key, d in thread_differences(base, values("%s-noise-%s" % (a.runs, a.threads_twin))).items():
                threads["%s/%s" % (r, key)] = d
    noise = {"mode": a.mode, "twins": a.twins, "threads_twin": a.threads_twin, "floors": floors, "threads": threads,
             "originals": originals}
    tb.write_json(a.out, noise, sort_keys=True, final_newline=True)
    tb.write_text(os.path.splitext(a.out)[0] + ".md", table(noise, a.readings))
    print("wrote %s: %d values of %s" % (a.out, len(floors), ", ".join(a.readings)))


if __name__ == "__main__":
    main()

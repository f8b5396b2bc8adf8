#!/usr/bin/python3
"""The inverse reading (fitted, never ranked; paper/PREREGISTRATION.md): kb and r_max free, found by
`capsim design` under the best fluid reading so that each kb = 4.67 N/m capsule of the paper breaks
where and under the load the paper states (r_max = 1.2 r0: 54 % and 1.46 mN, C3 and C4; r_max = 1.03 r0:
45 % and 0.54 mN, C1 and C2). The paper gives both capsules one kb; the two searches are independent, so
one consistent pair exists only if they land on one kb (within the searches' parameter uncertainty).

usage: inverse.py --design V=DIR/design.json B=DIR/design.json --out FIGDIR/inverse
"""
import argparse

import run_folder as rf
import tables as tb

PRINTED = {"V": (4.67, 1.2, 0.54, 1.46e-3), "B": (4.67, 1.03, 0.45, 0.54e-3)}
LABEL = {"V": "validation capsule (C3, C4)", "B": "r_max = 1.03 capsule (C1, C2)"}


def found(design):
    """(kb N/m, r_max, achieved {target: value}, status, runs) of a design.json."""
    res = design["result"]
    par = res.get("parameters") or {}
    return (par.get("kb"), par.get("r_max"), res.get("achieved") or {}, res["status"], len(design["runs"]),
            res.get("relative_error") or {})


def consistent(kb_v, kb_b, tol=0.1):
    """One kb for both capsules: the two searches' kb within TOL (relative) of each other."""
    return kb_v is not None and kb_b is not None and abs(kb_v / kb_b - 1) <= tol


def lines_of(designs, sets):
    rows = []
    kbs = {}
    for cap, d in sorted(designs.items()):
        kb, rmax, ach, status, n, err = found(d)
        kbs[cap] = kb
        pkb, prmax, pd, pf = PRINTED[cap]
        rows.append([LABEL[cap], status, "%d" % n,
                     "-" if kb is None else "%.3g (%.2f x %g)" % (kb, kb / pkb, pkb),
                     "-" if rmax is None else "%.4g (printed %g)" % (rmax, prmax),
                     ", ".join("%s %.4g (%+.0f %%)" % (k, v, 100 * err.get(k, float("nan")))
                               for k, v in sorted(ach.items())) or "-"])
    stopped = [LABEL[cap] for cap, d in sorted(designs.items()) if found(d)[3] != "converged"]
    if consistent(kbs.get("V"), kbs.get("B")):
        verdict = "one consistent pair exists: both searches land within 10 %% on kb (%.3g and %.3g N/m)" % (
            kbs["V"], kbs["B"])
    else:
        verdict = "no consistent pair: the two capsules need kb values more than 10 % apart (or a search did not converge)"
    if stopped:
        verdict += "; %s stopped before its tolerance, its best run shown" % " and ".join(stopped)
    coarse = any(s.startswith("lattice.spacing=") for s in sets)
    where = ("the search at a coarser lattice than the paper's: its kb and r_max are that lattice's" if coarse
             else "at the paper's lattice, as the stage's runs")
    return ["## The inverse reading (fitted, not ranked)", "",
            "`capsim design` with kb and r_max free, targets the paper's rupture displacement and breaking load of "
            "each kb = 4.67 N/m capsule, under the best fluid reading; every run with `%s` (%s). The best run of "
            "each search is shown, with its error against the targets when the search stopped before its 5 %% "
            "tolerance. It is fitted to the targets: reported, never ranked." % (" ".join(sets), where), ""] + \
        tb.markdown_table(["capsule", "design status", "runs", "kb found (N/m)", "r_max found", "achieved"], rows) + [
        "", "Both capsules are printed with kb = 4.67 N/m: %s." % verdict, ""]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--design", nargs="+", required=True, help="CAPSULE=design.json (V, B)")
    p.add_argument("--out", required=True)
    a = p.parse_args()
    designs = {}
    for item in a.design:
        cap, path = item.split("=", 1)
        designs[cap] = rf.read_json(path)
    sets = designs[sorted(designs)[0]].get("sets", [])
    tb.write_text(a.out + ".md", lines_of(designs, sets if isinstance(sets, list) else [str(sets)]))
    print("wrote %s.md" % a.out)


if __name__ == "__main__":
    main()

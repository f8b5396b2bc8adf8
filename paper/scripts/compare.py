#!/usr/bin/python3
"""`make -C paper compare`: a fresh paper stage against the reference outputs
(paper/reference/MODE/values.json), value by value, within the noise floor of
each value (paper/reference/MODE/noise.json, scripts/noise_floor.py; D53, D61).
Prints every value that moved beyond its floor, appeared or disappeared, and
a tally; exits 1 when anything moved. Without a noise file (none is measured
at the paper's resolution, D61) every difference counts as moved.

usage: compare.py --mode M --fresh VALUES.json --reference VALUES.json [--noise NOISE.json]
"""
import argparse
import json
import os

import capsim_runs as cr
import reference_values as rv


def moved(ref, fresh, floor):
    """Why FRESH has moved from REF under FLOOR (None: it has not)."""
    if floor is not None and "unresolved" in floor:
        return None
    tol = 0.0 if floor is None else floor["floor"]
    if isinstance(ref, float) and isinstance(fresh, float) and not isinstance(ref, bool) \
            and not isinstance(fresh, bool):
        d = abs(fresh - ref)
        return None if d <= tol else "differs by %.4g (floor %.4g)" % (d, tol)
    return None if fresh == ref else "changed (floor: must be equal)"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mode", required=True, choices=["quick", "full"])
    p.add_argument("--fresh", required=True)
    p.add_argument("--reference", required=True)
    p.add_argument("--noise", default=None)
    a = p.parse_args()
    ref = rv.load(a.reference, a.mode)
    fresh = rv.load(a.fresh, a.mode)
    floors = None
    if a.noise and os.path.exists(a.noise):
        with open(a.noise) as f:
            nd = json.load(f)
        if nd.get("mode") != a.mode:
            cr.die("%s holds mode %s, not %s" % (a.noise, nd.get("mode"), a.mode))
        floors = nd["floors"]
    else:
        print("compare: no noise floor for mode %s (%s): every difference counts as moved"
              % (a.mode, a.noise or "none given"))
    out, unresolved = [], 0
    for name in sorted(set(ref) | set(fresh)):
        if name not in fresh:
            out.append((name, ref[name], "(missing)", "disappeared"))
            continue
        if name not in ref:
            out.append((name, "(missing)", fresh[name], "new: not in the reference"))
            continue
        fl = None if floors is None else floors.get(name)
        if floors is not None and fl is None:
            out.append((name, ref[name], fresh[name], "no noise floor for it (remake noise.json)"))
            continue
        if fl is not None and "unresolved" in fl:
            unresolved += 1
        why = moved(ref[name], fresh[name], fl)
        if why:
            out.append((name, ref[name], fresh[name], why))
    for name, r, f, why in out:
        print("moved: %s: reference %s, fresh %s: %s" % (name, r, f, why))
    n = len(set(ref) | set(fresh))
    print("compare (%s): %d values, %d within the noise floor (%d of them unresolved at it), %d moved; "
          "reference %s" % (a.mode, n, n - len(out), unresolved, len(out), a.reference))
    raise SystemExit(1 if out else 0)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""The noise floor of every value of the paper stage (DEVIATIONS.md D53, D61):
the stage run again twice, each time with one input multiplied by 1 + 1e-12
(NOISE=mass, NOISE=epsilon in paper/Makefile), and for each value the largest
difference of the two twins from the base run. After the first velocity
spikes the dynamics is chaotic, so a value that depends on them moves by this
much under any change of rounding; a value before them moves by ~1e-12.

Per value, NOISE.json holds one of
  {"floor": x}         a number: a fresh value within x of the reference has not moved
  {"floor": 0}         a number or category that no twin changed: it must be equal
  {"unresolved": [..]} the twins disagree in kind or category (a rupture in one, none in
                       another; another fracture mode): any fresh value is within the floor

usage: noise_floor.py --mode M --base VALUES.json --twins T1.json T2.json --out NOISE.json
"""
import argparse

import reference_values as rv
import tables as tb


def is_number(v):
    return isinstance(v, float) and not isinstance(v, bool)


def floor_of(base, twins):
    if all(is_number(t) for t in twins) and is_number(base):
        return {"floor": max(abs(t - base) for t in twins)}
    if all(t == base for t in twins):
        return {"floor": 0}
    seen = []
    for v in [base] + twins:
        if v not in seen:
            seen.append(v)
    return {"unresolved": seen}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mode", required=True, choices=["quick", "full"])
    p.add_argument("--base", required=True)
    p.add_argument("--twins", required=True, nargs="+")
    p.add_argument("--out", required=True)
    a = p.parse_args()
    base = rv.load(a.base, a.mode)
    twins = [rv.load(t, a.mode) for t in a.twins]
    floors = {}
    for name, v in base.items():
        floors[name] = floor_of(v, [t.get(name, "(missing)") for t in twins])
    tb.write_json(a.out, {"mode": a.mode, "twins": a.twins, "floors": floors}, sort_keys=True, final_newline=True)
    kinds = [("exact", lambda x: x.get("floor") == 0), ("a number's floor", lambda x: x.get("floor", 0) > 0),
             ("unresolved", lambda x: "unresolved" in x)]
    print("wrote %s: %d values, %s" % (a.out, len(floors), ", ".join(
        "%d %s" % (sum(1 for x in floors.values() if test(x)), k) for k, test in kinds)))


if __name__ == "__main__":
    main()

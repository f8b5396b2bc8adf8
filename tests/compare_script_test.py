#!/usr/bin/python3
"""paper/scripts/noise_floor.py and compare.py on made-up values.json files:
the floor is the largest twin difference (D53, D61); compare passes a value
within it, reports one beyond it, a changed category, a value that appeared
or disappeared, and accepts anything where the twins disagree in kind."""
import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPTS = os.path.join(os.path.dirname(HERE), "paper", "scripts")
failures = []


def check(cond, what):
    print(("ok:   " if cond else "FAIL: ") + what)
    if not cond:
        failures.append(what)


def write(path, values, mode="quick"):
    with open(path, "w") as f:
        json.dump({"mode": mode, "values": values}, f)


def run(script, *args):
    r = subprocess.run([sys.executable, "-B", os.path.join(SCRIPTS, script)] + list(args),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    return r.returncode, r.stdout


def main():
    d = tempfile.mkdtemp(prefix="capsim-compare-")
    base = {"a": 1.0, "b": 2.0, "mode": "single_crack", "rupture": 0.4, "exact": 5.0}
    twin1 = {"a": 1.0 + 1e-3, "b": 2.0, "mode": "single_crack", "rupture": None, "exact": 5.0}
    twin2 = {"a": 1.0 - 3e-3, "b": 2.0, "mode": "single_crack", "rupture": 0.41, "exact": 5.0}
    for name, v in (("base", base), ("t1", twin1), ("t2", twin2)):
        write(os.path.join(d, name + ".json"), v)
    noise = os.path.join(d, "noise.json")
    rc, out = run("noise_floor.py", "--mode", "quick", "--base", os.path.join(d, "base.json"),
                  "--twins", os.path.join(d, "t1.json"), os.path.join(d, "t2.json"), "--out", noise)
    check(rc == 0, "noise_floor.py exits 0 (%s)" % out.strip())
    with open(noise) as f:
        fl = json.load(f)["floors"]
    check(abs(fl["a"]["floor"] - 3e-3) < 1e-15, "floor of a is the larger twin difference, 3e-3: %s" % fl["a"])
    check(fl["b"] == {"floor": 0} and fl["mode"] == {"floor": 0}, "unchanged values have floor 0")
    check("unresolved" in fl["rupture"], "a rupture in one twin and none in the other is unresolved")

    def compare(fresh):
        write(os.path.join(d, "fresh.json"), fresh)
        return run("compare.py", "--mode", "quick", "--fresh", os.path.join(d, "fresh.json"),
                   "--reference", os.path.join(d, "base.json"), "--noise", noise)

    rc, out = compare(dict(base))
    check(rc == 0 and "0 moved" in out, "identical values: exit 0, nothing moved")
    rc, out = compare(dict(base, a=1.0 + 2.9e-3, rupture=None))
    check(rc == 0, "a within its floor and an unresolved value changed: exit 0 (%s)" % out.strip())
    rc, out = compare(dict(base, a=1.0 + 3.1e-3))
    check(rc == 1 and "moved: a:" in out, "a beyond its floor: exit 1 and named")
    rc, out = compare(dict(base, b=2.0 + 1e-15))
    check(rc == 1 and "moved: b:" in out, "a floor-0 number that changes by 1e-15 moved")
    rc, out = compare(dict(base, mode="multiple_cracks"))
    check(rc == 1 and "moved: mode:" in out, "a changed category moved")
    fresh = dict(base, new=1.0)
    del fresh["exact"]
    rc, out = compare(fresh)
    check(rc == 1 and "disappeared" in out and "new: not in the reference" in out,
          "a disappeared and a new value are both reported")
    write(os.path.join(d, "full.json"), base, mode="full")
    rc, out = run("compare.py", "--mode", "quick", "--fresh", os.path.join(d, "full.json"),
                  "--reference", os.path.join(d, "base.json"))
    check(rc != 0 and "not quick" in out, "a values file of the other mode is refused")
    shutil.rmtree(d)
    print("%d failure(s)" % len(failures))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()

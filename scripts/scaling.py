#!/usr/bin/python3
"""Cost per step and memory of the SPH fluid box from 1e4 to 1e6 particles.

Runs `capsim bench` on scene.geometry = fluid_box at several sizes, one process
per size (so peak RSS belongs to that size), and prints ms/step, particle-steps
per second, the fitted exponent of cost against N (cost ~ N^p) and the memory
per particle (peak RSS / N, and the marginal bytes per particle from the slope
of RSS against N, which leaves out the fixed cost of the binary).

  scripts/scaling.py [--capsim build/capsim] [--threads 1 2] [--steps 100] [--repeats 5]
"""
import argparse
import json
import math
import subprocess
import sys

# Sites per edge 2n+1 with side = 2n dL: 21^3 = 9,261 ... 101^3 = 1,030,301.
HALF_EDGES = [10, 15, 23, 34, 50]
SPACING = 1.07e-6


def bench(capsim, n, threads, steps, repeats):
    side = 2 * n * SPACING
    cmd = [capsim, "bench", "--json", "--steps", str(steps), "--warmup", "10", "--repeats", str(repeats),
           "--threads", str(threads), "--defaults", "--set", "scene.geometry=fluid_box", "--set", f"fluid_box.side={side:.6e}",
           "--set", "plates.model=wall", "--set", "plates.speed=2"]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def slope(xs, ys):
    lx = [math.log(x) for x in xs]
    ly = [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def linear_slope(xs, ys):
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((a - mx) * (b - my) for a, b in zip(xs, ys)) / sum((a - mx) ** 2 for a in xs)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--capsim", default="build/capsim")
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--json", help="also write every measurement to this file")
    a = ap.parse_args()
    rows = []
    for t in a.threads:
        for n in HALF_EDGES:
            j = bench(a.capsim, n, t, a.steps, a.repeats)
            rows.append(j)
            print(f"T={t} N={j['particles']:>9,d}  {j['ms_per_step']:9.3f} ms/step  "
                  f"{j['particle_steps_per_second'] / 1e6:6.2f} M particle-steps/s  "
                  f"{j['ns_per_particle_step']:6.1f} ns/particle-step  "
                  f"{j['neighbor_builds_per_step']:.3f} builds/step  "
                  f"peak RSS {j['peak_rss_bytes'] / j['particles']:6.0f} B/particle", flush=True)
        mine = [r for r in rows if r["threads"] == t]
        ns = [r["particles"] for r in mine]
        p = slope(ns, [r["ms_per_step"] for r in mine])
        marginal = linear_slope(ns, [r["peak_rss_bytes"] for r in mine])
        print(f"T={t}: cost per step ~ N^{p:.3f} over N = {ns[0]:,d} .. {ns[-1]:,d}; "
              f"memory {marginal:.0f} bytes per added particle (slope of peak RSS), "
              f"{mine[-1]['peak_rss_bytes'] / ns[-1]:.0f} B/particle at the largest N (RSS / N)", flush=True)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""The designer's map (`make -C paper map`): the validation capsule compressed to 70 % of H0 over an
N x N grid of two shell parameters, the bond stiffness kb (shell.spring_constant, log-spaced) and the
breaking stretch r_max (shell.break_ratio, evenly spaced), each point one capsim run through launch.py;
one figure with the rupture force, the rupture displacement, the fracture mode and the release
uniformity index over the grid (all read from each run's summary.json, as capsim wrote them).

  map.py --points --n N --kb LO:HI --rmax LO:HI       the point names, one line (for the Makefile)
  map.py --run NAME --rundir DIR --capsim C --threads T --launch MODE -- SCENE [RUN_SETS...]
                                                      one point: DIR/NAME from SCENE with NAME's kb and r_max
  map.py --plot --rundir DIR --n N --kb LO:HI --rmax LO:HI --mode quick|full --out BASE
                                                      BASE.png, BASE.pdf, BASE.tsv

A point's name holds its parameters as run (kb4.472-rmax1.165: kb = 4.472 N/m, r_max = 1.165), so a
point is the same run whatever grid it belongs to. A run that blew up (exit 1) is a point of the map
(its status is in the table, its cells are hatched); any other failure stops the map.
"""
import argparse
import math
import os
import re
import shutil
import sys

import launch as ln
import run_folder as rf
import tables as tb

NAME = re.compile(r"^kb([0-9.]+)-rmax([0-9.]+)$")
MODES = ["intact", "single_crack", "multiple_cracks"]


def span(text, what):
    try:
        lo, hi = (float(x) for x in text.split(":"))
    except ValueError:
        sys.exit("map.py: error: --%s '%s': expected LO:HI" % (what, text))
    if not (0 < lo < hi):
        sys.exit("map.py: error: --%s '%s': expected 0 < LO < HI" % (what, text))
    return lo, hi


def grid(n, kb, rmax):
    """kb log-spaced, r_max evenly spaced, each to 4 significant digits (the value the run uses)."""
    if n < 2:
        sys.exit("map.py: error: MAP_N=%d: expected a whole number >= 2" % n)
    if rmax[0] <= 1:
        sys.exit("map.py: error: --rmax %g:%g: r_max must be > 1" % rmax)
    kbs = ["%.4g" % (kb[0] * (kb[1] / kb[0]) ** (i / (n - 1))) for i in range(n)]
    rms = ["%.4g" % (rmax[0] + (rmax[1] - rmax[0]) * i / (n - 1)) for i in range(n)]
    if len(set(kbs)) < n or len(set(rms)) < n:
        sys.exit("map.py: error: MAP_N=%d: the grid's points coincide at 4 significant digits; widen the ranges" % n)
    return kbs, rms


def name_of(k, r):
    return "kb%s-rmax%s" % (k, r)


def run_point(a, rest):
    m = NAME.match(a.run)
    if not m:
        sys.exit("map.py: error: '%s' is not a map point name (kbK-rmaxR)" % a.run)
    out = os.path.join(a.rundir, a.run)
    tmp = out + ".tmp"
    os.makedirs(a.rundir, exist_ok=True)
    args = list(rest) + ["--set", "shell.spring_constant=" + m.group(1), "--set", "shell.break_ratio=" + m.group(2)]
    try:
        rc = ln.launch(a.launch, a.capsim, tmp, a.threads, args, name="map-" + a.run)
    except ln.LaunchError as e:
        sys.exit("map.py: error: point %s: %s" % (a.run, e))
    if rc not in (0, 1) or not os.path.exists(os.path.join(tmp, rf.SUMMARY)):
        sys.exit("map.py: error: point %s: exit %d; left in %s (make again continues it from its checkpoint)"
                 % (a.run, rc, tmp))
    shutil.rmtree(out, ignore_errors=True)
    os.rename(tmp, out)
    s = rf.read_summary(out, missing_ok=True)
    print("map point %s: %s, %.0f s" % (a.run, s.get("status"), s.get("wall_seconds", float("nan"))), flush=True)


def plot(a):
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap

    kbs, rms = grid(a.n, span(a.kb, "kb"), span(a.rmax, "rmax"))
    shape = (len(rms), len(kbs))
    force, disp, mode, unif = (np.full(shape, np.nan) for _ in range(4))
    failed = np.zeros(shape, bool)
    rows = []
    for j, r in enumerate(rms):
        for i, k in enumerate(kbs):
            d = os.path.join(a.rundir, name_of(k, r))
            s = rf.read_summary(d, missing_ok=True)
            if s is None:
                sys.exit("map.py: error: %s: no summary.json (make -C paper map runs it)" % d)
            status = s.get("status", "")
            failed[j, i] = not status.startswith("completed")
            f, x = s.get("rupture_force_N"), s.get("rupture_displacement")
            u, fm = s.get("release_uniformity_index"), s.get("fracture_mode")
            force[j, i] = f * 1e6 if f is not None else np.nan
            disp[j, i] = 100 * x if x is not None else np.nan
            unif[j, i] = u if u is not None else np.nan
            mode[j, i] = MODES.index(fm) if fm in MODES else np.nan
            rows.append([k, r, status, f, x, fm, s.get("crack_count"), u, s.get("fluid_released_fraction"),
                         s.get("wall_seconds")])

    ext = [math.log10(float(kbs[0])), math.log10(float(kbs[-1])), float(rms[0]), float(rms[-1])]
    dx = (ext[1] - ext[0]) / (2 * (len(kbs) - 1))
    dy = (ext[3] - ext[2]) / (2 * (len(rms) - 1))
    extent = [ext[0] - dx, ext[1] + dx, ext[2] - dy, ext[3] + dy]
    fig, axes = plt.subplots(2, 2, figsize=(10, 8.2), constrained_layout=True)
    panels = [
        (force, "(a) rupture force (uN)", "viridis", None),
        (disp, "(b) rupture displacement (% of H0)", "magma", None),
        (mode, "(c) fracture mode", ListedColormap(["#bbbbbb", "#1f77b4", "#d62728"]), (-0.5, 2.5)),
        (unif, "(d) release uniformity index 1 - R", "cividis", (0, 1)),
    ]
    for ax, (v, title, cmap, lim) in zip(axes.flat, panels):
        im = ax.imshow(np.ma.masked_invalid(v), origin="lower", aspect="auto", extent=extent, cmap=cmap,
                       vmin=lim[0] if lim else None, vmax=lim[1] if lim else None, interpolation="nearest")
        cb = fig.colorbar(im, ax=ax)
        if v is mode:
            cb.set_ticks([0, 1, 2])
            cb.set_ticklabels(["intact", "single crack", "multiple cracks"])
        for j in range(shape[0]):
            for i in range(shape[1]):
                xc, yc = ext[0] + 2 * dx * i, ext[2] + 2 * dy * j
                if failed[j, i]:
                    ax.add_patch(plt.Rectangle((xc - dx, yc - dy), 2 * dx, 2 * dy, fill=False, hatch="xx",
                                               edgecolor="k", lw=0))
                elif np.isnan(v[j, i]):
                    ax.text(xc, yc, "none", ha="center", va="center", fontsize=7, color="k")
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("kb (N/m)")
        ax.set_ylabel("r_max / r0")
        ticks = [float(k) for k in kbs] if len(kbs) <= 6 else [float(kbs[0]), float(kbs[len(kbs) // 2]), float(kbs[-1])]
        ax.set_xticks([math.log10(t) for t in ticks])
        ax.set_xticklabels(["%.3g" % t for t in ticks])
        yt = [float(r) for r in rms] if len(rms) <= 6 else [float(rms[0]), float(rms[len(rms) // 2]), float(rms[-1])]
        ax.set_yticks(yt)
        ax.set_yticklabels(["%.4g" % t for t in yt])
    note = "" if a.mode == "full" else "  [QUICK resolution, dL = 1.6 um]"
    fig.suptitle("Validation capsule to 70 %% of H0 over a %d x %d grid of kb and r_max%s\n"
                 "blank 'none': no rupture (or no release) in the run; hatched: the run blew up"
                 % (len(kbs), len(rms), note), fontsize=10)
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    for e in ("pdf", "png"):
        fig.savefig("%s.%s" % (a.out, e), dpi=130, metadata={"Creator": "capsim paper stage"} if e == "pdf" else None)
    tb.write_tsv(a.out + ".tsv", ["kb_N_per_m", "r_max", "status", "rupture_force_N", "rupture_displacement",
                                  "fracture_mode", "crack_count", "release_uniformity_index",
                                  "fluid_released_fraction", "wall_seconds"], rows, commented_header=False)
    print("wrote %s.pdf, %s.png, %s.tsv" % (a.out, a.out, a.out))


def main():
    argv = sys.argv[1:]
    rest = []
    if "--" in argv:
        k = argv.index("--")
        argv, rest = argv[:k], argv[k + 1:]
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--points", action="store_true")
    g.add_argument("--run", metavar="NAME")
    g.add_argument("--plot", action="store_true")
    p.add_argument("--n", type=int, default=3)
    p.add_argument("--kb", default="1:20")
    p.add_argument("--rmax", default="1.03:1.3")
    p.add_argument("--rundir")
    p.add_argument("--capsim")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--launch", default="local")
    p.add_argument("--mode", default="full")
    p.add_argument("--out")
    a = p.parse_args(argv)
    if a.points:
        kbs, rms = grid(a.n, span(a.kb, "kb"), span(a.rmax, "rmax"))
        print(" ".join(name_of(k, r) for r in rms for k in kbs))
    elif a.run:
        run_point(a, rest)
    else:
        plot(a)


if __name__ == "__main__":
    main()

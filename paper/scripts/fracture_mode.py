#!/usr/bin/python3
"""Fracture mode of a run: the paper stage's rule (paper/DEVIATIONS.md D13).

The solver does not classify fractures yet. This rule reads only
/connectivity of run.h5 (the state at the last frame):

1. Broken bonds are the rows of /connectivity/capsule_bonds whose
   /connectivity/bond_break_step is >= 0.
2. The shell particles that lost at least one bond are the nodes of a graph
   whose edges are the broken bonds; its connected components are the
   damage clusters (union-find).
3. A cluster is a crack when it holds at least
   N_min = ceil(CRACK_LENGTH_M / dL) particles (dL = the run's lattice
   spacing: 10 at the paper resolution dL = 1.07 um, 7 at the QUICK 1.6 um),
   so the threshold is a fixed crack size, not a fixed particle count.
4. Mode: no broken bond -> "intact"; broken bonds but no crack ->
   "scattered"; one crack -> "single crack"; n >= 2 cracks -> "multiple (n)".

Paper Sec. 3.3: high kb "a single wedge-shaped gash", low kb "break at
various locations at the same time".

Usage: fracture_mode.py RUN_DIR_OR_H5 [...]   (prints one line per run)
"""
import math
import os
import sys

import h5py
import numpy as np

CRACK_LENGTH_M = 10.7e-6   # 10 particles at dL = 1.07 um


def min_cluster(dL):
    return int(math.ceil(CRACK_LENGTH_M / dL - 1e-9))


def _find(parent, i):
    root = i
    while parent[root] != root:
        root = parent[root]
    while parent[i] != root:
        parent[i], i = root, parent[i]
    return root


def fracture_mode(h5path):
    if os.path.isdir(h5path):
        h5path = os.path.join(h5path, "run.h5")
    with h5py.File(h5path, "r") as f:
        bonds = f["/connectivity/capsule_bonds"][:]
        step = f["/connectivity/bond_break_step"][:]
        dL = float(f["/parameters/capsim"].attrs["lattice_spacing_m"])
    broken = bonds[step >= 0]
    nmin = min_cluster(dL)
    parent = {}
    for a, b in broken:
        a, b = int(a), int(b)
        parent.setdefault(a, a)
        parent.setdefault(b, b)
        ra, rb = _find(parent, a), _find(parent, b)
        if ra != rb:
            parent[ra] = rb
    sizes = {}
    for p in parent:
        r = _find(parent, p)
        sizes[r] = sizes.get(r, 0) + 1
    clusters = sorted(sizes.values(), reverse=True)
    cracks = [c for c in clusters if c >= nmin]
    n = len(cracks)
    if len(broken) == 0:
        mode = "intact"
    elif n == 0:
        mode = "scattered"
    elif n == 1:
        mode = "single crack"
    else:
        mode = "multiple (%d)" % n
    return {
        "broken_bonds": int(len(broken)),
        "damaged_particles": int(len(parent)),
        "clusters": len(clusters),
        "largest_cluster": clusters[0] if clusters else 0,
        "crack_sizes": cracks,
        "cracks": n,
        "min_cluster": nmin,
        "mode": mode,
    }


def main(argv):
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__)
        return 0 if argv else 2
    for p in argv:
        m = fracture_mode(p)
        print("%s: %s; %d broken bonds, %d damaged particles in %d clusters, "
              "cracks (>= %d particles): %s"
              % (p, m["mode"], m["broken_bonds"], m["damaged_particles"],
                 m["clusters"], m["min_cluster"], m["crack_sizes"]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

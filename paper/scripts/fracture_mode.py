#!/usr/bin/python3
"""Fracture mode of a run, as the solver classified it (paper/DEVIATIONS.md
D20): summary.json keys `fracture_mode`, `crack_count`, `cracks` and
`fracture_analysis`, written by `capsim run` at its end or by
`capsim analyze RUNDIR` (src/analysis/fracture_analysis.hpp). Nothing is
computed here; this module only reads those keys and words them.

The rule (docs/file-format.md, /analysis): broken bonds that share a
particle form a cluster; replayed in break order, a cluster becomes a crack
when its fracture area (broken bonds x dL^2 / 5) reaches t^2 (t = shell
thickness: 28 bonds at dL = 1.07 um, 13 at the QUICK 1.6 um) while it holds
no crack, and cracks that meet later stay separate. Mode: "intact" (no
crack), "single_crack", "multiple_cracks".

Paper Sec. 3.3: high kb "a single wedge-shaped gash", low kb "break at
various locations at the same time".

Usage: fracture_mode.py RUN_DIR [...]   (prints one line per run)
"""
import os
import sys

import run_folder as rf

MODE_WORDS = {"intact": "intact", "single_crack": "single crack", "multiple_cracks": "multiple cracks"}


def _summary(run_or_dir):
    if hasattr(run_or_dir, "summary"):
        return run_or_dir.summary, run_or_dir.dir
    d = run_or_dir if os.path.isdir(run_or_dir) else os.path.dirname(run_or_dir)
    return rf.read_summary(d), d


def fracture_mode(run_or_dir):
    """The solver's fracture analysis of a run (a run_folder.Run or a run directory)."""
    s, d = _summary(run_or_dir)
    if "fracture_mode" not in s:
        print("error: %s/summary.json has no fracture_mode (written by a capsim without the fracture "
              "analysis); run `capsim analyze %s` or `make -C paper analyze` (about 1 s a run)" % (d, d),
              file=sys.stderr)
        sys.exit(1)
    fa = s["fracture_analysis"]
    sens = {x["min_area_factor"]: x["crack_count"] for x in fa["sensitivity"]}
    return {
        "mode": s["fracture_mode"],
        "mode_words": MODE_WORDS.get(s["fracture_mode"], s["fracture_mode"]),
        "cracks": int(s["crack_count"]),
        "crack_list": s["cracks"],
        "crack_sizes": [int(c["bonds"]) for c in s["cracks"]],
        "broken_bonds": int(fa["broken_bonds"]),
        "broken_bonds_in_cracks": int(fa["broken_bonds_in_cracks"]),
        "regions_final": int(fa["crack_regions_final"]),
        "min_crack_bonds": int(fa["min_crack_bonds"]),
        "min_crack_area_m2": float(fa["min_crack_area_m2"]),
        "sensitivity": sens,
    }


def describe(m):
    """One line: mode, counts, regions at the end, sensitivity."""
    ks = sorted(m["sensitivity"])
    sens = "%s x the minimum area: %s cracks" % (" / ".join("%g" % k for k in ks),
                                                 " / ".join(str(m["sensitivity"][k]) for k in ks))
    return ("%s (%d crack%s of >= %d bonds; %d damaged region%s at the end; at %s)"
            % (m["mode_words"], m["cracks"], "" if m["cracks"] == 1 else "s", m["min_crack_bonds"],
               m["regions_final"], "" if m["regions_final"] == 1 else "s", sens))


def main(argv):
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__)
        return 0 if argv else 2
    for p in argv:
        m = fracture_mode(p)
        print("%s: %s; %d broken bonds, %d in cracks, crack sizes %s"
              % (p, describe(m), m["broken_bonds"], m["broken_bonds_in_cracks"], m["crack_sizes"]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

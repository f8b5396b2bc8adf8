#!/usr/bin/python3
"""The --set of one noise twin of the paper stage (D53, D61): one input that
every scene file of the stage states with the same value, times 1 + 1e-12.
  mass     shell.particle_mass
  epsilon  repulsion.epsilon
  density  fluid.rest_density (a third twin of the filled capsules' noise floor at the
           paper's resolution; the empty shell's runs do not see it)
(D53's second twin, the plate speed, differs between the literal scenes and
the preset's, so one --set cannot perturb both; the repulsion energy can.)

usage: noise_twin.py NAME    prints --set KEY=VALUE
"""
import glob
import os
import re
import sys

import capsim_runs as cr
from convergence_points import NOISE_REL  # the same relative change as the study's noise repeats (D53)

TWINS = {"mass": ("shell", "particle_mass"), "epsilon": ("repulsion", "epsilon"),
         "density": ("fluid", "rest_density")}
HERE = os.path.dirname(os.path.abspath(__file__))


def scene_value(path, section, key):
    """KEY's value in [SECTION] of an INI scene file (None when it does not set it)."""
    current = None
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            m = re.match(r"^\[(.+)\]$", line)
            if m:
                current = m.group(1).strip()
            elif current == section and "=" in line and line.split("=", 1)[0].strip() == key:
                return line.split("=", 1)[1].strip()
    return None


def main():
    if len(sys.argv) != 2 or sys.argv[1] not in TWINS:
        cr.die("usage: noise_twin.py NAME with NAME one of %s (got %s)" % (", ".join(TWINS), sys.argv[1:]))
    section, key = TWINS[sys.argv[1]]
    scenes = os.path.join(os.path.dirname(HERE), "scenes")
    paths = sorted(glob.glob(os.path.join(scenes, "*.ini")) + glob.glob(os.path.join(scenes, "*", "*.ini")))
    found = {p: scene_value(p, section, key) for p in paths}
    values = set(found.values())
    if len(values) != 1 or None in values:
        cr.die("noise twin %s: %s.%s must be set to one value in every scene file of paper/scenes; found %s"
               % (sys.argv[1], section, key, sorted("%s=%s" % (os.path.relpath(p, scenes), v)
                                                    for p, v in found.items())))
    v = float(values.pop())
    print("--set %s.%s=%r" % (section, key, v * (1 + NOISE_REL)))


if __name__ == "__main__":
    main()

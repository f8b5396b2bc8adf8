#!/usr/bin/python3
"""run.xdmf must describe run.h5 exactly: every HDF DataItem names an
existing dataset whose shape matches the declared dimensions, every
hyperslab selects a frame inside it, and the frame times equal the file's.
This is what ParaView's XDMF reader relies on. Usage: xdmf_consistency_test.py CAPSIM"""
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import h5py
import numpy as np


def check(out: Path) -> list:
    errors = []
    root = ET.parse(out / "run.xdmf").getroot()
    with h5py.File(out / "run.h5", "r") as h5:
        frames = root.findall(".//Grid[@GridType='Uniform']")
        times = h5["/particles/capsule/position/time"][:]
        if len(frames) != len(times):
            errors.append(f"{len(frames)} grids in xdmf, {len(times)} frames in h5")
        for f, grid in enumerate(frames):
            t = float(grid.find("Time").get("Value"))
            if f < len(times) and not np.isclose(t, times[f], rtol=1e-8):
                errors.append(f"frame {f}: time {t} vs {times[f]}")
            for slab in grid.iter("DataItem"):
                if slab.get("ItemType") != "HyperSlab":
                    continue
                sel, data = list(slab)
                path = data.text.split(":", 1)[1]
                if path not in h5:
                    errors.append(f"frame {f}: missing dataset {path}")
                    continue
                shape = tuple(int(x) for x in data.get("Dimensions").split())
                if shape != h5[path].shape:
                    errors.append(f"{path}: declared {shape}, file {h5[path].shape}")
                start = [int(x) for x in sel.text.split()][: len(shape)]
                if start[0] != f or start[0] >= h5[path].shape[0]:
                    errors.append(f"{path}: frame {f} selects row {start[0]}")
    return errors


def main():
    capsim = sys.argv[1]
    scene = Path(__file__).resolve().parents[1] / "paper" / "scenes" / "validation.ini"
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run"
        subprocess.run([capsim, "run", str(scene), "-o", str(out), "--quiet", "--set", "lattice.spacing=1.6e-6",
                        "--set", "plates.speed=1", "--set", "run.end_displacement=0.05",
                        "--set", "output.frame_interval=2e-7", "--set", "output.observable_interval=1e-7"],
                       check=True, stderr=subprocess.DEVNULL)
        errors = check(out)
    for e in errors:
        print("xdmf:", e)
    print("xdmf consistency:", "1 passed, 0 failed" if not errors else "0 passed, 1 failed")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())

"""Which frames the render figures show (paper/DEVIATIONS.md D14).

The paper names its stages in words only. The rules, all on frame times and
observables written by capsim (nothing recomputed):

- fracture frame: the first frame at or after summary.json's
  rupture_displacement (capsim's rupture criterion: > 1 % of the fluid
  outside the shell); if the run never ruptured, the last frame, labelled
  "end of run (no rupture)".
- Fig. 6 (a) start: frame 0.
- Fig. 6 (c) peak pressure: the frame before the fracture frame with the
  highest mean fluid pressure (observable mean_fluid_pressure, fluid still
  inside the shell, interpolated at the frame times). When the pressure is
  highest at the fracture (or end) frame itself, as in a run that never
  ruptures, (c) is the highest before it, and says so: (c) and (d) are
  always distinct frames.
- Fig. 6 (b) high deformation: the frame nearest half the displacement of
  the peak-pressure frame, distinct from (a) and (c).
- Fig. 6 (d) fracture: the fracture frame.
- A run with too few frames for four distinct ones shows each frame once,
  its stages named together (never two identical panels).
- Fig. 5: five frames evenly spaced in displacement from 0 to the fracture
  frame, plus the last frame when it comes after the fracture frame.
"""
import numpy as np

import run_folder as rf


def fracture_frame(run):
    rd = run.s("rupture_displacement")
    if rd is None:
        return run.n_frames - 1, False
    return run.frame_at_or_after_disp(rd), True


def fig6_stages(run):
    """[(stage name, frame)] in the paper's order, the frames distinct, and whether the run ruptured.
    A stage with no frame of its own is named together with the one whose frame it shares."""
    d_idx, ruptured = fracture_frame(run)
    p = run.at_frames(rf.MEAN_FLUID_PRESSURE)
    end_name = "fracture" if ruptured else "end of run (no rupture)"
    if d_idx == 0:
        return [("start = peak pressure = " + end_name, 0)], ruptured
    c_idx = int(np.argmax(p[1:d_idx])) + 1 if d_idx >= 2 else d_idx
    still_rising = d_idx >= 2 and p[d_idx] >= p[c_idx]
    c_name = "highest pressure before (d)" if still_rising else "peak pressure"
    disp = run.frame_disp_percent
    order = np.argsort(np.abs(disp - 0.5 * disp[c_idx]), kind="stable")
    b_idx = next((int(i) for i in order if 0 < int(i) < c_idx), None)
    stages = [("start", 0), ("high deformation", b_idx), (c_name, c_idx), (end_name, d_idx)]
    merged = []
    for name, fr in stages:
        if fr is None:
            continue
        if merged and merged[-1][1] == fr:
            merged[-1] = (merged[-1][0] + " = " + name, fr)
        else:
            merged.append((name, fr))
    return merged, ruptured


def pressure_still_rising(stages):
    """Whether fig6_stages found the pressure highest at the fracture/end frame itself."""
    return any(name.startswith("highest pressure before") for name, _ in stages)


def fig5_frames(run, n=5):
    d_idx, ruptured = fracture_frame(run)
    disp = run.frame_disp_percent
    targets = np.linspace(0.0, disp[d_idx], n)
    frames = []
    for t in targets[:-1]:
        i = int(np.argmin(np.abs(disp[: d_idx + 1] - t)))
        if i not in frames:
            frames.append(i)
    if d_idx not in frames:
        frames.append(d_idx)
    last = run.n_frames - 1
    if last != d_idx:
        frames.append(last)
    return frames, d_idx, ruptured

"""Which frames the render figures show (paper/DEVIATIONS.md D14).

The paper names its stages in words only. The rules, all on frame times and
observables written by capsim (nothing recomputed):

- fracture frame: the first frame at or after summary.json's
  rupture_displacement (capsim's rupture criterion: > 1 % of the fluid
  outside the shell); if the run never ruptured, the last frame, labelled
  "end of run (no rupture)".
- Fig. 6 (a) start: frame 0.
- Fig. 6 (c) peak pressure: the frame, up to the fracture frame, with the
  highest mean fluid pressure (observable mean_fluid_pressure, fluid still
  inside the shell, interpolated at the frame times).
- Fig. 6 (b) high deformation: the frame nearest half the displacement of
  the peak-pressure frame (kept distinct from (a) and (c) when possible).
- Fig. 6 (d) fracture: the fracture frame.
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
    d_idx, ruptured = fracture_frame(run)
    p = run.at_frames(rf.MEAN_FLUID_PRESSURE)
    c_idx = int(np.argmax(p[: d_idx + 1]))
    disp = run.frame_disp_percent
    target = 0.5 * disp[c_idx]
    order = np.argsort(np.abs(disp - target))
    b_idx = int(order[0])
    for cand in order:
        if int(cand) not in (0, c_idx):
            b_idx = int(cand)
            break
    return {
        "start": 0,
        "high deformation": b_idx,
        "peak pressure": c_idx,
        "fracture" if ruptured else "end of run (no rupture)": d_idx,
    }, ruptured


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

#!/usr/bin/python3
"""Fig. 5: the validation capsule under increasing load and at fracture,
a sequence of `capsim render` frames (side-on iso view, shell coloured by
its fraction of broken bonds). Frame choice: scripts/stages.py. The force of
each frame is the smoothed F(d) of the claims (capsim_runs.smoothed_force: the
mean plate force over the rows within 1 % of H0 of the frame's displacement,
DEVIATIONS.md D50), never one row's raw force: the start frame has none (its
row holds the start load of D62, not a load of the compression)."""
import os

import numpy as np

import capsim_runs as cr
import plot_style as ps
import render_key as rk
import run_folder as rf
import stages


def frame_forces(run, frames):
    """F(d) at each frame's displacement (N): the claims' smoothed force, over the part of the window
    inside the run at its ends; None at the start frame (displacement 0)."""
    disp = run.frame_disp_percent
    out = []
    for fr in frames:
        d = disp[fr] / 100.0
        if fr == 0 or d <= 0.0:
            out.append(None)
            continue
        f = cr.smoothed_force(run.disp_percent / 100.0, run.force_N, d, require_covered=False)[0]
        out.append(None if np.isnan(f) else float(f))
    return out


def bonds_colour_bar(fig, plt, axs, colours):
    """One colour bar for the panels: the renderer's bonds colours, always 0 to 1 (docs/rendering.md)."""
    from matplotlib.colors import Normalize
    sm = plt.cm.ScalarMappable(norm=Normalize(0.0, 1.0), cmap=rk.colormap(colours))
    fig.colorbar(sm, ax=axs, location="bottom", shrink=0.45, aspect=35, label="fraction of the shell's bonds broken")


def stage_word(fr, d_idx, ruptured):
    if fr == 0:
        return "start"
    if fr == d_idx:
        return "fracture" if ruptured else "end of run (no rupture)"
    return "after fracture (last frame)" if fr > d_idx else "loading"


def figure(a, plt):
    run = rf.Run(a.runs, "validation")
    frames, d_idx, ruptured = stages.fig5_frames(run)
    tmp = os.path.join(os.path.dirname(a.out), "render", "fig5")
    disp = run.frame_disp_percent
    forces = frame_forces(run, frames)
    extent = 1.7 * run.cfg("capsule.outer_diameter")   # one scale for all panels
    cols = 3
    rows = (len(frames) + cols - 1) // cols
    fig = ps.figure(plt, 6.2 * rows + 3.2)
    axs = fig.subplots(rows, cols, squeeze=False).ravel()
    for k, (ax, fr, f) in enumerate(zip(axs, frames, forces)):
        png = cr.render(a.capsim, run, os.path.join(tmp, "frame_%04d.png" % fr), fr,
                        "iso", "bonds", size="700x700",
                        extra=["--elevation", "10", "--extent", "%.4g" % extent])
        scene, colours = rk.split(cr.imread(png))
        ax.imshow(scene)
        ax.set_axis_off()
        ax.set_title("(%s) %s\nframe %d: %.1f %% of %s\n%s"
                     % ("abcdefgh"[k], stage_word(fr, d_idx, ruptured), fr, disp[fr], ps.H0,
                        "before loading" if f is None else "F = " + ps.force(f)))
    for ax in axs[len(frames):]:
        ax.set_visible(False)
    bonds_colour_bar(fig, plt, list(axs[:len(frames)]), colours)
    start = run.force_N[0]
    fig.suptitle("Validation capsule (%s) under increasing load, same scale in all panels;\n"
                 "shell colour = fraction of its bonds broken; F = plate force averaged over \u00b11 %% of %s\n"
                 "around the frame's displacement%s%s"
                 % (ps.kb_rmax(run.kb, run.rmax), ps.H0,
                    "" if start == 0 else " (the start row's %s: the initial-contact load, D62)"
                    % ps.force(start), ps.nl_note(a.mode)))
    return ps.freeze(fig)


def main():
    a = cr.common_args(__doc__).parse_args()
    cr.check_render(a.capsim)
    cr.save(figure(a, ps.mpl()), a.out)


if __name__ == "__main__":
    main()

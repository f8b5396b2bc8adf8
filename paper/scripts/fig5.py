#!/usr/bin/python3
"""Fig. 5: the validation capsule under increasing load and at fracture,
a sequence of `capsim render` frames (side-on iso view, shell coloured by
its fraction of broken bonds). Frame choice: scripts/stages.py."""
import os

import numpy as np

import capsim_runs as cr
import run_folder as rf
import stages


def main():
    a = cr.common_args(__doc__).parse_args()
    cr.check_render(a.capsim)
    plt = cr.mpl()
    run = rf.Run(a.runs, "validation")
    frames, d_idx, ruptured = stages.fig5_frames(run)
    tmp = os.path.join(os.path.dirname(a.out), "render", "fig5")
    disp = run.frame_disp_percent
    force = run.at_frames(rf.PLATE_FORCE)
    n = len(frames)
    extent = 1.7 * run.cfg("capsule.outer_diameter")   # one scale for all panels
    fig, axs = plt.subplots(1, n, figsize=(3.2 * n, 3.9))
    axs = np.atleast_1d(axs)
    for k, (ax, fr) in enumerate(zip(axs, frames)):
        png = cr.render(a.capsim, run, os.path.join(tmp, "frame_%04d.png" % fr), fr,
                        "iso", "bonds", size="700x700",
                        extra=["--elevation", "10", "--extent", "%.4g" % extent])
        ax.imshow(cr.imread(png))
        ax.set_axis_off()
        if fr == d_idx:
            what = "fracture" if ruptured else "end of run (no rupture)"
        elif fr > d_idx:
            what = "after fracture (last frame)"
        else:
            what = "loading"
        ax.set_title("(%s) %s\nframe %d: %.1f %% of H0, F = %.3g mN"
                     % ("abcdefgh"[k], what, fr, disp[fr], 1e3 * force[fr]), fontsize=8.5)
    fig.suptitle("Validation capsule (kb = %g N/m, r_max = %g r0) under increasing load; "
                 "shell colour = fraction of its bonds broken; same scale in all panels%s"
                 % (run.kb, run.rmax, cr.nl_note(a.mode)), fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.9))
    cr.save(fig, a.out)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Fig. 3: initial geometry of the validation run with the two plates,
rendered by `capsim render` (frame 0): (a) iso view, (b) cutaway through
the centre showing the fluid core."""
import os

import capsim_runs as cr
import plot_style as ps
import render_key as rk
import run_folder as rf


# The species of `capsim render --color type`'s legend, in its order (all are shown here).
SPECIES = ("fluid", "shell", "plates")


def figure(a, plt):
    run = rf.Run(a.runs, "validation")
    tmp = os.path.join(os.path.dirname(a.out), "render", "fig3")
    iso = cr.render(a.capsim, run, os.path.join(tmp, "iso.png"), 0, "iso", "type")
    cut = cr.render(a.capsim, run, os.path.join(tmp, "cutaway.png"), 0, "cutaway", "type")
    p = run.s("particles")
    fig = ps.figure(plt, 11.0)
    gs = fig.add_gridspec(2, 2, height_ratios=(1, 0.08))
    for k, (img, t) in enumerate(zip((iso, cut), ("(a) iso view", "(b) cutaway through the centre (plane y = 0)"))):
        ax = fig.add_subplot(gs[0, k])
        scene, colours = rk.split_legend(cr.imread(img), len(SPECIES))
        ax.imshow(scene)
        ax.set_axis_off()
        ax.set_title(t)
    from matplotlib.patches import Patch
    leg_ax = fig.add_subplot(gs[1, :])
    leg_ax.set_axis_off()
    leg_ax.legend([Patch(facecolor=c, edgecolor="0.1") for c in colours], SPECIES, loc="center",
                  ncol=len(SPECIES), frameon=False)
    fig.suptitle("Initial geometry (frame 0): %d fluid, %d shell, %d plate particles;\n"
                 "%s = %s, outer diameter %s%s"
                 % (p["fluid"], p["shell"], p["plate"], ps.DL, ps.qty(1e6 * run.cfg("lattice.spacing"), "um"),
                    ps.qty(1e6 * run.cfg("capsule.outer_diameter"), "um", "%.0f"), ps.nl_note(a.mode)))
    return ps.freeze(fig)


def main():
    a = cr.common_args(__doc__).parse_args()
    cr.check_render(a.capsim)
    cr.save(figure(a, ps.mpl()), a.out)


if __name__ == "__main__":
    main()

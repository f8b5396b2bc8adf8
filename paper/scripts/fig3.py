#!/usr/bin/python3
"""Fig. 3: initial geometry of the validation run with the two plates,
rendered by `capsim render` (frame 0): (a) iso view, (b) cutaway through
the centre showing the fluid core."""
import os

import capsim_runs as cr
import run_folder as rf


def main():
    a = cr.common_args(__doc__).parse_args()
    cr.check_render(a.capsim)
    plt = cr.mpl()
    run = rf.Run(a.runs, "validation")
    tmp = os.path.join(os.path.dirname(a.out), "render", "fig3")
    iso = cr.render(a.capsim, run, os.path.join(tmp, "iso.png"), 0, "iso", "type")
    cut = cr.render(a.capsim, run, os.path.join(tmp, "cutaway.png"), 0, "cutaway", "type")
    p = run.s("particles")
    fig, axs = plt.subplots(1, 2, figsize=(10, 5.3))
    for ax, img, t in zip(axs, (iso, cut),
                          ("(a) iso view", "(b) cutaway through the centre (plane y = 0)")):
        ax.imshow(cr.imread(img))
        ax.set_axis_off()
        ax.set_title(t, fontsize=10)
    fig.suptitle("Initial geometry (frame 0): %d fluid, %d shell, %d plate particles; "
                 "dL = %.3g um, outer diameter %.0f um%s"
                 % (p["fluid"], p["shell"], p["plate"], 1e6 * run.cfg("lattice.spacing"),
                    1e6 * run.cfg("capsule.outer_diameter"), cr.nl_note(a.mode)),
                 fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.9))
    cr.save(fig, a.out)


if __name__ == "__main__":
    main()

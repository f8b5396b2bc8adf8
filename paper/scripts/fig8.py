#!/usr/bin/python3
"""Fig. 8: top views of the nine shells of the parametric grid at the end of
each run (`capsim render --view top`, shell coloured by broken-bond
fraction), 3 x 3: columns kb, rows r_max (the paper's panel order a-i),
each labelled with the solver's fracture mode (summary.json, read by
scripts/fracture_mode.py; DEVIATIONS.md D20)."""
import os

import capsim_runs as cr
import fig5
import fracture_mode as fm
import plot_style as ps
import render_key as rk
import run_folder as rf


def figure(a, plt):
    runs = rf.load_runs(a.runs, cr.GRID_RUNS)
    tmp = os.path.join(os.path.dirname(a.out), "render", "fig8")
    fig = ps.figure(plt, 23.5)
    axs = fig.subplots(3, 3, squeeze=False)
    k = 0
    for i, rmax in enumerate(cr.GRID_RMAX):
        for j, kb in enumerate(cr.GRID_KB):
            run = runs[cr.grid_name(kb, rmax)]
            png = cr.render(a.capsim, run, os.path.join(tmp, run.name + ".png"),
                            "last", "top", "bonds", size="700x700")
            m = fm.fracture_mode(run)
            ax = axs[i, j]
            scene, colours = rk.split(cr.imread(png))
            ax.imshow(scene)
            ax.set_axis_off()
            ax.set_title("(%s) %s = %g N/m, %s = %g %s\n%s (%d)\n%d bonds broken, end at %.0f %%"
                         % ("abcdefghi"[k], ps.KB, kb, ps.RMAX, rmax, ps.R0, m["mode_words"], m["cracks"],
                            run.s("bonds_broken"), 100 * run.s("final_displacement")))
            k += 1
    fig5.bonds_colour_bar(fig, plt, list(axs.ravel()), colours)
    fig.suptitle("Shells at the end of each run, seen from the top (shell colour = fraction of its bonds broken);\n"
                 "fracture mode (cracks); end of the run in %% of %s%s" % (ps.H0, ps.nl_note(a.mode, a.runs)))
    return ps.freeze(fig)


def main():
    a = cr.common_args(__doc__).parse_args()
    cr.check_render(a.capsim)
    cr.save(figure(a, ps.mpl()), a.out)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Fig. 8: top views of the nine shells of the parametric grid at the end of
each run (`capsim render --view top`, shell coloured by broken-bond
fraction), 3 x 3: columns kb, rows r_max (the paper's panel order a-i),
each labelled with the solver's fracture mode (summary.json, read by
scripts/fracture_mode.py; DEVIATIONS.md D20)."""
import os

import capsim_runs as cr
import run_folder as rf
import fracture_mode as fm


def main():
    a = cr.common_args(__doc__).parse_args()
    cr.check_render(a.capsim)
    plt = cr.mpl()
    runs = rf.load_runs(a.runs, cr.GRID_RUNS)
    tmp = os.path.join(os.path.dirname(a.out), "render", "fig8")
    fig, axs = plt.subplots(3, 3, figsize=(11, 12))
    k = 0
    for i, rmax in enumerate(cr.GRID_RMAX):
        for j, kb in enumerate(cr.GRID_KB):
            run = runs[cr.grid_name(kb, rmax)]
            png = cr.render(a.capsim, run, os.path.join(tmp, run.name + ".png"),
                            "last", "top", "bonds", size="700x700")
            m = fm.fracture_mode(run)
            ax = axs[i, j]
            ax.imshow(cr.imread(png))
            ax.set_axis_off()
            ax.set_title("(%s) kb = %g N/m, r_max = %g r0\n%s (%d); %d bonds broken; end at %.0f %% of H0"
                         % ("abcdefghi"[k], kb, rmax, m["mode_words"], m["cracks"], run.s("bonds_broken"),
                            100 * run.s("final_displacement")), fontsize=9)
            k += 1
    fig.suptitle("Shells at the end of each run, seen from the top (shell colour = fraction "
                 "of its bonds broken)%s" % cr.mode_note(a.mode, a.runs), fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    cr.save(fig, a.out)


if __name__ == "__main__":
    main()

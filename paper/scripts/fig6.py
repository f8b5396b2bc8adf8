#!/usr/bin/python3
"""Fig. 6: pressure-coloured cutaways of the validation capsule at the
paper's four stages (start, high deformation, peak pressure, fracture),
rendered by `capsim render` with one shared colour range. Stage rules:
scripts/stages.py (four distinct frames; fewer, named together, only when the
run has fewer frames); colour range: the 1st-99th percentile of the pressure of
the active fluid particles over the frames shown (display only)."""
import os

import numpy as np

import capsim_runs as cr
import plot_style as ps
import render_key as rk
import run_folder as rf
import stages


def colour_range(run, frames):
    vals = []
    for fr in frames:
        p = run.frame_field(fr, "pressure")
        sp = run.frame_field(fr, "species")
        act = run.frame_field(fr, "active")
        vals.append(p[(sp == rf.SPECIES_FLUID) & (act > 0)])
    lo, hi = np.percentile(np.concatenate(vals), [1.0, 99.0])
    return lo, (hi if hi > lo else lo + 1.0)


def figure(a, plt):
    run = rf.Run(a.runs, "validation")
    st, ruptured = stages.fig6_stages(run)
    lo, hi = colour_range(run, [fr for _, fr in st])
    tmp = os.path.join(os.path.dirname(a.out), "render", "fig6")
    disp = run.frame_disp_percent
    pm = run.at_frames(rf.MEAN_FLUID_PRESSURE)
    extent = 1.3 * run.cfg("capsule.outer_diameter")   # one scale for all panels
    rows = (len(st) + 1) // 2
    fig = ps.figure(plt, 5.9 * rows + 3.4)
    axs = fig.subplots(rows, 2, squeeze=False).ravel()
    for k, (ax, (what, fr)) in enumerate(zip(axs, st)):
        png = cr.render(a.capsim, run, os.path.join(tmp, "stage%d_frame_%04d.png" % (k, fr)),
                        fr, "cutaway", "pressure", size="1000x650",
                        extra=["--range", "%.6g:%.6g" % (lo, hi), "--extent", "%.4g" % extent])
        scene, colours = rk.split(cr.imread(png))
        ax.imshow(scene)
        ax.set_axis_off()
        ax.set_title("(%s) %s\nframe %d: %.1f %% of %s\nmean fluid pressure %s"
                     % ("abcd"[k], what, fr, disp[fr], ps.H0, ps.minus(ps.pressure(pm[fr]))))
    for ax in axs[len(st):]:
        ax.set_visible(False)
    from matplotlib.colors import Normalize
    from matplotlib.ticker import MaxNLocator
    factor, unit = ps.pressure_unit(max(abs(lo), abs(hi)))
    sm = plt.cm.ScalarMappable(norm=Normalize(factor * lo, factor * hi), cmap=rk.colormap(colours))
    bar = fig.colorbar(sm, ax=list(axs[:len(st)]), location="bottom", shrink=0.5, aspect=35,
                       label=ps.label("fluid pressure", unit))
    bar.ax.xaxis.set_major_locator(MaxNLocator(6))
    notes = []
    if stages.pressure_still_rising(st):
        notes.append("the mean fluid pressure is highest at (%s) itself, (c) is the highest before it"
                     % "abcd"[len(st) - 1])
    if len(st) < 4:
        notes.append("the run has too few frames for four distinct stages")
    fig.suptitle("Validation capsule, cutaway (plane y = 0) coloured by fluid pressure; one scale for all\n"
                 "panels: %s to %s (1st\u201399th percentile of the frames shown)%s%s"
                 % (ps.minus(ps.pressure(lo)), ps.pressure(hi),
                    "".join(";\n" + n if k == 0 else "; " + n for k, n in enumerate(notes)),
                    ps.nl_note(a.mode)))
    return ps.freeze(fig)


def main():
    a = cr.common_args(__doc__).parse_args()
    cr.check_render(a.capsim)
    cr.save(figure(a, ps.mpl()), a.out)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Fig. 6: pressure-coloured cutaways of the validation capsule at the
paper's four stages (start, high deformation, peak pressure, fracture),
rendered by `capsim render` with one shared colour range. Stage rules:
scripts/stages.py; colour range: the 1st-99th percentile of the pressure of
the active fluid particles over the four frames (display only)."""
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
    st, ruptured = stages.fig6_stages(run)
    frames = list(st.values())
    vals = []
    for fr in frames:
        p = run.frame_field(fr, "pressure")
        sp = run.frame_field(fr, "species")
        act = run.frame_field(fr, "active")
        vals.append(p[(sp == rf.SPECIES_FLUID) & (act > 0)])
    allp = np.concatenate(vals)
    lo, hi = np.percentile(allp, [1.0, 99.0])
    if hi <= lo:
        hi = lo + 1.0
    rng = "%.6g:%.6g" % (lo, hi)
    tmp = os.path.join(os.path.dirname(a.out), "render", "fig6")
    disp = run.frame_disp_percent
    pm = run.at_frames(rf.MEAN_FLUID_PRESSURE)
    extent = 1.3 * run.cfg("capsule.outer_diameter")   # one scale for all panels
    fig, axs = plt.subplots(1, 4, figsize=(16, 3.9))
    for k, (ax, (what, fr)) in enumerate(zip(axs, st.items())):
        png = cr.render(a.capsim, run, os.path.join(tmp, "stage%d_frame_%04d.png" % (k, fr)),
                        fr, "cutaway", "pressure", size="1000x650",
                        extra=["--range", rng, "--extent", "%.4g" % extent])
        ax.imshow(cr.imread(png))
        ax.set_axis_off()
        ax.set_title("(%s) %s\nframe %d, %.1f %% of H0, mean fluid p = %.3g Pa"
                     % ("abcd"[k], what, fr, disp[fr], pm[fr]), fontsize=9)
    same = [w for w, f in st.items() if list(st.values()).count(f) > 1]
    note = ("; stages %s fall on the same frame" % " and ".join(same)) if same else ""
    fig.suptitle("Validation capsule, cutaway (plane y = 0) coloured by fluid pressure; one colour scale "
                 "for all panels: %.3g to %.3g Pa (1st-99th percentile of the four frames)%s%s"
                 % (lo, hi, note, cr.nl_note(a.mode)), fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.9))
    cr.save(fig, a.out)


if __name__ == "__main__":
    main()

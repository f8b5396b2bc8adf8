#!/usr/bin/python3
"""Fig. 7: force-displacement of the 3 x 3 parametric grid, one panel per
kb, one curve per r_max; first broken bond and rupture marked; the paper's
two stated breakage points on the kb = 4.67 N/m panel."""
import numpy as np

import capsim_runs as cr
import run_folder as rf

COLORS = {1.03: "C3", 1.2: "C0", 1.27: "C2"}


def main():
    a = cr.common_args(__doc__).parse_args()
    plt = cr.mpl()
    pv = cr.paper_values(a.ref)
    runs = rf.load_runs(a.runs, cr.GRID_RUNS)
    fig, axs = plt.subplots(1, 3, figsize=(14, 4.3))
    xmax = 0
    for ax, kb, tag in zip(axs, cr.GRID_KB, "abc"):
        for rmax in cr.GRID_RMAX:
            run = runs[cr.grid_name(kb, rmax)]
            c = COLORS[rmax]
            d, f = run.disp_percent, 1e3 * run.force_N
            xmax = max(xmax, d.max())
            ax.plot(d, f, color=c, lw=1.1, label="r_max = %g r0" % rmax)
            fb = run.s("first_break_displacement")
            if fb is not None:
                ax.plot(100 * fb, np.interp(100 * fb, d, f), "o", mfc="none", mec=c, ms=6)
            rd = run.s("rupture_displacement")
            if rd is not None:
                ax.plot(100 * rd, 1e3 * run.s("rupture_force_N"), "X", color=c, ms=8)
        if abs(kb - 4.67) < 1e-9:
            # inset: the same curves on capsim's force scale (the paper's points are far above)
            ins = ax.inset_axes([0.1, 0.13, 0.45, 0.4])
            top = 0
            for rmax in cr.GRID_RMAX:
                run = runs[cr.grid_name(kb, rmax)]
                ins.plot(run.disp_percent, 1e3 * run.force_N, color=COLORS[rmax], lw=0.9)
                top = max(top, 1e3 * run.force_N.max())
            ins.set_ylim(0, 1.05 * top)
            ins.set_xlim(0, xmax + 2)
            ins.tick_params(labelsize=7)
            ins.set_title("capsim's force scale (mN)", fontsize=7)
            for rm, key in ((1.03, "kb4.7_rmax1.03"), (1.2, "kb4.7_rmax1.2")):
                dr = 100 * cr.paper_value(pv, key + "_rupture_displacement")
                fr = 1e3 * cr.paper_value(pv, key + "_rupture_force")
                ax.plot(dr, fr, "*", color=COLORS[rm], mec="k", ms=14,
                        label="paper: r_max %g r0 broke at %g %%, %g mN" % (rm, dr, fr))
        ax.set_title("(%s) kb = %g N/m%s" % (tag, kb, cr.mode_note(a.mode, a.runs) if tag == "a" else ""),
                     fontsize=10)
        ax.set_xlabel("displacement (% of H0)")
        ax.set_ylabel("plate force (mN)")
        ax.set_ylim(bottom=0)
        ax.plot([], [], "o", mfc="none", mec="gray", label="first broken bond")
        ax.plot([], [], "X", color="gray", label="rupture (> 1 % fluid out)")
        ax.legend(fontsize=7.5, loc="upper left")
    for ax in axs:
        ax.set_xlim(0, max(xmax, 56) + 2)
    fig.tight_layout()
    cr.save(fig, a.out)


if __name__ == "__main__":
    main()

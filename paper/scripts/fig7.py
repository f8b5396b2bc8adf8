#!/usr/bin/python3
"""Fig. 7: force-displacement of the 3 x 3 parametric grid, one panel per
kb, one curve per r_max; first broken bond and rupture marked; the paper's
two stated breakage points on the kb = 4.67 N/m panel."""
import numpy as np

import capsim_runs as cr
import plot_style as ps
import run_folder as rf

COLORS = {1.03: "C3", 1.2: "C0", 1.27: "C2"}


def inset(ax, runs, kb, xmax):
    """The kb panel's curves on capsim's force scale (the paper's points are far above)."""
    ins = ax.inset_axes([0.24, 0.4, 0.4, 0.38])
    top = 0
    for rmax in cr.GRID_RMAX:
        run = runs[cr.grid_name(kb, rmax)]
        ins.plot(run.disp_percent, 1e3 * run.force_N, color=COLORS[rmax], lw=0.8)
        top = max(top, 1e3 * run.force_N.max())
    ins.set_ylim(0, 1.05 * top)
    ins.set_xlim(0, xmax + 2)
    ins.set_xticks([0, 50])
    ins.set_yticks([0, float("%.1g" % (0.9 * top))])
    ins.set_title("capsim's scale (mN)")


def figure(a, plt):
    pv = cr.paper_values(a.ref)
    runs = rf.load_runs(a.runs, cr.GRID_RUNS)
    fig = ps.figure(plt, 9.5)
    gs = fig.add_gridspec(2, 3, height_ratios=(1, 0.3))
    axs = [fig.add_subplot(gs[0, k]) for k in range(3)]
    xmax = max(runs[n].disp_percent.max() for n in cr.GRID_RUNS)
    for ax, kb, tag in zip(axs, cr.GRID_KB, "abc"):
        for rmax in cr.GRID_RMAX:
            run = runs[cr.grid_name(kb, rmax)]
            c = COLORS[rmax]
            d, f = run.disp_percent, 1e3 * run.force_N
            ax.plot(d, f, color=c, lw=1.0, label="%s = %g %s" % (ps.RMAX, rmax, ps.R0) if tag == "a" else None)
            fb = run.s("first_break_displacement")
            if fb is not None:
                ax.plot(100 * fb, np.interp(100 * fb, d, f), "o", mfc="none", mec=c, ms=5)
            rd = run.s("rupture_displacement")
            if rd is not None:
                ax.plot(100 * rd, 1e3 * run.s("rupture_force_N"), "X", color=c, ms=6)
        if abs(kb - 4.67) < 1e-9:
            inset(ax, runs, kb, xmax)
            for rm, key in ((1.03, "kb4.7_rmax1.03"), (1.2, "kb4.7_rmax1.2")):
                dr = 100 * cr.paper_value(pv, key + "_rupture_displacement")
                fr = 1e3 * cr.paper_value(pv, key + "_rupture_force")
                ax.plot(dr, fr, "*", color=COLORS[rm], mec="k", ms=11,
                        label="paper: %s %g %s broke at %g %%, %g mN" % (ps.RMAX, rm, ps.R0, dr, fr))
        ax.set_title("(%s) %s = %g N/m" % (tag, ps.KB, kb))
        ax.set_xlabel(ps.DISPLACEMENT)
        ax.set_ylabel(ps.label("plate force", "mN"))
        ax.set_ylim(bottom=0)
        ax.set_xlim(0, max(xmax, 56) + 2)
    axs[0].plot([], [], "o", mfc="none", mec="gray", label="first broken bond")
    axs[0].plot([], [], "X", color="gray", label="rupture (> 1 % fluid out)")
    handles, labels = [], []
    for ax in axs:
        h, lab = ax.get_legend_handles_labels()
        handles += h
        labels += lab
    leg_ax = fig.add_subplot(gs[1, :])
    leg_ax.set_axis_off()
    note = ps.mode_note(a.mode, a.runs).strip()
    leg_ax.legend(handles, labels, loc="center", ncol=2, frameon=False, title=note or None)
    return ps.freeze(fig)


def main():
    a = cr.common_args(__doc__).parse_args()
    cr.save(figure(a, ps.mpl()), a.out)


if __name__ == "__main__":
    main()

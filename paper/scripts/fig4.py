#!/usr/bin/python3
"""Fig. 4: force-displacement of the filled capsule (validation run) and of
the empty shell, with the paper's stated breakage point; displacement in %
of the initial height H0. Reads run.h5 observables and summary.json only."""
import numpy as np

import capsim_runs as cr
import plot_style as ps
import run_folder as rf


def which(run):
    return "filled" if run.filled else "empty"


def mark_events(ax, run, color, scale=1e3):
    fb = run.s("first_break_displacement")
    if fb is not None:
        f = np.interp(100 * fb, run.disp_percent, run.force_N) * scale
        ax.plot(100 * fb, f, "o", mfc="none", mec=color, ms=6, label="first broken bond (%s)" % which(run))
    rd = run.s("rupture_displacement")
    if rd is not None:
        ax.plot(100 * rd, run.s("rupture_force_N") * scale, "X", color=color, ms=7,
                label="rupture, %s (%s)" % (run.s("rupture_criterion"), which(run)))


def curve_label(run):
    return "capsim, %s: %s" % ("filled capsule" if run.filled else "empty shell", ps.kb_rmax(run.kb, run.rmax))


def figure(a, plt):
    pv = cr.paper_values(a.ref)
    runs = rf.load_runs(a.runs, ["validation", "empty-shell"])
    val, emp = runs["validation"], runs["empty-shell"]
    fig = ps.figure(plt, 10.5)
    gs = fig.add_gridspec(2, 3, height_ratios=(1, 0.34))
    ax, zx, bx = (fig.add_subplot(gs[0, k]) for k in range(3))
    for axx in (ax, zx):
        for run, c in ((val, "C0"), (emp, "C1")):
            axx.plot(run.disp_percent, 1e3 * run.force_N, color=c, lw=1.1, label=curve_label(run))
            mark_events(axx, run, c)
    d_ref = 100 * cr.paper_value(pv, "kb4.7_rmax1.2_rupture_displacement")
    f_ref = 1e3 * cr.paper_value(pv, "kb4.7_rmax1.2_rupture_force")
    ax.plot(d_ref, f_ref, "*", color="k", ms=11,
            label="paper Sec. 3.3: breakage at %g %%, %g mN" % (d_ref, f_ref))
    xlabel = ps.DISPLACEMENT
    for axx in (ax, zx, bx):
        axx.set_xlabel(xlabel)
        axx.set_ylabel(ps.label("plate force", "mN"))
    ax.set_xlim(0, max(val.disp_percent.max(), emp.disp_percent.max(), d_ref) + 3)
    ax.set_ylim(bottom=0)
    ax.set_title("(a) with the paper's value")
    zx.set_xlim(ax.get_xlim())
    zx.set_ylim(0, 1.05e3 * max(val.force_N.max(), emp.force_N.max()))
    zx.set_title("(b) force axis fitted to capsim")

    # (c) log-log: elastic-region exponent, guide slopes 1 and 3/2
    for run, c in ((val, "C0"), (emp, "C1")):
        d, f = run.disp_percent, run.force_N
        ok = (d > 0.3) & (f > 0)
        bx.loglog(d[ok], 1e3 * f[ok], color=c, lw=1.0)
    d0 = 5.0
    f0 = 1e3 * np.interp(d0, val.disp_percent, val.force_N)
    xs = np.array([1.0, 30.0])
    if f0 > 0:
        bx.loglog(xs, f0 * (xs / d0) ** 1.5, "k--", lw=0.9, label="guide: slope 3/2 (Hertz, paper Sec. 3.1)")
        bx.loglog(xs, f0 * (xs / d0) ** 1.0, "k:", lw=0.9, label="guide: slope 1")
    paper_ref = cr.paper_value(pv, "elastic_region_exponent")
    bx.set_xlim(0.5, 100)
    bx.set_title("(c) log-log, guides at %g %%" % d0)

    handles, labels = [], []
    for axx in (ax, bx):
        h, lab = axx.get_legend_handles_labels()
        handles += h
        labels += lab
    leg_ax = fig.add_subplot(gs[1, :])
    leg_ax.set_axis_off()
    leg_ax.legend(handles, labels, loc="center", ncol=2, frameon=False,
                  title="paper: $F \\propto \\delta^{%g}$ in the elastic region%s" % (paper_ref, ps.mode_note(a.mode, a.runs)))
    return ps.freeze(fig)


def main():
    a = cr.common_args(__doc__).parse_args()
    cr.save(figure(a, ps.mpl()), a.out)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Fig. 4: force-displacement of the filled capsule (validation run) and of
the empty shell, with the paper's stated breakage point; displacement in %
of the initial height H0. Reads run.h5 observables and summary.json only."""
import numpy as np

import capsim_runs as cr
import run_folder as rf


def mark_events(ax, run, color, scale=1e3):
    fb = run.s("first_break_displacement")
    if fb is not None:
        f = np.interp(100 * fb, run.disp_percent, run.force_N) * scale
        ax.plot(100 * fb, f, "o", mfc="none", mec=color, ms=7,
                label="first broken bond (%s)" % ("filled" if run.filled else "empty"))
    rd = run.s("rupture_displacement")
    if rd is not None:
        ax.plot(100 * rd, run.s("rupture_force_N") * scale, "X", color=color, ms=8,
                label="rupture, %s (%s)" % (run.s("rupture_criterion"),
                                            "filled" if run.filled else "empty"))


def main():
    a = cr.common_args(__doc__).parse_args()
    plt = cr.mpl()
    pv = cr.paper_values(a.ref)
    runs = rf.load_runs(a.runs, ["validation", "empty-shell"])
    val, emp = runs["validation"], runs["empty-shell"]

    fig, (ax, zx, bx) = plt.subplots(1, 3, figsize=(16, 4.5))
    for axx in (ax, zx):
        for run, c in ((val, "C0"), (emp, "C1")):
            axx.plot(run.disp_percent, 1e3 * run.force_N, color=c, lw=1.2,
                     label="capsim: " + run.label())
            mark_events(axx, run, c)
    d_ref = 100 * cr.paper_value(pv, "kb4.7_rmax1.2_rupture_displacement")
    f_ref = 1e3 * cr.paper_value(pv, "kb4.7_rmax1.2_rupture_force")
    ax.plot(d_ref, f_ref, "*", color="k", ms=13,
            label="paper Sec. 3.3: breakage at %g %%, %g mN" % (d_ref, f_ref))
    ax.set_xlabel("displacement (%% of initial height H0 = %.0f um)" % (val.H0 * 1e6))
    ax.set_ylabel("plate force (mN)")
    ax.set_xlim(0, max(val.disp_percent.max(), emp.disp_percent.max(), d_ref) + 3)
    ax.set_ylim(bottom=0)
    ax.set_title("(a) force-displacement, with the paper's value" + cr.mode_note(a.mode, a.runs), fontsize=9)
    ax.legend(fontsize=7, loc="center left")
    zx.set_xlabel(ax.get_xlabel())
    zx.set_ylabel("plate force (mN)")
    zx.set_xlim(ax.get_xlim())
    zx.set_ylim(0, 1.05e3 * max(val.force_N.max(), emp.force_N.max()))
    zx.set_title("(b) the same, force axis fitted to capsim's curves", fontsize=9)

    # (b) log-log: elastic-region exponent, guide slopes 1 and 3/2
    for run, c in ((val, "C0"), (emp, "C1")):
        d, f = run.disp_percent, run.force_N
        ok = (d > 0.3) & (f > 0)
        bx.loglog(d[ok], 1e3 * f[ok], color=c, lw=1.0, label=run.label())
    d0 = 5.0
    f0 = 1e3 * np.interp(d0, val.disp_percent, val.force_N)
    xs = np.array([1.0, 30.0])
    if f0 > 0:
        bx.loglog(xs, f0 * (xs / d0) ** 1.5, "k--", lw=0.9, label="slope 3/2 (Hertz, paper Sec. 3.1)")
        bx.loglog(xs, f0 * (xs / d0) ** 1.0, "k:", lw=0.9, label="slope 1 (guide)")
    paper_ref = cr.paper_value(pv, "elastic_region_exponent")
    bx.set_xlabel("displacement (% of H0)")
    bx.set_ylabel("plate force (mN)")
    bx.set_xlim(0.5, 100)
    bx.set_title("(c) log-log; guides through the filled curve at %g %% (paper: F ~ delta^%g)"
                 % (d0, paper_ref), fontsize=9)
    bx.legend(fontsize=7.5, loc="lower right")
    fig.tight_layout()
    cr.save(fig, a.out)


if __name__ == "__main__":
    main()

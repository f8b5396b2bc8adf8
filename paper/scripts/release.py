#!/usr/bin/python3
"""Release figure: how the liquid leaves the nine capsules of the
parametric grid. (a) fraction of the fluid outside the shell against
displacement; (b) the release uniformity index 1 - R of the fluid released
so far against displacement (observable release_resultant_length; runs
written before it existed show only their final value); (c) the final
uniformity index per run; bottom row: where the released fluid left the
shell (exit directions, equal-area bins in cos(theta) x azimuth) for each
run that released fluid. All values are the solver's (summary.json,
/observables; DEVIATIONS.md D21-D23); nothing is computed here."""

import numpy as np

import capsim_runs as cr
import plot_style as ps
import run_folder as rf

COLORS = {1.56: "tab:blue", 4.67: "tab:green", 14.0: "tab:red"}
STYLES = {1.03: "-", 1.2: "--", 1.27: ":"}
UNIFORMITY = "1 \u2212 R"


def uniformity_series(run):
    if "release_resultant_length" not in run.obs:
        return None
    return 1.0 - run.series("release_resultant_length")


def histogram(run):
    ra = run.s("release_analysis")
    if not ra or run.s("release_uniformity_index") is None:  # nothing, or <= 1 % out (D21)
        return None
    return np.array(ra["histogram"]["counts"], dtype=float)


def release_lines(ax_f, ax_u, runs):
    for name in cr.GRID_RUNS:
        r = runs[name]
        kw = dict(color=COLORS[r.kb], ls=STYLES[r.rmax], lw=1.1)
        ax_f.plot(r.disp_percent, 100 * r.series("fluid_released_fraction"),
                  label="%s %g, %s %g" % (ps.KB, r.kb, ps.RMAX, r.rmax), **kw)
        u = uniformity_series(r)
        if u is not None:
            ax_u.plot(r.disp_percent, u, **kw)
        elif r.s("release_uniformity_index") is not None:
            ax_u.plot([100 * r.s("final_displacement")], [r.s("release_uniformity_index")], "o",
                      color=COLORS[r.kb], ms=4)
    ax_f.set_xlabel(ps.DISPLACEMENT)
    ax_f.set_ylabel(ps.label("fluid outside the shell", "%"))
    ax_f.set_title("(a) released fraction")
    ax_u.set_xlabel(ps.DISPLACEMENT)
    ax_u.set_ylabel(UNIFORMITY)
    ax_u.set_ylim(-0.02, 1.02)
    ax_u.set_xlim(ax_f.get_xlim())
    ax_u.axhline(cr.ONE_SIDED_BELOW, color="0.5", lw=0.8, ls="--")
    ax_u.set_title("(b) uniformity, fluid out so far")


def final_bars(ax_b, runs):
    names = cr.GRID_RUNS
    vals = [runs[n].s("release_uniformity_index") for n in names]
    x = np.arange(len(names))
    ax_b.bar(x, [v if v is not None else 0 for v in vals], color=[COLORS[runs[n].kb] for n in names], width=0.6)
    for k, (n, v) in enumerate(zip(names, vals)):
        ax_b.text(k, (v or 0) + 0.03, "\u2013" if v is None else "%.2f\n(%d)" % (v, runs[n].s("release_exits")),
                  ha="center", va="bottom")
    ax_b.axhline(cr.ONE_SIDED_BELOW, color="0.5", lw=0.8, ls="--")
    ax_b.set_xticks(x)
    ax_b.set_xticklabels(["%g\n%g" % (runs[n].kb, runs[n].rmax) for n in names])
    ax_b.set_xlabel("%s (N/m) above %s (%s); \u2013: none released" % (ps.KB, ps.RMAX, ps.R0))
    ax_b.set_ylabel(UNIFORMITY)
    ax_b.set_ylim(0, 1.3)
    ax_b.set_yticks([0, 0.5, 1])
    ax_b.set_title("(c) final uniformity of each run (number of exits)")


def figure(a, plt):
    runs = rf.load_runs(a.runs, cr.GRID_RUNS)
    for r in runs.values():
        if "release_uniformity_index" not in r.summary:
            cr.die("%s/summary.json has no release analysis; run `make -C paper%s analyze`"
                   % (r.dir, " QUICK=1" if a.mode == "quick" else ""))
    released = [r for r in (runs[n] for n in cr.GRID_RUNS) if histogram(r) is not None]
    cols = 3
    hist_rows = max(1, (len(released) + cols - 1) // cols)
    fig = ps.figure(plt, 6.0 + 1.6 + 4.6 + 5.0 * hist_rows + 1.4)
    upper, lower = fig.subfigures(2, 1, height_ratios=(6.0 + 1.6 + 4.6, 5.0 * hist_rows))
    gs = upper.add_gridspec(3, 2, height_ratios=(6.0, 1.6, 4.6))
    ax_f, ax_u = upper.add_subplot(gs[0, 0]), upper.add_subplot(gs[0, 1])
    release_lines(ax_f, ax_u, runs)
    leg_ax = upper.add_subplot(gs[1, :])
    leg_ax.set_axis_off()
    h, lab = ax_f.get_legend_handles_labels()
    leg_ax.legend(h, lab, loc="center", ncol=3, frameon=False)
    final_bars(upper.add_subplot(gs[2, :]), runs)
    top = max([(histogram(r) / histogram(r).sum()).max() for r in released] or [1.0])
    im = None
    hist_axes = []
    hist_gs = lower.add_gridspec(hist_rows, cols)
    for k, r in enumerate(released):
        ax = lower.add_subplot(hist_gs[k // cols, k % cols])
        hist_axes.append(ax)
        h = histogram(r)
        im = ax.imshow(h / h.sum(), origin="lower", aspect="auto", cmap="viridis",
                       extent=(-180, 180, -1, 1), vmin=0, vmax=top)
        ax.set_xticks([-120, 0, 120])
        ax.set_yticks([-0.5, 0, 0.5])
        ax.set_xlabel(ps.label("exit azimuth", "deg"))
        if k % cols == 0:
            ax.set_ylabel("cos(polar angle)")
        ax.set_title("(%s) %s %g, %s %g\n%s = %.2f, %d exits\nentropy index %.2f"
                     % ("defghijkl"[k], ps.KB, r.kb, ps.RMAX, r.rmax, UNIFORMITY, r.s("release_uniformity_index"),
                        r.s("release_exits"), r.s("release_direction_entropy")))
    if im is not None:
        lower.colorbar(im, ax=hist_axes, fraction=0.04, label="fraction of the run's exits")
    else:
        ax = lower.add_subplot(hist_gs[0, :])
        ax.set_axis_off()
        ax.text(0.5, 0.5, "no grid run released fluid", ha="center", va="center")
    panels = "(d)" if len(released) == 1 else "(d)\u2013(%s)" % "defghijkl"[len(released) - 1]
    where = ("%s: where the released fluid left the shell (polar angle from +z)" % panels
             if released else "no run released fluid")
    fig.suptitle("Liquid release of the parametric grid (dashed line: a uniform hemisphere, %s = 0.5);\n%s%s"
                 % (UNIFORMITY, where, ps.nl_note(a.mode, a.runs)))
    return ps.freeze(fig)


def main():
    a = cr.common_args(__doc__).parse_args()
    cr.save(figure(a, ps.mpl()), a.out)


if __name__ == "__main__":
    main()

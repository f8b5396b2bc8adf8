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
import run_folder as rf

COLORS = {1.56: "tab:blue", 4.67: "tab:green", 14.0: "tab:red"}
STYLES = {1.03: "-", 1.2: "--", 1.27: ":"}


def uniformity_series(run):
    if "release_resultant_length" not in run.obs:
        return None
    return 1.0 - run.series("release_resultant_length")


def histogram(run):
    ra = run.s("release_analysis")
    if not ra or run.s("release_uniformity_index") is None:  # nothing, or <= 1 % out (D21)
        return None
    return np.array(ra["histogram"]["counts"], dtype=float)


def main():
    a = cr.common_args(__doc__).parse_args()
    plt = cr.mpl()
    runs = rf.load_runs(a.runs, cr.GRID_RUNS)
    for r in runs.values():
        if "release_uniformity_index" not in r.summary:
            cr.die("%s/summary.json has no release analysis; run `make -C paper%s analyze`"
                   % (r.dir, " QUICK=1" if a.mode == "quick" else ""))
    released = [r for r in (runs[n] for n in cr.GRID_RUNS) if histogram(r) is not None]
    ncol = max(3, len(released))
    fig = plt.figure(figsize=(3.6 * ncol, 8.2))
    gs = fig.add_gridspec(2, ncol, height_ratios=(1.15, 1))
    ax_f, ax_u, ax_b = (fig.add_subplot(gs[0, k]) for k in range(3))
    for name in cr.GRID_RUNS:
        r = runs[name]
        lab = "kb %g, r_max %g" % (r.kb, r.rmax)
        kw = dict(color=COLORS[r.kb], ls=STYLES[r.rmax], lw=1.3)
        ax_f.plot(r.disp_percent, 100 * r.series("fluid_released_fraction"), label=lab, **kw)
        u = uniformity_series(r)
        if u is not None:
            ax_u.plot(r.disp_percent, u, **kw)
        elif r.s("release_uniformity_index") is not None:
            ax_u.plot([100 * r.s("final_displacement")], [r.s("release_uniformity_index")], "o",
                      color=COLORS[r.kb], ms=5)
    ax_f.set_xlabel("displacement (% of H0)")
    ax_f.set_ylabel("fluid outside the shell (%)")
    ax_f.set_title("(a) released fraction")
    ax_f.legend(fontsize=7, ncol=1)
    ax_u.set_xlabel("displacement (% of H0)")
    ax_u.set_ylabel("uniformity index 1 - R")
    ax_u.set_ylim(-0.02, 1.02)
    ax_u.set_xlim(ax_f.get_xlim())
    ax_u.axhline(cr.ONE_SIDED_BELOW, color="0.5", lw=0.8, ls="--")
    ax_u.set_title("(b) uniformity, fluid out so far")
    names = cr.GRID_RUNS
    vals = [runs[n].s("release_uniformity_index") for n in names]
    x = np.arange(len(names))
    ax_b.bar(x, [v if v is not None else 0 for v in vals], color=[COLORS[runs[n].kb] for n in names])
    for k, (n, v) in enumerate(zip(names, vals)):
        ax_b.text(k, (v or 0) + 0.02, "-" if v is None else "%.2f\n(%d)" % (v, runs[n].s("release_exits")),
                  ha="center", fontsize=6.5)
    ax_b.axhline(cr.ONE_SIDED_BELOW, color="0.5", lw=0.8, ls="--")
    ax_b.set_xticks(x)
    ax_b.set_xticklabels(["%g / %g" % (runs[n].kb, runs[n].rmax) for n in names], fontsize=7, rotation=60)
    ax_b.set_xlabel("kb (N/m) / r_max (r0); -: none released")
    ax_b.set_ylim(0, 1.15)
    ax_b.set_title("(c) final uniformity (exits)")
    for k, r in enumerate(released):
        ax = fig.add_subplot(gs[1, k])
        h = histogram(r)
        im = ax.imshow(h / h.sum(), origin="lower", aspect="auto", cmap="viridis",
                       extent=(-180, 180, -1, 1), vmin=0)
        ax.set_xlabel("azimuth (deg)")
        ax.set_ylabel("cos(polar angle from +z)")
        ax.set_title("kb %g, r_max %g: 1 - R = %.2f\n%d exits, entropy index %.2f"
                     % (r.kb, r.rmax, r.s("release_uniformity_index"), r.s("release_exits"),
                        r.s("release_direction_entropy")), fontsize=8)
        fig.colorbar(im, ax=ax, fraction=0.046, label="fraction of exits")
    if not released:
        ax = fig.add_subplot(gs[1, :])
        ax.set_axis_off()
        ax.text(0.5, 0.5, "no grid run released fluid", ha="center", va="center")
    fig.suptitle("Liquid release of the parametric grid (dashed line: a uniform hemisphere, 1 - R = 0.5)%s"
                 % cr.nl_note(a.mode, a.runs), fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    cr.save(fig, a.out)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Table 2: per run, peak force, displacement at the peak, first broken
bond, rupture, bonds broken, fluid released, the solver's fracture mode and
release uniformity (summary.json; DEVIATIONS.md D20-D23), beside the values
and modes the paper states (reference_data/paper_values.tsv; Sec. 3.3, 4).
Writes OUT.md, OUT.tsv."""
import capsim_runs as cr
import fracture_mode as fm
import run_folder as rf
import tables as tb

# The paper's statements per run: (rupture displacement key, force key, mode text)
PAPER = {
    "validation": ("kb4.7_rmax1.2", "not stated"),
    "grid-kb4.67-rmax1.03": ("kb4.7_rmax1.03", "not stated"),
    "grid-kb4.67-rmax1.2": ("kb4.7_rmax1.2", "not stated"),
}
MODE_TEXT = {1.56: "several places at once (Sec. 3.3)", 14.0: "single wedge-shaped gash (Sec. 3.3)"}
# The solver's mode that matches the paper's words (D23).
EXPECTED_MODE = {1.56: "multiple_cracks", 14.0: "single_crack"}
RELEASE_TEXT = {1.56: "from multiple points around (Sec. 4)", 14.0: "concentrated at one side (Sec. 4)"}


def mode_vs_paper(run, m):
    exp = EXPECTED_MODE.get(run.kb) if run.name.startswith("grid") else None
    if exp is None:
        return "-"
    if m["mode"] == exp:
        return "agrees"
    if m["mode"] == "intact":
        return "differs: no crack by %.0f %%" % (100 * run.s("final_displacement"))
    return "differs"


def release_cell(run):
    if not run.filled:
        return "(no fluid)"
    u, n = run.s("release_uniformity_index"), run.s("release_exits")
    if u is None:
        return "undefined: %d exits, <= 1 %% out" % n if n else "none released"
    return "%.2f (%s; %d exits)" % (u, "one-sided" if u < cr.ONE_SIDED_BELOW else "spread", n)


def main():
    a = cr.common_args(__doc__).parse_args()
    cr.ensure_outdir(a.out)
    pv = cr.paper_values(a.ref)
    runs = rf.load_runs(a.runs, cr.ALL_RUNS)
    cols = ["run", "kb (N/m)", "r_max (r0)", "peak force", "displacement at peak",
            "first break", "rupture", "force at rupture", "bonds broken", "fluid released",
            "fracture mode (capsim)", "paper: fracture", "mode vs paper", "release uniformity (capsim)",
            "paper: release", "paper: broke at", "paper: force"]
    table = []
    tsv = []
    for name in cr.ALL_RUNS:
        r = runs[name]
        m = fm.fracture_mode(r)
        key = PAPER.get(name, (None,))[0]
        p_d = p_f = None
        if key:
            p_d = cr.paper_value(pv, key + "_rupture_displacement")
            p_f = cr.paper_value(pv, key + "_rupture_force")
        grid = name.startswith("grid")
        p_mode = MODE_TEXT.get(r.kb, "not stated") if grid else "not stated"
        p_release = RELEASE_TEXT.get(r.kb, "not stated") if grid else "not stated"
        bb, bt = r.s("bonds_broken"), r.s("bonds_total")
        rd = r.s("rupture_displacement")
        vs = mode_vs_paper(r, m)
        table.append([
            name, "%g" % r.kb, "%g" % r.rmax + ("" if r.filled else " (no fluid)"),
            cr.mN(r.s("peak_force_N")), cr.pct(r.s("displacement_at_peak")),
            cr.pct(r.s("first_break_displacement")),
            cr.pct(rd) if rd is not None else "none by %.0f %%" % (100 * r.s("final_displacement")),
            cr.mN(r.s("rupture_force_N")),
            "%d (%.2f %%)" % (bb, 100.0 * bb / bt),
            cr.pct(r.s("fluid_released_fraction"), 2) if r.filled else "(no fluid)",
            fm.describe(m), p_mode, vs, release_cell(r), p_release, cr.pct(p_d, 0), cr.mN(p_f)])
        sens = m["sensitivity"]
        tsv.append([name, r.kb, r.rmax, r.filled, r.s("peak_force_N"), r.s("displacement_at_peak"),
                    r.s("first_break_displacement"), rd, r.s("rupture_force_N"), bb, bt,
                    r.s("fluid_released_fraction"), m["mode"], m["cracks"],
                    ",".join(map(str, m["crack_sizes"])), m["min_crack_bonds"], m["regions_final"],
                    sens.get(0.5), sens.get(2.0), vs, r.s("release_uniformity_index"), r.s("release_exits"),
                    r.s("release_rate_per_displacement"), p_d, p_f, p_mode, p_release])
    tb.write_text(a.out + ".md", tb.markdown_table(cols, table) + [
        "", "Displacements in % of H0 = 31 um. Rupture: capsim's criterion (summary.json "
        "`rupture_criterion`: > 1 % of the fluid outside the shell; empty shell: > 1 % of "
        "the bonds broken). Peak force: the maximum plate force of the whole run. "
        "Fracture mode: the solver's `fracture_mode` from each run's summary.json (D20): broken "
        "bonds sharing a particle form clusters, replayed in the order they broke; a cluster "
        "becomes a crack when its fracture area reaches t^2 (t = shell thickness; MINB bonds at "
        "this resolution), and cracks that open apart stay separate cracks when they meet later, "
        "so the count is the number of places where the shell started to fail; the damaged "
        "regions at the end and the crack counts at 0.5 and 2 x the minimum area are given beside "
        "it. Mode vs paper (D23): the paper's \"single wedge-shaped gash\" (kb = 14 N/m) is "
        "`single_crack`, its \"break at various locations at the same time\" (kb = 1.56 N/m) is "
        "`multiple_cracks`; kb = 4.67 N/m has no stated mode. Release uniformity: 1 - |mean exit "
        "direction| of the released fluid (D21), 0 = all from one point, 0.5 = uniform over a "
        "hemisphere, 1 = balanced all round; below 0.5 reads \"one-sided\" (D23). The paper states "
        "values only for kb = 4.7 N/m (Sec. 3.3: \"broke when the displacement reached 45 % for "
        "r_max = 1.03 r0 and 54 % for r_max = 1.2 r0 ... (0.54 versus 1.46 mN)\")."
        .replace("MINB", str(fm.fracture_mode(runs["validation"])["min_crack_bonds"]))])
    hdr = ["run", "kb_N_per_m", "rmax_ratio", "filled", "peak_force_N", "displacement_at_peak",
           "first_break_displacement", "rupture_displacement", "rupture_force_N", "bonds_broken",
           "bonds_total", "fluid_released_fraction", "fracture_mode", "crack_count", "crack_bonds",
           "crack_min_bonds", "crack_regions_final", "crack_count_at_0.5x", "crack_count_at_2x",
           "mode_vs_paper", "release_uniformity_index", "release_exits", "release_rate_per_displacement",
           "paper_rupture_displacement", "paper_force_N", "paper_fracture", "paper_release"]
    tb.write_tsv(a.out + ".tsv", hdr, tsv)
    print("wrote %s.md, %s.tsv" % (a.out, a.out))


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Table 2: per run, peak force, displacement at the peak, first broken
bond, rupture, bonds broken, fluid released and fracture mode (from
summary.json and scripts/fracture_mode.py), beside the values the paper
states (reference_data/paper_values.tsv; Sec. 3.3). Writes OUT.md, OUT.tsv."""
import capsim_runs as cr
import fracture_mode as fm

# The paper's statements per run: (rupture displacement key, force key, mode text)
PAPER = {
    "validation": ("kb4.7_rmax1.2", "not stated"),
    "grid-kb4.67-rmax1.03": ("kb4.7_rmax1.03", "not stated"),
    "grid-kb4.67-rmax1.2": ("kb4.7_rmax1.2", "not stated"),
}
MODE_TEXT = {1.56: "several places at once (Sec. 3.3)", 14.0: "single wedge-shaped gash (Sec. 3.3)"}


def main():
    a = cr.common_args(__doc__).parse_args()
    cr.ensure_outdir(a.out)
    pv = cr.paper_values(a.ref)
    runs = cr.load_runs(a.runs, cr.ALL_RUNS)
    cols = ["run", "kb (N/m)", "r_max (r0)", "peak force", "displacement at peak",
            "first break", "rupture", "force at rupture", "bonds broken", "fluid released",
            "fracture mode", "paper: broke at", "paper: force", "paper: fracture"]
    table = []
    tsv = []
    for name in cr.ALL_RUNS:
        r = runs[name]
        m = fm.fracture_mode(r.h5path)
        key = PAPER.get(name, (None,))[0]
        p_d = p_f = None
        if key:
            p_d = cr.paper_value(pv, key + "_rupture_displacement")
            p_f = cr.paper_value(pv, key + "_rupture_force")
        p_mode = MODE_TEXT.get(r.kb, "not stated") if name.startswith("grid") else "not stated"
        bb, bt = r.s("bonds_broken"), r.s("bonds_total")
        rd = r.s("rupture_displacement")
        table.append([
            name, "%g" % r.kb, "%g" % r.rmax + ("" if r.filled else " (no fluid)"),
            cr.mN(r.s("peak_force_N")), cr.pct(r.s("displacement_at_peak")),
            cr.pct(r.s("first_break_displacement")),
            cr.pct(rd) if rd is not None else "none by %.0f %%" % (100 * r.s("final_displacement")),
            cr.mN(r.s("rupture_force_N")),
            "%d (%.2f %%)" % (bb, 100.0 * bb / bt),
            cr.pct(r.s("fluid_released_fraction"), 2) if r.filled else "(no fluid)",
            "%s; largest damage cluster %d particles (crack: >= %d)" % (m["mode"], m["largest_cluster"], m["min_cluster"]),
            cr.pct(p_d, 0), cr.mN(p_f), p_mode])
        tsv.append([name, r.kb, r.rmax, r.filled, r.s("peak_force_N"), r.s("displacement_at_peak"),
                    r.s("first_break_displacement"), rd, r.s("rupture_force_N"), bb, bt,
                    r.s("fluid_released_fraction"), m["mode"], m["cracks"],
                    ",".join(map(str, m["crack_sizes"])), m["min_cluster"], p_d, p_f, p_mode])
    with open(a.out + ".md", "w") as f:
        f.write("| " + " | ".join(cols) + " |\n|" + "---|" * len(cols) + "\n")
        for row in table:
            f.write("| " + " | ".join(map(cr.cell, row)) + " |\n")
        f.write("\nDisplacements in % of H0 = 31 um. Rupture: capsim's criterion (summary.json "
                "`rupture_criterion`: > 1 % of the fluid outside the shell; empty shell: > 1 % of "
                "the bonds broken). Peak force: the maximum plate force of the whole run. Fracture "
                "mode: `scripts/fracture_mode.py` (DEVIATIONS.md D13). The paper states values "
                "only for kb = 4.7 N/m (Sec. 3.3: \"broke when the displacement reached 45 % for "
                "r_max = 1.03 r0 and 54 % for r_max = 1.2 r0 ... (0.54 versus 1.46 mN)\").\n")
    hdr = ["run", "kb_N_per_m", "rmax_ratio", "filled", "peak_force_N", "displacement_at_peak",
           "first_break_displacement", "rupture_displacement", "rupture_force_N", "bonds_broken",
           "bonds_total", "fluid_released_fraction", "fracture_mode", "cracks", "crack_sizes",
           "crack_min_particles", "paper_rupture_displacement", "paper_force_N", "paper_fracture"]
    with open(a.out + ".tsv", "w") as f:
        f.write("# " + "\t".join(hdr) + "\n")
        for row in tsv:
            f.write("\t".join("" if v is None else str(v) for v in row) + "\n")
    print("wrote %s.md, %s.tsv" % (a.out, a.out))


if __name__ == "__main__":
    main()

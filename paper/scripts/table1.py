#!/usr/bin/python3
"""Table 1: the parameters capsim used (the validation run's resolved
configuration and summary, as written to run.h5 / summary.json), beside the
paper's Table 1 and text values (reference_data/paper_values.tsv). A row
that differs is marked, with the paper/DEVIATIONS.md entry that gives the
reason. Writes OUT.md and OUT.tsv."""
import re

import capsim_runs as cr
import run_folder as rf
import tables as tb


def deviation_titles(path):
    titles = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"^#{2,3}\s+(D\d+)\.\s*(.*)$", line.strip())
            if m:
                titles[m.group(1)] = m.group(2).strip()
    return titles


def rows(run, pv, mode):
    """(parameter, paper value, capsim value, same?, deviation IDs, note)."""
    s = run.summary
    dL = run.cfg("lattice.spacing")
    pval = lambda k: cr.paper_value(pv, k)
    g = lambda x: "%.4g" % x
    out = []

    def add(name, paper, used, same, ids="", note=""):
        out.append((name, paper, used, same, ids, note))

    quick_ids = "D15" if mode == "quick" else ""
    add("SPH fluid particles", "%d" % pval("fluid_particles"), "%d" % s["particles"]["fluid"],
        False, ",".join(filter(None, ["D1", "D2", quick_ids])),
        "lattice sites in the cavity at least sigma from the shell")
    add("Shell particles", "%d" % pval("shell_particles"), "%d" % s["particles"]["shell"],
        False, ",".join(filter(None, ["D1", quick_ids])),
        "simple-cubic sites with R_in <= |x| <= R_out")
    add("Fluid particle mass (kg)", g(pval("particle_mass")), g(run.s("fluid_particle_mass_kg")),
        False, "D2", "m_f = rho0 / sum W, so the fluid starts at rho0")
    add("Shell particle mass (kg)", g(pval("particle_mass")), g(run.cfg("shell.particle_mass")),
        abs(run.cfg("shell.particle_mass") / pval("particle_mass") - 1) < 1e-9, "", "")
    add("Initial distance among particles dL (m)", g(pval("lattice_spacing_dL")), g(dL), False,
        ",".join(filter(None, ["D1", quick_ids])),
        "spacing at which both particle counts come closest to the paper's"
        if mode == "full" else "QUICK resolution (CI); paper resolution is 1.07e-6 m")
    add("Smoothing length h", "%g dL" % pval("smoothing_length_h_over_dL"),
        "%g dL (kernel support)" % run.cfg("fluid.support_ratio"),
        run.cfg("fluid.support_ratio") == pval("smoothing_length_h_over_dL"), "D3",
        "same number, read as LAMMPS's kernel support radius")
    add("Artificial sound speed c0 (m/s)", g(pval("sound_speed_c0")), g(run.cfg("fluid.sound_speed")),
        run.cfg("fluid.sound_speed") == pval("sound_speed_c0"), "D5",
        "kept as stated; B = c0^2 rho0/7 (D4)")
    add("Density rho0 (kg/m^3)", g(pval("rest_density_rho0")), g(run.cfg("fluid.rest_density")),
        run.cfg("fluid.rest_density") == pval("rest_density_rho0"), "", "")
    add("Viscosity mu (Pa s)", g(pval("dynamic_viscosity_mu")), g(run.cfg("fluid.dynamic_viscosity")),
        run.cfg("fluid.dynamic_viscosity") == pval("dynamic_viscosity_mu"), "D4",
        "alpha = 8 nu/(h c0) (Eq. 5), Pi_ij as LAMMPS")
    add("Hookean coefficient kb (N/m)", g(pval("spring_constant_kb_table")), g(run.kb),
        False, "D9", "Eq. 13 with E = 4.85 MPa gives 4.667; Sec. 2.4 uses 4.67")
    add("Maximum distance for fracture r_max", "%g r0" % pval("break_ratio_rmax"),
        "%g r0 (each bond's own r0)" % run.rmax, run.rmax == pval("break_ratio_rmax"), "D10",
        "nearest and next-nearest bonds break at their own r_max")
    t0 = 0.5 * (run.cfg("capsule.outer_diameter") - run.cfg("capsule.inner_diameter"))
    add("Shell thickness t0 (m)", g(pval("shell_thickness_t0")), g(t0),
        abs(t0 / pval("shell_thickness_t0") - 1) < 1e-9, "", "")
    add("Capsule diameter (m)", g(pval("capsule_outer_diameter")), g(run.cfg("capsule.outer_diameter")),
        run.cfg("capsule.outer_diameter") == pval("capsule_outer_diameter"), "", "")
    add("Inner diameter (m) [Sec. 2.1.2]", g(pval("capsule_inner_diameter")),
        g(run.cfg("capsule.inner_diameter")),
        run.cfg("capsule.inner_diameter") == pval("capsule_inner_diameter"), "", "")
    add("Shell layers n [Sec. 2.2]", "%d" % pval("shell_layers"), "%d" % run.cfg("shell.layers"),
        run.cfg("shell.layers") == pval("shell_layers"), "D10",
        "enters Eq. 13; the band holds 3 lattice layers at dL = 1.07 um")
    add("Repulsive potential constant epsilon (J)", g(pval("repulsion_epsilon")),
        g(run.cfg("repulsion.epsilon")), run.cfg("repulsion.epsilon") == pval("repulsion_epsilon"), "", "")
    add("Repulsive radius sigma", "%g dL" % pval("repulsion_sigma_over_dL"),
        "%g dL" % run.cfg("repulsion.sigma_ratio"),
        run.cfg("repulsion.sigma_ratio") == pval("repulsion_sigma_over_dL"), "", "")
    add("Repulsive coefficients a, b", "unreadable (\"a 1 0\")",
        "%g, %g" % (run.cfg("repulsion.exponent_a"), run.cfg("repulsion.exponent_b")),
        False, "D6", "not legible in the text; 12 and 6 chosen")
    add("Timestep (s) [Sec. 2.3]", g(pval("timestep")),
        "%s: %.3g to %.3g" % (run.cfg("integrator.timestep", str), s["dt_min_s"], s["dt_max_s"]),
        False, "D5", "1e-10 s fits c0 ~ 1e3 m/s; capsim's dt follows the stability limit of the terms used")
    add("Plate drive [Sec. 2.2]", "rigid body, applied progressive force",
        "%s at %g m/s" % (run.cfg("plates.drive", str), run.cfg("plates.speed")), False, "D7",
        "mass and force ramp not given; experiments run at constant speed")
    add("Void fraction [Sec. 2.2]", "%g-%g (gravity settling)"
        % (pval("void_fraction_min"), pval("void_fraction_max")),
        "clearance layer, settle.duration = %g s" % run.cfg("settle.duration"), False, "D2",
        "fluid sites at least sigma from the shell; no settling stage needed")
    add("No-slip [Sec. 2.1.3]", "virtual fluid particles (no detail)",
        "solids as virtual particles (coupling.no_slip = %s)" % run.cfg("coupling.no_slip", str),
        False, "D8", "the paper gives no detail")
    return out


def main():
    a = cr.common_args(__doc__).parse_args()
    cr.ensure_outdir(a.out)
    pv = cr.paper_values(a.ref)
    run = rf.Run(a.runs, "validation")
    dev = deviation_titles("DEVIATIONS.md")
    rs = rows(run, pv, a.mode)
    for r in rs:
        for i in filter(None, r[4].split(",")):
            if i not in dev:
                cr.die("table1: %s cited but not in DEVIATIONS.md" % i)
    tb.write_tsv(a.out + ".tsv", ["parameter", "paper", "capsim", "differs", "deviations", "reason"],
                 [[n, p, u, "no" if same else "yes", ids, note] for n, p, u, same, ids, note in rs])
    md = []
    for n, p, u, same, ids, note in rs:
        refs = "; ".join("%s (%s)" % (i, dev[i]) for i in filter(None, ids.split(",")))
        md.append([n, p, u, "same" if same else "**differs**", ": ".join(filter(None, [refs, note]))])
    tb.write_text(a.out + ".md", tb.markdown_table(
        ["parameter", "paper (Table 1 / text)", "capsim (validation run)", "differs", "deviation: reason"], md) + [
        "", "Values from `%s/validation/run.h5` (`/parameters/capsim`) and its `summary.json`; "
        "paper values from `reference_data/paper_values.tsv`; reasons from `paper/DEVIATIONS.md`." % a.runs])
    print("wrote %s.md, %s.tsv" % (a.out, a.out))


if __name__ == "__main__":
    main()

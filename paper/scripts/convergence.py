"""Speed against error (docs/convergence.md): the metrics of every point of
convergence_points.py against its sweep's reference, the noise floor, the
Pareto figure (error against CPU time, front marked) and the table.

Metrics (paper/DEVIATIONS.md D50): F(d) is the plate force averaged over
+-1 % of H0 around each displacement d (the raw force jumps by tens of
per cent from one row to the next as the contact sticks and slips).
  F_pk   largest F(d) up to the first broken bond (the load that starts
         the breakage; the force keeps rising afterwards as the plates close)
  d_pk   displacement of the first broken bond
  F15, F30, F45   F(d) at 15, 30 and 45 % of H0
  L2_pre relative L2 distance of F(d) up to the reference's first break
  L2     relative L2 distance of F(d) over the whole window
Relative errors against the reference point of the sweep; d_pk as an
absolute difference in % of H0.
"""
import argparse
import math
import os
import shlex
import subprocess

import numpy as np

import capsim_runs as cr
import convergence_points as cp
import run_folder as rf
import tables as tb

SMOOTH = cr.FORCE_SMOOTH_HALF_WIDTH
GRID_STEP = 0.001         # displacement grid of the curve metrics
FIXED_D = (0.15, 0.30, 0.45)
METRICS = ("F_pk", "d_pk", "F15", "F30", "F45", "L2_pre", "L2")


class Point:
    """One run of the study: cost, status and the smoothed force curve."""

    def __init__(self, rundir, name):
        self.name = name
        self.dir = d = os.path.join(rundir, name)
        self.summary = rf.read_summary(d)
        self.cost = rf.read_cost(d)
        obs = rf.read_observables_csv(d)
        self.status = self.summary["status"]
        self.blew_up = self.status.startswith("failed")
        # A blow-up the run did not stop for (D52): the first row with a
        # speed past integrator.max_speed or a non-finite value ends the run.
        bound = float(rf.parse_config(self.config_text()).get("integrator", "max_speed"))
        bad = ~(obs[rf.CSV_MAX_SPEED] <= bound) | ~np.isfinite(obs[rf.CSV_PLATE_FORCE])
        rows = len(bad) if not bad.any() else int(np.argmax(bad))
        if rows < len(bad):
            self.blew_up = True
            self.status = "blow-up not stopped by the run (row %d: speed %.3g m/s)" % (
                rows, obs[rf.CSV_MAX_SPEED][rows])
        rows = max(rows, 1)
        self.disp = obs[rf.CSV_DISPLACEMENT][:rows] / 100.0
        self.force = obs[rf.CSV_PLATE_FORCE][:rows]
        self.rho_dev = obs[rf.CSV_MAX_DENSITY_DEVIATION][:rows]
        self.d_end = float(self.disp.max())
        self.d_fb = self.summary.get("first_break_displacement")
        if self.d_fb is not None and self.d_fb > self.d_end:
            self.d_fb = None
        n = self.summary["particles"]
        self.particles = n["fluid"] + n["shell"] + n["plate"]

    def config_text(self):
        """The fully resolved scene of the run, as capsim stored it."""
        return rf.read_h5_attrs(self.dir)["config"]

    @property
    def cpu(self):
        return self.cost["cpu_seconds"]

    @property
    def wall(self):
        return self.cost["wall_seconds"]

    @property
    def steps(self):
        return self.summary["steps"]

    def smoothed(self, d):
        """F(d) of this run (capsim_runs.smoothed_force); NaN where the window is not covered."""
        return cr.smoothed_force(self.disp, self.force, d)

    def grid(self, d_to):
        return np.arange(SMOOTH, d_to - SMOOTH + 1e-12, GRID_STEP)

    def values(self):
        """The scalar metrics of this run alone (None where undefined)."""
        v = {}
        if self.d_fb is not None and not self.blew_up:
            g = self.grid(self.d_fb + SMOOTH)
            f = self.smoothed(g)
            v["F_pk"] = nanmax(f)
        else:
            v["F_pk"] = None
        v["d_pk"] = None if self.blew_up else self.d_fb
        for d in FIXED_D:
            x = float(self.smoothed(d)[0])
            v["F%d" % round(100 * d)] = None if math.isnan(x) else x
        v["rho_dev"] = float(np.max(self.rho_dev))
        return v


def nanmax(a):
    a = a[~np.isnan(a)]
    return float(a.max()) if len(a) else None


def rel_l2(p, ref, d_to):
    """Relative L2 distance of the smoothed curves on [SMOOTH, d_to - SMOOTH]."""
    if d_to is None:
        return None
    g = ref.grid(d_to)
    if len(g) < 2:
        return None
    a, b = p.smoothed(g), ref.smoothed(g)
    if np.any(np.isnan(a)) or np.any(np.isnan(b)):
        return None                       # the point did not cover the window (blow-up)
    return float(np.sqrt(np.mean((a - b) ** 2) / np.mean(b ** 2)))


def window_end(points):
    return min(p.d_end for p in points if not p.blew_up)


# -------------------------------------------------------------- study
class Study:
    def __init__(self, rundir, mode, allow_missing):
        self.mode = mode
        self.sweeps = cp.sweeps(mode)
        self.points, self.missing = {}, []
        for name in cp.runs(mode):
            if os.path.exists(os.path.join(rundir, name, rf.COST)):
                self.points[name] = Point(rundir, name)
            else:
                self.missing.append(name)
        if self.missing and not allow_missing:
            cr.die("convergence points missing in %s: %s (run `make -C paper convergence`, "
                   "or `convergence-partial` for the points run so far)" % (rundir, " ".join(self.missing)))
        if "base" not in self.points:
            cr.die("the base point is missing in %s" % rundir)
        self.w_end = window_end(self.points.values())
        self.rows = self._rows()
        self.noise = self._noise()

    def reference(self, sw):
        """The sweep's reference; with --allow-missing the most resolved
        point that ran (the first listed with the extreme value)."""
        if sw.ref_name in self.points:
            return sw.ref_name, False
        have = [(v, n) for v, n, _ in sw.points if n in self.points and not self.points[n].blew_up]
        if not have:
            return None, True
        order = sorted(v for v, _ in have)
        want = order[0] if sw.ref_value <= min(v for v, _, _ in sw.points) else order[-1]
        return [n for v, n in have if v == want][0], True

    def _rows(self):
        rows = []
        for sw in self.sweeps:
            ref_name, substitute = self.reference(sw)
            for value, name, _ in sw.points:
                row = {"sweep": sw, "value": value, "name": name, "ref": ref_name,
                       "ref_substitute": substitute, "point": self.points.get(name)}
                p = row["point"]
                if p is not None:
                    row["values"] = p.values()
                    row["errors"] = (errors_window(p, self.points[ref_name], self.w_end)
                                     if ref_name and not p.blew_up else {})
                rows.append(row)
        return rows

    def _noise(self):
        """Largest error of the perturbed repeats of the base point."""
        out = {m: None for m in METRICS}
        base = self.points["base"]
        for name in ("noise-mass", "noise-speed"):
            if name not in self.points:
                continue
            e = errors_window(self.points[name], base, self.w_end)
            for m in METRICS:
                if e[m] is not None:
                    out[m] = e[m] if out[m] is None else max(out[m], e[m])
        return out


def errors_window(p, ref, w_end):
    """errors() with the whole-curve L2 over the study's common window."""
    e = errors_core(p, ref)
    e["L2"] = rel_l2(p, ref, w_end)
    return e


def errors_core(p, ref):
    vp, vr = p.values(), ref.values()
    e = {}
    for m in ("F_pk", "F15", "F30", "F45"):
        e[m] = None if vp[m] is None or vr[m] is None else abs(vp[m] - vr[m]) / abs(vr[m])
    e["d_pk"] = None if vp["d_pk"] is None or vr["d_pk"] is None else abs(vp["d_pk"] - vr["d_pk"])
    e["L2_pre"] = rel_l2(p, ref, None if ref.d_fb is None else ref.d_fb + SMOOTH)
    return e


# -------------------------------------------------------------- output
def value_label(sw, v):
    if sw.key == "dl":
        return "%.4g um (%.2g layers)" % (v * 1e6, cp.SHELL_T0 / v)
    if sw.key == "rep":
        return {12: "12/6", 8: "8/4", 4: "4/2", 1: "1/0"}[v]
    if sw.key == "noise":
        return ("base", "mass x (1+1e-12)", "speed x (1+1e-12)")[v]
    if sw.key == "preset":
        return ("fast", "paper", "converged", "dL = 0.625 um", "dL = 0.5 um")[v]
    return "%g %s" % (v, sw.unit) if sw.unit not in ("1", "-") else "%g" % v


def status_label(p):
    if p is None:
        return "not run"
    if p.blew_up:
        return "blow-up at %.1f %%" % (100 * p.d_end)
    return "ok"


def pct(x):
    return "-" if x is None else "%.1f %%" % (100 * x)


def pts(x):
    return "-" if x is None else "%.1f" % (100 * x)


TSV_COLS = ["sweep", "value", "run", "reference", "status", "cpu_s", "wall_s", "steps", "particles",
            "max_density_deviation", "F_pk_N", "d_pk", "F15_N", "F30_N", "F45_N",
            "err_F_pk", "err_d_pk", "err_F15", "err_F30", "err_F45", "err_L2_pre", "err_L2"]


def tsv_rows(study):
    out = []
    for r in study.rows:
        p = r["point"]
        v, e = r.get("values", {}), r.get("errors", {})

        def num(x):
            return "" if x is None else "%.6g" % x
        out.append([r["sweep"].key, "%g" % r["value"], r["name"], r["ref"] or "", status_label(p),
                    num(p and p.cpu), num(p and p.wall), num(p and p.steps), num(p and p.particles),
                    num(v.get("rho_dev")), num(v.get("F_pk")), num(v.get("d_pk")), num(v.get("F15")),
                    num(v.get("F30")), num(v.get("F45"))] +
                   [num(e.get(m)) for m in ("F_pk", "d_pk", "F15", "F30", "F45", "L2_pre", "L2")])
    return out


def write_tsv(study, path):
    tb.write_tsv(path, TSV_COLS, tsv_rows(study), commented_header=False, comments=[
        "capsim speed-against-error study, mode %s; window 0-%.0f %% of H0; "
        "errors against each sweep's reference (docs/convergence.md)" % (study.mode, 100 * study.w_end),
        "noise floor (base vs perturbed repeats):\t" +
        "\t".join("%s=%s" % (m, "" if study.noise[m] is None else "%.4g" % study.noise[m]) for m in METRICS)])


def md_lines(study):
    n = study.noise
    L = ["Speed against error, mode %s: every point, window 0-%.0f %% of H0 (docs/convergence.md, "
         "DEVIATIONS.md D50-D54). Errors against the sweep's reference (ref); "
         "F_pk = largest smoothed plate force up to the first broken bond, d_pk = its displacement "
         "(error in points of %% H0), L2 = relative L2 distance of the smoothed force curve (pre: up to the "
         "reference's first break). CPU = user + system seconds of the single-threaded run." % (
             study.mode, 100 * study.w_end), "",
         "Noise floor (the base run against two repeats with one input changed by 1e-12): "
         "F_pk %s, d_pk %s points, F30 %s, L2 pre-break %s, L2 %s." % (
             pct(n["F_pk"]), pts(n["d_pk"]), pct(n["F30"]), pct(n["L2_pre"]), pct(n["L2"])), ""]
    if study.missing:
        L += ["Not run (partial study): %s." % ", ".join(study.missing), ""]
    rows = []
    for r in study.rows:
        p, sw = r["point"], r["sweep"]
        v, e = r.get("values", {}), r.get("errors", {})
        is_ref = r["name"] == r["ref"]
        ref_mark = " (ref)" if is_ref else ""
        if r["ref_substitute"] and is_ref:
            ref_mark = " (ref, stand-in)"
        rows.append([
            sw.key, value_label(sw, r["value"]) + ref_mark, r["name"], status_label(p),
            "-" if p is None else "%.0f" % p.cpu, "-" if p is None else "%.0f" % p.wall,
            "-" if p is None else p.steps, "-" if p is None else p.particles,
            "-" if p is None else "%.3g" % v["rho_dev"],
            "-" if v.get("F_pk") is None else "%.4f" % (1e3 * v["F_pk"]),
            "-" if is_ref else pct(e.get("F_pk")),
            "-" if v.get("d_pk") is None else "%.1f" % (100 * v["d_pk"]),
            "-" if is_ref else pts(e.get("d_pk")),
            "-" if is_ref else pct(e.get("F30")),
            "-" if is_ref else pct(e.get("L2_pre")),
            "-" if is_ref else pct(e.get("L2"))])
    return L + tb.markdown_table(
        ["sweep", "value", "run", "status", "CPU s", "wall s", "steps", "particles", "max rho dev", "F_pk mN",
         "err F_pk", "d_pk %", "err d_pk", "err F30", "err L2 pre", "err L2"], rows, ["---"] * 4 + ["---:"] * 12)


MARKERS = {"dt": "o", "safety": "s", "dl": "D", "hdl": "^", "c0": "v", "speed": "<", "rep": ">",
           "noise": "x", "preset": "*"}


COLORS = {"dt": "C0", "safety": "C1", "dl": "C2", "hdl": "C3", "c0": "C4", "speed": "C5", "rep": "C6",
          "noise": "C7", "preset": "C8"}


def pareto_front(xy):
    """Indices of the points no other point beats in both cost and error."""
    idx = sorted(range(len(xy)), key=lambda i: (xy[i][0], xy[i][1]))
    front, best = [], math.inf
    for i in idx:
        if xy[i][1] < best:
            front.append(i)
            best = xy[i][1]
    return front


def figure(study, outbase):
    plt = cr.mpl()
    fig, axes = plt.subplots(1, 2, figsize=(12, 6.2))
    panels = (("L2", "whole-curve error (relative L2 of smoothed F(d))"),
              ("F_pk", "peak-force error (F_pk, up to the first broken bond)"))
    for ax, (metric, ylabel) in zip(axes, panels):
        xy, labels = [], []
        for sw in study.sweeps:
            xs, ys = [], []
            for r in study.rows:
                if r["sweep"] is not sw or r["point"] is None or r["name"] == r["ref"]:
                    continue
                err = r["errors"].get(metric)
                if err is None or err <= 0:
                    continue
                xs.append(r["point"].cpu)
                ys.append(err)
                if sw.numerical:
                    xy.append((r["point"].cpu, err))
                    labels.append("%s %s" % (sw.key, value_label(sw, r["value"])))
            if xs:
                # filled: numerical choices (on the front); open: model inputs
                ax.plot(xs, ys, ls="none", marker=MARKERS.get(sw.key, "o"), ms=6, color=COLORS[sw.key],
                        mfc=COLORS[sw.key] if sw.numerical else "none",
                        label=sw.title + ("" if sw.numerical or sw.key in ("noise", "preset") else " (model input)"))
        if xy:
            front = pareto_front(xy)
            fx = [xy[i][0] for i in front]
            fy = [xy[i][1] for i in front]
            ax.step(fx, fy, where="post", color="k", lw=1.2, alpha=0.7, label="Pareto front (numerical sweeps)")
            for i in front:
                ax.annotate(labels[i], xy[i], textcoords="offset points", xytext=(4, 4), fontsize=7)
        if study.noise.get(metric):
            ax.axhline(study.noise[metric], color="grey", ls="--", lw=1,
                       label="noise floor (1e-12 perturbation)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("CPU time of the run, s (1 thread)")
        ax.set_ylabel(ylabel)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=8, loc="lower center", ncol=4, bbox_to_anchor=(0.5, -0.02))
    fig.subplots_adjust(bottom=0.24)
    fig.text(0.5, 0.905, "errors against each sweep's most resolved point; below the dashed noise floor "
             "a difference is not resolved", ha="center", fontsize=8)
    fig.suptitle("capsim speed against error, around the validation preset (%s, window 0-%.0f %% of H0)%s"
                 % ("paper resolution" if study.mode == "full" else "QUICK, dL = 1.6 um", 100 * study.w_end,
                    "\npartial: %d of %d points run" % (len(study.points), len(study.points) + len(study.missing))
                    if study.missing else ""), fontsize=10)
    cr.save(fig, outbase)


def check_presets(study, capsim):
    """Each preset file, with the study's window and output sets, resolves
    to the configuration of the run that stands for it (D54)."""
    if study.mode != "full":
        return
    extra = shlex.split(cp.set_args(cp.window_sets(study.mode)))
    for preset, name in cp.PRESETS.items():
        if name not in study.points:
            continue
        path = cp.preset_file(preset)
        r = subprocess.run([capsim, "check", path] + extra, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, universal_newlines=True)
        if r.returncode != 0:
            cr.die("capsim check %s failed:\n%s" % (path, r.stdout))
        resolved = r.stdout[r.stdout.index("\n["):].strip()
        if resolved != study.points[name].config_text().strip():
            cr.die("preset %s (%s) does not resolve to the configuration of run %s: "
                   "edit the preset or its point in convergence_points.py" % (preset, path, name))
        print("preset %s: same configuration as run %s" % (preset, name))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--runs", required=True, help="directory of the convergence runs")
    p.add_argument("--mode", choices=("full", "quick"), required=True)
    p.add_argument("--out", required=True, help="output path without extension")
    p.add_argument("--allow-missing", action="store_true", help="use the points run so far")
    p.add_argument("--capsim", required=True, help="capsim binary (checks the preset files)")
    a = p.parse_args()
    study = Study(a.runs, a.mode, a.allow_missing)
    check_presets(study, a.capsim)
    cr.ensure_outdir(a.out)
    write_tsv(study, a.out + ".tsv")
    tb.write_text(a.out + ".md", md_lines(study))
    figure(study, a.out)
    print("wrote %s.tsv, %s.md" % (a.out, a.out))


if __name__ == "__main__":
    main()

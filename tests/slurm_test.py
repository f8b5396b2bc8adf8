#!/usr/bin/python3
"""ctest slurm: the paper stage's runs, a reading run and `capsim design` on a real one-node SLURM
cluster (scripts/slurm-local: Debian's slurmctld and slurmd on this machine, no mock), against the
same runs made here.

1. Two paper runs (empty-shell, grid-kb14-rmax1.03) and one reading run (plate-1/empty-shell) with
   `make -C paper LAUNCH=slurm` and with LAUNCH=local, at the QUICK resolution cut to 10 % of H0
   (RUN_SETS): every dataset and attribute of run.h5 and summary.json (but its timings) equal bit for
   bit; SLURM ran them (each run's launch.json names its job, the job log is beside the run, and
   SLURM's job-completion record lists the job as COMPLETED with exit 0).
2. `capsim design` with --launcher 'srun -n1 -c1 --exact' inside `salloc -n2`: design.json equal to
   the local design's (but wall times, paths and the launcher), each run one job step.
3. A longer run (QUICK empty shell to 70 % of H0) through launch.py --launch slurm, scancelled after
   its first checkpoint after the start: the run is interrupted (SIGTERM, a checkpoint); launch.py
   again continues it from that checkpoint in a new job; its end state equals an uninterrupted local
   run bit for bit; a third call runs nothing.
4. LAUNCH=foo is refused, naming the value and the allowed ones.

Exit 77 (skipped) only when the SLURM binaries are absent (scripts/setup installs them).
usage: slurm_test.py CAPSIM
"""
import json
import os
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PAPER = os.path.join(ROOT, "paper")
SLURM_LOCAL = os.path.join(ROOT, "scripts", "slurm-local")
LAUNCH = os.path.join(PAPER, "scripts", "launch.py")
QUICK_SETS = "--set lattice.spacing=1.6e-6 --set output.frame_interval=1e-5"
SHORT_SETS = QUICK_SETS + " --set run.end_displacement=0.1"
RUNS = ["empty-shell", "grid-kb14-rmax1.03", "readings/plate-1/empty-shell"]
# Differ between two runs of the same state: timings; and, after a restart, its count and step.
TIMING_KEYS = {"wall_seconds", "particle_steps_per_second", "stage_seconds"}
DESIGN_SCENE = ("--defaults --set lattice.spacing=2.0e-6 --set fluid.enabled=false --set plates.model=wall "
                "--set shell.break_ratio=1.03 --set run.end_displacement=0.12 --set output.observable_interval=1e-7 "
                "--set output.frame_interval=1e-5")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)
    return ok


def run(cmd, **kw):
    kw.setdefault("capture_output", True)
    kw.setdefault("text", True)
    p = subprocess.run(cmd, **kw)
    return p


def h5_contents(path):
    """Every dataset's bytes and every attribute (object references as the names they point to)."""
    out = {}
    with h5py.File(path, "r") as f:
        def attrs(name, obj):
            for k, v in obj.attrs.items():
                if isinstance(v, h5py.Reference):
                    v = f[v].name
                out[name + "@" + k] = np.asarray(v).tobytes() if isinstance(v, np.ndarray) else repr(v)

        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                data = obj[()]
                out[name] = (data.dtype.str, data.shape, np.asarray(data).tobytes())
            attrs(name, obj)
        attrs("/", f)
        f.visititems(visit)
    return out


def same_run(a, b, what):
    """run.h5 and summary.json of two run folders equal bit for bit (but summary.json's timings)."""
    ha, hb = h5_contents(os.path.join(a, "run.h5")), h5_contents(os.path.join(b, "run.h5"))
    diff = sorted(k for k in set(ha) | set(hb) if ha.get(k) != hb.get(k))
    check(not diff and len(ha) > 20, "%s: run.h5 equal bit for bit (%d datasets and attributes)%s" % (
        what, len(ha), "" if not diff else "; differ: " + ", ".join(diff[:8])))
    sa = json.load(open(os.path.join(a, "summary.json")))
    sb = json.load(open(os.path.join(b, "summary.json")))
    diff = sorted(k for k in set(sa) | set(sb) if k not in TIMING_KEYS and sa.get(k) != sb.get(k))
    check(not diff and "status" in sa, "%s: summary.json equal (%d keys, timings aside)%s" % (
        what, len(sa), "" if not diff else "; differ: " + ", ".join(diff)))


def same_end_state(ref, cut, stop_step, what):
    """A run interrupted at stop_step and continued against an uninterrupted one: the interrupted run has
    one frame and observable row more (its state at the stop, D-file-format); every other time series row,
    every static dataset and the final state equal bit for bit."""
    diff, rows = [], 0
    with h5py.File(os.path.join(ref, "run.h5"), "r") as fa, h5py.File(os.path.join(cut, "run.h5"), "r") as fb:
        names = []
        fa.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
        series = {n.rsplit("/", 1)[0] for n in names if n.endswith("/step") and n.rsplit("/", 1)[0] + "/value" in fa}
        for n in names:
            if n not in fb:
                diff.append(n + " missing")
                continue
            g = n.rsplit("/", 1)[0]
            if g in series:
                sa, sb = list(fa[g + "/step"][:]), list(fb[g + "/step"][:])
                extra = [x for x in sb if x not in set(sa)]
                if extra not in ([], [stop_step]) or any(x not in set(sb) for x in sa):
                    diff.append(g + " steps (extra %s)" % extra[:3])
                    continue
                idx = [sb.index(x) for x in sa]
                x, y = fa[n][:], fb[n][:][idx]
                rows += len(idx)
            else:
                x, y = fa[n][()], fb[n][()]
            if np.asarray(x).tobytes() != np.asarray(y).tobytes() or np.shape(x) != np.shape(y):
                diff.append(n)
    check(not diff and rows > 0, "%s: every row of the uninterrupted run.h5 (%d) and the end state equal bit for bit%s"
          % (what, rows, "" if not diff else "; differ: " + ", ".join(diff[:8])))
    sa = json.load(open(os.path.join(ref, "summary.json")))
    sb = json.load(open(os.path.join(cut, "summary.json")))
    d = sorted(k for k in set(sa) | set(sb) if k not in TIMING_KEYS | {"restarts"} and sa.get(k) != sb.get(k))
    check(not d, "%s: summary.json equal (timings and restart count aside)%s" % (what, "" if not d else ": " + str(d)))


def frames(run_dir):
    try:
        with h5py.File(os.path.join(run_dir, "run.h5"), "r", swmr=True) as f:
            return len(f["/particles/capsule/position/step"])
    except (OSError, KeyError):
        return 0


def slurm_jobs(run_dir):
    rec = json.load(open(os.path.join(run_dir, "launch.json")))
    return [j["id"] for j in rec.get("jobs", [])]


def jobcomp(conf_dir):
    """SLURM's job-completion records (jobcomp/filetxt): {job id: the record's fields}."""
    out = {}
    path = os.path.join(conf_dir, "jobcomp.log")
    if os.path.exists(path):
        for line in open(path):
            fields = dict(kv.split("=", 1) for kv in line.split() if "=" in kv)
            if "JobId" in fields:
                out[int(fields["JobId"])] = fields
    return out


def wait_jobcomp(conf_dir, job, seconds=30):
    t0 = time.monotonic()
    while time.monotonic() - t0 < seconds:
        rec = jobcomp(conf_dir).get(job)
        if rec:
            return rec
        time.sleep(0.3)
    return None


def design_view(path):
    """design.json without what differs between places: wall times, folders, logs, the launcher."""
    j = json.load(open(path))
    for k in ("command", "launcher"):
        j.pop(k, None)
    for r in j["runs"]:
        for k in ("wall_seconds", "dir", "command", "attempts"):
            r.pop(k, None)
    j["result"].pop("run_dir", None)
    return j


def main():
    capsim = os.path.abspath(sys.argv[1])
    missing = [b for b in ("slurmctld", "slurmd") if not (shutil.which(b) or os.path.exists("/usr/sbin/" + b))]
    missing += [b for b in ("sbatch", "srun", "salloc", "scancel", "squeue", "sinfo") if not shutil.which(b)]
    if missing:
        print("SKIPPED: no %s (Debian slurmctld, slurmd, slurm-client; scripts/setup installs them)" %
              ", ".join(missing))
        sys.exit(77)
    t_start = time.monotonic()
    work = tempfile.mkdtemp(prefix="capsim-slurm-test.")
    conf_dir = None
    signal.signal(signal.SIGTERM, lambda s, f: sys.exit(128 + s))  # so that `finally` stops the cluster
    try:
        p = run([SLURM_LOCAL, "start", "--owner", str(os.getpid())])
        sys.stderr.write(p.stderr)
        if p.returncode != 0 or not p.stdout.startswith("export SLURM_CONF="):
            check(False, "scripts/slurm-local start (exit %d)" % p.returncode)
            return
        os.environ["SLURM_CONF"] = p.stdout.strip().split("=", 1)[1]
        conf_dir = os.path.dirname(os.environ["SLURM_CONF"])
        t_up = time.monotonic()
        print("cluster up in %.1f s" % (t_up - t_start), flush=True)

        # 4. A LAUNCH value that is not one.
        p = run(["make", "-n", "-C", PAPER, "LAUNCH=foo", "runs"])
        check(p.returncode != 0 and "LAUNCH=foo: expected one of local, slurm" in p.stderr,
              "LAUNCH=foo refused: " + p.stderr.strip().splitlines()[-1] if p.stderr.strip() else "LAUNCH=foo refused")

        # 1. Paper runs and a reading run, here and on SLURM at once (2 cores: 2 jobs of 1 core).
        def make(launch):
            rundir = os.path.join(work, launch)
            targets = ["%s/%s/summary.json" % (rundir, r) for r in RUNS]
            return subprocess.Popen(["make", "-s", "-C", PAPER, "-j2", "QUICK=1", "CAPSIM=" + capsim, "LAUNCH=" + launch,
                                     "RUNDIR=" + rundir, "RUN_SETS=" + SHORT_SETS, "READINGS=plate-1"] + targets,
                                    stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        local, slurm = make("local"), make("slurm")
        out_s, _ = slurm.communicate()
        out_l, _ = local.communicate()
        check(local.returncode == 0, "make LAUNCH=local: exit %d" % local.returncode) or print(out_l)
        check(slurm.returncode == 0, "make LAUNCH=slurm: exit %d" % slurm.returncode) or print(out_s)
        print("paper runs done at %.1f s" % (time.monotonic() - t_start), flush=True)
        if local.returncode == 0 and slurm.returncode == 0:
            for r in RUNS:
                a, b = os.path.join(work, "local", r), os.path.join(work, "slurm", r)
                same_run(a, b, r + " (local vs SLURM)")
                check(slurm_jobs(a) == [], r + ": the local run was not a SLURM job")
                jobs = slurm_jobs(b)
                if check(len(jobs) == 1, r + ": one SLURM job in launch.json (%s)" % jobs):
                    rec = wait_jobcomp(conf_dir, jobs[0])
                    check(rec is not None and rec.get("JobState") == "COMPLETED" and rec.get("ExitCode") == "0:0",
                          "%s: SLURM's job-completion record of job %d: %s" % (
                              r, jobs[0], rec and {k: rec.get(k) for k in ("Name", "JobState", "ExitCode", "NodeList")}))
                    check(os.path.exists(os.path.join(b, "slurm-%d.log" % jobs[0])), r + ": job log beside the run")

        # 2. capsim design, each run a job step inside an allocation of 2 cores.
        design = [capsim, "design"] + shlex.split(DESIGN_SCENE) + [
            "--target-peak-force", "1e-3", "--free", "E", "--bounds", "E=3e6:1e7", "--noise-runs", "0", "--jobs", "2"]
        d_local, d_slurm = os.path.join(work, "design-local"), os.path.join(work, "design-slurm")
        pl = subprocess.Popen(design + ["-o", d_local], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        ps = run(["salloc", "-n2", "-c1", "--mem-per-cpu=1G", "-t", "10", "-J", "capsim-design"] + design +
                 ["--launcher", "srun -n1 -c1 --exact", "-o", d_slurm])
        out_dl, _ = pl.communicate()
        check(pl.returncode == 3, "local design: exit %d (3: the target is out of reach, 2 runs)" % pl.returncode) or print(out_dl)
        check(ps.returncode == 3, "design in salloc with --launcher srun: exit %d" % ps.returncode) or print(
            ps.stdout + ps.stderr)
        if pl.returncode == 3 and ps.returncode == 3:
            va, vb = design_view(os.path.join(d_local, "design.json")), design_view(os.path.join(d_slurm, "design.json"))
            check(va == vb and len(va["runs"]) == 2, "design.json equal (local vs srun steps), %d runs" % len(va["runs"]))
            js = json.load(open(os.path.join(d_slurm, "design.json")))
            check(js["launcher"][0].endswith("/srun") and all(len(r["attempts"]) == 1 for r in js["runs"]),
                  "design.json records the launcher %s and one attempt per run" % js["launcher"])
            jid = ps.stderr.split("Granted job allocation ")[-1].split()[0] if "Granted job allocation" in ps.stderr else ""
            rec = wait_jobcomp(conf_dir, int(jid)) if jid.isdigit() else None
            # salloc's command was the design, which exits 3 here: SLURM records the allocation FAILED, 3:0.
            check(rec is not None and rec.get("Name") == "capsim-design" and rec.get("ExitCode") == "3:0",
                  "the design's allocation in SLURM's job record: %s" % (
                      rec and {k: rec.get(k) for k in ("Name", "JobState", "ExitCode")}))
            log = open(os.path.join(conf_dir, "slurmd.log")).read()
            steps = sorted({w.rstrip(",:") for w in log.split() if w.startswith("StepId=%s." % jid)})
            check(len(steps) >= 2, "slurmd's log names the design's job steps: %s" % steps)
        print("design done at %.1f s" % (time.monotonic() - t_start), flush=True)

        # 3. scancel after the first checkpoint, then continue.
        long_args = ["scenes/empty-shell.ini"] + shlex.split(QUICK_SETS)
        ref = os.path.join(work, "local", "long.tmp")
        pr = subprocess.Popen([sys.executable, "-B", LAUNCH, "--launch", "local", "--capsim", capsim, "--out", ref,
                               "--threads", "1", "--"] + long_args, cwd=PAPER, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True)
        cut = os.path.join(work, "slurm", "long.tmp")
        launch_s = [sys.executable, "-B", LAUNCH, "--launch", "slurm", "--capsim", capsim, "--out", cut,
                    "--threads", "1", "--"] + long_args
        p1 = subprocess.Popen(launch_s, cwd=PAPER, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        t0 = time.monotonic()
        while frames(cut) < 3 and p1.poll() is None and time.monotonic() - t0 < 120:
            time.sleep(0.2)
        job = slurm_jobs(cut)
        cancelled = check(p1.poll() is None and len(job) == 1 and frames(cut) >= 3,
                          "long run: job %s running with %d frames (a checkpoint after the start)" % (job, frames(cut)))
        if cancelled:
            run(["scancel", str(job[0])])
        out1, _ = p1.communicate()
        s1 = json.load(open(os.path.join(cut, "summary.json"))) if os.path.exists(os.path.join(cut, "summary.json")) else {}
        check(p1.returncode not in (0, 1), "scancelled run: launch.py exit %d (not done)" % p1.returncode)
        check(s1.get("status") == "interrupted: SIGTERM" and os.path.exists(os.path.join(cut, "checkpoint.h5")),
              "scancelled run: %s, checkpoint kept" % s1.get("status"))
        rec = wait_jobcomp(conf_dir, job[0]) if job else None
        check(rec is not None and rec.get("JobState") == "CANCELLED", "SLURM's record of job %s: %s" % (
            job, rec and rec.get("JobState")))
        p2 = run(launch_s, cwd=PAPER)
        check(p2.returncode == 0 and "continuing from its checkpoint" in p2.stdout,
              "rerun: exit %d, continued from the checkpoint" % p2.returncode) or print(p2.stdout + p2.stderr)
        with h5py.File(os.path.join(cut, "run.h5"), "r") as f:
            from_step = int(f["/parameters/capsim"].attrs.get("last_restart_step", -1))
        s2 = json.load(open(os.path.join(cut, "summary.json")))
        check(s2.get("restarts") == 1 and from_step > 0 and len(slurm_jobs(cut)) == 2,
              "rerun: a second job, restarted once from step %d (of %s)" % (from_step, s2.get("steps")))
        pr.communicate()
        check(pr.returncode == 0, "uninterrupted local run: exit %d" % pr.returncode)
        if pr.returncode == 0 and p2.returncode == 0:
            same_end_state(ref, cut, from_step, "scancelled and continued vs uninterrupted")
        p3 = run(launch_s, cwd=PAPER)
        check(p3.returncode == 0 and "already finished" in p3.stdout and len(slurm_jobs(cut)) == 2,
              "third call: exit %d, not run again" % p3.returncode)
    finally:
        if conf_dir:
            run([SLURM_LOCAL, "stop", conf_dir])
        shutil.rmtree(work, ignore_errors=True)
    print("slurm test: %d failure(s), %.1f s" % (len(failures), time.monotonic() - t_start))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""scripts/check_measured_figures.py on made-up documents, scripts/collect_measured.py on made-up run
folders, scripts/measure_time on a short command, then the checker on the real tree: every figure of
time or speed in README.md, ARTIFACT.md and docs/ is marked with an entry of docs/measured.json and
equals it as written, or its document is pending with no more unsourced figures than allowed."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
CHECK = os.path.join(ROOT, "scripts", "check_measured_figures.py")
COLLECT = os.path.join(ROOT, "scripts", "collect_measured.py")
MEASURE = os.path.join(ROOT, "scripts", "measure_time")
TABLES = os.path.join(ROOT, "scripts", "measured_tables.py")
M = "<!-- m:"  # the marker's opening, joined at run time so this file's text is no document


def entry(value, unit="s"):
    return {"value": value, "unit": unit, "command": "make x", "commit": "abc", "machine": {"cores": 2},
            "date": "2026-12-22T10:00:00Z"}


FIGURES = {"stage.wall_s": entry(403.2), "run.a.wall_s": entry(15.4), "run.b.wall_s": entry(145.0),
           "study.core_s": entry(15150.0)}


def tree(docs, pending=None, figures=None):
    d = tempfile.mkdtemp()
    os.makedirs(os.path.join(d, "docs"))
    os.makedirs(os.path.join(d, "tests"))
    for path, text in docs.items():
        with open(os.path.join(d, path), "w") as f:
            f.write(text)
    with open(os.path.join(d, "docs", "measured.json"), "w") as f:
        json.dump({"figures": FIGURES if figures is None else figures}, f)
    if pending is not None:
        with open(os.path.join(d, "tests", "measured_figures_pending.tsv"), "w") as f:
            f.write("".join(f"{k}\t{v}\n" for k, v in pending.items()))
    return d


def check(d, *extra):
    return subprocess.run([sys.executable, "-B", CHECK, "--root", d, *extra], capture_output=True, text=True)


class MadeUpDocuments(unittest.TestCase):
    def assertPasses(self, text, doc="README.md", **kw):
        r = check(tree({doc: text}, **kw))
        self.assertEqual(r.returncode, 0, r.stdout)

    def assertFinding(self, text, fragment, doc="README.md", **kw):
        r = check(tree({doc: text}, **kw))
        self.assertEqual(r.returncode, 1, r.stdout)
        self.assertIn(fragment, r.stdout)

    def test_marked_figures_that_match_pass(self):
        self.assertPasses(f"took 403 s{M}stage.wall_s -->, i.e. 6.7 min{M}stage.wall_s -->\n"
                          f"runs took 15-145 s{M}run.a.wall_s m:run.b.wall_s -->\n"
                          f"the study: 4.2 CPU hours{M}study.core_s --> (**15,150 CPU s**{M}study.core_s -->)\n")

    def test_unmarked_figure_fails(self):
        self.assertFinding("the stage took 403 s on two cores\n", "README.md:1: figure '403 s' has no")
        self.assertFinding("| run | 12.5 min |\n", "figure '12.5 min'")
        self.assertFinding("a 4.9x speed-up\n", "figure '4.9x'")
        self.assertFinding("```sh\nctest -R x   # 8 s\n```\n", "figure '8 s'")

    def test_figure_that_differs_fails(self):
        self.assertFinding(f"took 404 s{M}stage.wall_s -->\n", "measured.json has stage.wall_s = 403.2 s")
        self.assertFinding(f"took 6.8 min{M}stage.wall_s -->\n", "6.7 min as written")
        self.assertFinding(f"took 403.0 s{M}stage.wall_s -->\n", "403.2 s as written")

    def test_unknown_key_wrong_unit_and_count_fail(self):
        self.assertFinding(f"took 403 s{M}stage.cpu_s -->\n", "stage.cpu_s is not in measured.json")
        figures = dict(FIGURES, **{"mem": entry(30.0, "MiB")})
        self.assertFinding(f"took 30 s{M}mem -->\n", "mem is in MiB, the text in s", figures=figures)
        self.assertFinding(f"runs took 15-145 s{M}run.a.wall_s -->\n", "2 number(s) but 1 key(s)")
        self.assertFinding(f"the stage {M}stage.wall_s --> was long\n", "follows no figure")

    def test_settings_and_simulated_time_are_no_figures(self):
        self.assertPasses(f"a progress line every 10 s{M}setting -->; dt = 1e-10 s; 2.5e-5 s of plate travel;"
                          " a plate at 0.1 m/s; 3 x 3 runs; units (1, s); <!-- a note: 5 s -->\n"
                          f"the pole moves by w = 2 h{M}not-time -->\n")

    def test_pending_documents_may_only_fall(self):
        text = "took 5 s and 7 s\n"
        self.assertPasses(text, doc="docs/perf.md", pending={"docs/perf.md": 2})
        self.assertFinding(text, "2 unsourced figure(s), 1 allowed", doc="docs/perf.md",
                           pending={"docs/perf.md": 1})
        self.assertFinding(text, "lower it", doc="docs/perf.md", pending={"docs/perf.md": 3})
        self.assertFinding(text, "2 unsourced figure(s), 0 allowed", doc="ARTIFACT.md",
                           pending={"ARTIFACT.md": 5})  # never pending

    def test_update_pending_writes_the_counts(self):
        d = tree({"docs/perf.md": "took 5 s and 7 s\n"}, pending={})
        self.assertEqual(check(d, "--update-pending").returncode, 1)  # the findings of this run still count
        self.assertEqual(check(d).returncode, 0)
        with open(os.path.join(d, "tests", "measured_figures_pending.tsv")) as f:
            self.assertIn("docs/perf.md\t2", f.read())


def summary(wall, threads=1, status="completed: reached run.end_displacement"):
    return {"status": status, "wall_seconds": wall, "threads": threads, "steps": 1000,
            "provenance": {"commit": "f" * 40, "dirty": False}}


class Collector(unittest.TestCase):
    def test_runs_claims_and_totals(self):
        d = tempfile.mkdtemp()
        paper = os.path.join(d, "paper")
        os.makedirs(os.path.join(paper, "scripts"))
        # claims.py --runs-of CN: C1 needs one run, every other claim two; readings.py lists one reading run
        with open(os.path.join(paper, "scripts", "claims.py"), "w") as f:
            f.write("import sys\nprint('validation' if sys.argv[2] == 'C1' else 'validation empty-shell')\n")
        with open(os.path.join(paper, "scripts", "readings.py"), "w") as f:
            f.write("def run_targets(d):\n    return [d + '/readings/plate-1/validation/summary.json']\n")
        runs = {"validation": summary(100.0, 2), "empty-shell": summary(20.0),
                "grid-kb14-rmax1.2": summary(5.0, status="interrupted: SIGINT"),
                "readings/plate-1/validation": summary(50.0)}
        for name, s in runs.items():
            os.makedirs(os.path.join(paper, "runs", name))
            with open(os.path.join(paper, "runs", name, "summary.json"), "w") as f:
                json.dump(s, f)
        out = os.path.join(d, "measured.json")
        r = subprocess.run([sys.executable, "-B", COLLECT, "--mode", "full", "--paper", paper, "--file", out],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(out) as f:
            fig = json.load(f)["figures"]
        self.assertEqual(fig["runs.full.validation.wall_s"]["value"], 100.0)
        self.assertEqual(fig["runs.full.validation.threads"]["value"], 2)
        self.assertEqual(fig["runs.full.validation.wall_s"]["commit"], "f" * 40)
        self.assertNotIn("runs.full.grid-kb14-rmax1.2.wall_s", fig)  # not completed
        self.assertEqual(fig["claims.full.C1.core_s"]["value"], 200.0)  # 100 s x 2 threads
        self.assertEqual(fig["claims.full.C2.core_s"]["value"], 220.0)
        self.assertEqual(fig["claims.full.C2.runs"]["value"], 2)
        self.assertEqual(fig["readings.full.plate-1.validation.wall_s"]["value"], 50.0)
        self.assertEqual(fig["totals.full.readings_extra.core_s"]["value"], 50.0)
        self.assertNotIn("totals.full.literal.core_s", fig)  # 9 of the 11 runs missing: no total
        for e in fig.values():
            self.assertTrue({"value", "unit", "command", "commit", "machine", "date"} <= set(e))
            self.assertIn("cores", e["machine"])


    def test_bench_output(self):
        d = tempfile.mkdtemp()
        bench, out = os.path.join(d, "bench.json"), os.path.join(d, "measured.json")
        lines = [{"scene": "paper/scenes/validation.ini", "threads": 2, "steps": 300, "repeats": 5,
                  "ms_per_step": 0.70512, "particle_steps_per_second": 22351234.6,
                  "provenance": {"commit": "a" * 40, "dirty": True}}, {"scene": "fluid-box-1e6", "threads": 1,
                  "ms_per_step": 95.0, "particle_steps_per_second": 1.05e7, "provenance": {}}]
        with open(bench, "w") as f:
            f.write("".join(json.dumps(x) + "\n" for x in lines))
        r = subprocess.run([sys.executable, "-B", COLLECT, "--bench", bench, "--command", "capsim bench --json",
                            "--file", out], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(out) as f:
            fig = json.load(f)["figures"]
        e = fig["bench.validation.t2.ms_per_step"]
        self.assertEqual((e["value"], e["unit"], e["commit"], e["command"]),
                         (0.7051, "ms/step", "a" * 40 + "-dirty", "capsim bench --json"))
        self.assertEqual(fig["bench.fluid-box-1e6.t1.particle_steps_per_second"]["value"], 10500000)
        with open(bench, "a") as f:
            f.write("not json\n")
        r = subprocess.run([sys.executable, "-B", COLLECT, "--bench", bench, "--file", out],
                           capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("bench.json:3: not a capsim bench --json line", r.stderr)
        # a figure in ms/step is checked against it like any other
        d2 = tree({"README.md": f"0.705 ms/step{M}bench.validation.t2.ms_per_step -->\n"}, figures=fig)
        self.assertEqual(check(d2).returncode, 0)
        d3 = tree({"README.md": f"0.71 ms/step{M}bench.validation.t2.ms_per_step -->\n"}, figures=fig)
        self.assertEqual(check(d3).returncode, 0)
        d4 = tree({"README.md": f"0.70 ms/step{M}bench.validation.t2.ms_per_step -->\n"}, figures=fig)
        self.assertEqual(check(d4).returncode, 1)


class MeasureTime(unittest.TestCase):
    def test_records_a_command_and_refuses_a_failed_one(self):
        out = os.path.join(tempfile.mkdtemp(), "measured.json")
        r = subprocess.run([sys.executable, "-B", MEASURE, "--file", out, "nap", "--", "sleep", "0.3"],
                           capture_output=True, text=True, cwd=ROOT)
        self.assertEqual(r.returncode, 0, r.stderr)
        r = subprocess.run([sys.executable, "-B", MEASURE, "--file", out, "nap_in_paper", "--", "true"],
                           capture_output=True, text=True, cwd=os.path.join(ROOT, "paper"))
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(out) as f:
            fig = json.load(f)["figures"]
        self.assertGreaterEqual(fig["nap.wall_s"]["value"], 0.3)
        self.assertEqual(fig["nap.wall_s"]["command"], "sleep 0.3")
        self.assertIn("before", fig["nap.wall_s"]["load_average"])
        self.assertIn("nap.cpu_s", fig)
        self.assertIn("nap.peak_rss_mib", fig)
        self.assertEqual(fig["nap_in_paper.wall_s"]["command"], "(cd paper && true)")  # as run from the root
        r = subprocess.run([sys.executable, "-B", MEASURE, "--file", out, "bad", "--", "false"],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 1)
        with open(out) as f:
            self.assertNotIn("bad.wall_s", json.load(f)["figures"])


class Tables(unittest.TestCase):
    def test_blocks_written_from_measured_json_and_checked(self):
        d = tree({"ARTIFACT.md": "x\n<!-- begin measured:claims -->\nold\n<!-- end measured:claims -->\ny\n"},
                 figures={"claims.full.C4.core_s": entry(1234.5), "claims.full.C4.runs": entry(1, "runs"),
                          "claims.quick.C4.core_s": entry(48.25)})
        doc, meas = os.path.join(d, "ARTIFACT.md"), os.path.join(d, "docs", "measured.json")
        args = [sys.executable, "-B", TABLES, "--doc", doc, "--measured", meas]
        self.assertEqual(subprocess.run(args + ["--check"], capture_output=True).returncode, 1)  # stale
        self.assertEqual(subprocess.run(args).returncode, 0)
        self.assertEqual(subprocess.run(args + ["--check"], capture_output=True).returncode, 0)
        with open(doc) as f:
            text = f.read()
        self.assertIn(f"| C4 | 1 | 20.6 min{M}claims.full.C4.core_s --> | 48.2 s{M}claims.quick.C4.core_s --> |",
                      text)
        self.assertIn("| C5 | - | not measured yet | not measured yet |", text)
        self.assertTrue(text.startswith("x\n") and text.endswith("\ny\n"))
        self.assertEqual(check(d).returncode, 0)  # the written figures pass the figure check


class RealTree(unittest.TestCase):
    def test_documents_against_measured_json(self):
        r = check(ROOT)
        self.assertEqual(r.returncode, 0, r.stdout)

    def test_every_entry_says_how_it_was_measured(self):
        sys.path.insert(0, os.path.join(ROOT, "scripts"))
        import measured
        with open(os.path.join(ROOT, "docs", "measured.json")) as f:
            figures = json.load(f)["figures"]
        self.assertTrue(figures)
        for key, e in figures.items():
            self.assertTrue({"value", "unit", "command", "commit", "machine", "date"} <= set(e), key)
            self.assertIn(e["unit"], measured.UNITS, key)
            self.assertTrue({"cores", "cpu"} <= set(e["machine"]), key)
            self.assertRegex(e["date"], r"^\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}Z$", key)
            self.assertRegex(e["commit"], r"^[0-9a-f]{40}", key)

    def test_artifact_tables_are_current(self):
        r = subprocess.run([sys.executable, "-B", TABLES, "--check"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stdout)


if __name__ == "__main__":
    unittest.main()

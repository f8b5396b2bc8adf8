"""paper/scripts/noise_floor.py and compare.py on made-up values.json files:
the floor is the largest twin difference (D53, D61); compare passes a value
within it, reports one beyond it, a changed category, a value that appeared
or disappeared, and accepts anything where the twins disagree in kind.
Run by tests/paper_scripts_test.py."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

SCRIPTS = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                       "paper", "scripts")
BASE = {"a": 1.0, "b": 2.0, "mode": "single_crack", "rupture": 0.4, "exact": 5.0}
TWIN1 = {"a": 1.0 + 1e-3, "b": 2.0, "mode": "single_crack", "rupture": None, "exact": 5.0}
TWIN2 = {"a": 1.0 - 3e-3, "b": 2.0, "mode": "single_crack", "rupture": 0.41, "exact": 5.0}


def write(path, values, mode="quick"):
    with open(path, "w") as f:
        json.dump({"mode": mode, "values": values}, f)


def run(script, *args):
    r = subprocess.run([sys.executable, "-B", os.path.join(SCRIPTS, script)] + list(args),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    return r.returncode, r.stdout


class NoiseFloorAndCompare(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = d = tempfile.mkdtemp(prefix="capsim-compare-")
        for name, v in (("base", BASE), ("t1", TWIN1), ("t2", TWIN2)):
            write(os.path.join(d, name + ".json"), v)
        cls.noise = os.path.join(d, "noise.json")
        cls.floor_rc, cls.floor_out = run("noise_floor.py", "--mode", "quick", "--base", os.path.join(d, "base.json"),
                                          "--twins", os.path.join(d, "t1.json"), os.path.join(d, "t2.json"),
                                          "--out", cls.noise)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir)

    def floors(self):
        self.assertEqual(self.floor_rc, 0, self.floor_out)
        with open(self.noise) as f:
            return json.load(f)["floors"]

    def compare(self, fresh):
        write(os.path.join(self.dir, "fresh.json"), fresh)
        return run("compare.py", "--mode", "quick", "--fresh", os.path.join(self.dir, "fresh.json"),
                   "--reference", os.path.join(self.dir, "base.json"), "--noise", self.noise)

    def test_floor_is_the_larger_twin_difference(self):
        self.assertLess(abs(self.floors()["a"]["floor"] - 3e-3), 1e-15)

    def test_unchanged_values_have_floor_0(self):
        fl = self.floors()
        self.assertEqual(fl["b"], {"floor": 0})
        self.assertEqual(fl["mode"], {"floor": 0})

    def test_rupture_in_one_twin_only_is_unresolved(self):
        self.assertIn("unresolved", self.floors()["rupture"])

    def test_identical_values_nothing_moved(self):
        rc, out = self.compare(dict(BASE))
        self.assertEqual(rc, 0, out)
        self.assertIn("0 moved", out)

    def test_within_floor_and_unresolved_change_pass(self):
        rc, out = self.compare(dict(BASE, a=1.0 + 2.9e-3, rupture=None))
        self.assertEqual(rc, 0, out)

    def test_beyond_floor_moved_and_named(self):
        rc, out = self.compare(dict(BASE, a=1.0 + 3.1e-3))
        self.assertEqual(rc, 1, out)
        self.assertIn("moved: a:", out)

    def test_floor_0_number_changed_by_1e_15_moved(self):
        rc, out = self.compare(dict(BASE, b=2.0 + 1e-15))
        self.assertEqual(rc, 1, out)
        self.assertIn("moved: b:", out)

    def test_changed_category_moved(self):
        rc, out = self.compare(dict(BASE, mode="multiple_cracks"))
        self.assertEqual(rc, 1, out)
        self.assertIn("moved: mode:", out)

    def test_disappeared_and_new_values_reported(self):
        fresh = dict(BASE, new=1.0)
        del fresh["exact"]
        rc, out = self.compare(fresh)
        self.assertEqual(rc, 1, out)
        self.assertIn("disappeared", out)
        self.assertIn("new: not in the reference", out)

    def test_values_of_the_other_mode_refused(self):
        write(os.path.join(self.dir, "full.json"), BASE, mode="full")
        rc, out = run("compare.py", "--mode", "quick", "--fresh", os.path.join(self.dir, "full.json"),
                      "--reference", os.path.join(self.dir, "base.json"))
        self.assertNotEqual(rc, 0, out)
        self.assertIn("not quick", out)


if __name__ == "__main__":
    unittest.main()

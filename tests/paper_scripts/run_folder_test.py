"""paper/scripts/run_folder.py on a small made-up run folder (summary.json, observables.csv, run.h5
with the datasets the paper scripts read), with values chosen so a wrong column, dataset, unit or
row is seen; and capsim_runs.smoothed_force on curves with known averages.
Run by tests/paper_scripts_test.py."""
import json
import os
import tempfile
import unittest

import h5py
import numpy as np

import capsim_runs as cr
import run_folder as rf

CONFIG = """[shell]
spring_constant = 4.67   # N/m
break_ratio = 1.2
[fluid]
enabled = true
"""
# Six observable rows; the rupture is at row 3 (40 % of H0), whose force 9 mN is not the largest
# before it (row 2, 12 mN) so the breaking load tells the two apart.
DISP_PERCENT = np.array([0.0, 10.0, 25.0, 40.0, 55.0, 70.0])
FORCE_N = np.array([0.0, 2e-3, 12e-3, 9e-3, 30e-3, 50e-3])
PRESSURE_PA = np.array([1.0, 5.0, 20.0, 15.0, 2.0, 1.0])
OBS_TIME = np.arange(6) * 1e-5
# Three frames, at the times of rows 0, 2.5 and 5 (displacement 0 %, 32.5 %, 70 %).
FRAME_TIME = np.array([0.0, 2.5e-5, 5e-5])
SPECIES = np.array([[0, 0, 1, 2]] * 3, dtype=np.int8)
# The fixture is written with capsim's own names, not run_folder's constants, so a constant that
# does not match capsim's output fails: observables.csv's header and the /observables datasets
# as capsim 0.1.0 writes them (docs/file-format.md).
CSV_HEADER = ("step,time_s,dt_s,plate_gap_m,displacement_percent,plate_force_N,lower_plate_force_N,broken_bonds,"
              "mean_fluid_pressure_Pa,fluid_released_fraction,max_density_deviation,kinetic_energy_J,"
              "max_speed_m_per_s,release_resultant_length")
H5_OBS = {"displacement_percent": DISP_PERCENT, "plate_force": FORCE_N, "mean_fluid_pressure": PRESSURE_PA}
SUMMARY = {"status": "completed: reached run.end_displacement", "rupture_displacement": 0.40,
           "rupture_force_N": 9e-3, "peak_force_N": 50e-3, "first_break_displacement": None,
           "particles": {"fluid": 2, "shell": 1, "plate": 1}}


def make_run_folder(root, name="validation", summary=SUMMARY, h5=True):
    d = os.path.join(root, name)
    os.makedirs(d)
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump(summary, f)
    with open(os.path.join(d, "observables.csv"), "w") as f:
        f.write(CSV_HEADER + "\n")
        for i, (x, y) in enumerate(zip(DISP_PERCENT, FORCE_N)):
            # step, time, dt, gap, displacement, force, lower force, bonds, pressure, released,
            # density deviation, kinetic energy, max speed, resultant
            f.write("%d,%g,1e-10,1e-6,%.17g,%.17g,0,0,1,0,%g,0,%g,nan\n" % (10 * i, OBS_TIME[i], x, y, 0.01 * i, 0.5 * i))
    if h5:
        with h5py.File(os.path.join(d, "run.h5"), "w") as f:
            g = f.create_group("/parameters/capsim")
            g.attrs["config"] = CONFIG
            g.attrs["capsule_height_m"] = 31e-6
            g.attrs["capsim_version"] = np.bytes_("capsim 0.1.0")
            for obs, v in H5_OBS.items():
                f["/observables/" + obs + "/time"] = OBS_TIME
                f["/observables/" + obs + "/value"] = v
            f["/particles/capsule/position/time"] = FRAME_TIME
            f["/particles/capsule/position/value"] = np.zeros((3, 4, 3))
            f["/particles/capsule/species/time"] = FRAME_TIME
            f["/particles/capsule/species/value"] = SPECIES
    return d


class RunFolderFiles(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = make_run_folder(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def test_summary_values(self):
        s = rf.read_summary(self.dir)
        self.assertEqual(s["rupture_displacement"], 0.40)
        self.assertIsNone(s["first_break_displacement"])
        self.assertEqual(s["particles"]["fluid"], 2)

    def test_missing_summary(self):
        empty = os.path.join(self.tmp.name, "empty")
        os.makedirs(empty)
        self.assertIsNone(rf.read_summary(empty, missing_ok=True))
        with self.assertRaises(OSError):
            rf.read_summary(empty)

    def test_summary_being_written_counts_as_missing(self):
        with open(os.path.join(self.dir, "summary.json"), "w") as f:
            f.write('{"status": "runn')
        self.assertIsNone(rf.read_summary(self.dir, missing_ok=True))
        with self.assertRaises(ValueError):
            rf.read_summary(self.dir)

    def test_observables_csv_by_column_name(self):
        obs = rf.read_observables_csv(self.dir)
        np.testing.assert_array_equal(obs[rf.CSV_DISPLACEMENT], DISP_PERCENT)
        np.testing.assert_array_equal(obs[rf.CSV_PLATE_FORCE], FORCE_N)
        np.testing.assert_array_equal(obs[rf.CSV_MAX_SPEED], 0.5 * np.arange(6))
        np.testing.assert_array_equal(obs[rf.CSV_MAX_DENSITY_DEVIATION], 0.01 * np.arange(6))
        np.testing.assert_array_equal(obs["step"], 10 * np.arange(6))

    def test_h5_attributes_decoded(self):
        a = rf.read_h5_attrs(self.dir)
        self.assertEqual(a["capsim_version"], "capsim 0.1.0")
        self.assertIsInstance(a["capsule_height_m"], float)
        self.assertEqual(rf.parse_config(a["config"]).get("shell", "spring_constant"), "4.67")

    def test_h5_observables(self):
        o = rf.read_h5_observables(self.dir)
        self.assertEqual(sorted(o), sorted([rf.DISPLACEMENT, rf.PLATE_FORCE, rf.MEAN_FLUID_PRESSURE]))
        t, v = o[rf.MEAN_FLUID_PRESSURE]
        np.testing.assert_array_equal(t, OBS_TIME)
        np.testing.assert_array_equal(v, PRESSURE_PA)


class RunObject(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        make_run_folder(self.tmp.name)
        self.run = rf.Run(self.tmp.name, "validation")

    def tearDown(self):
        self.tmp.cleanup()

    def test_configuration(self):
        self.assertEqual(self.run.kb, 4.67)          # the inline comment is not part of the value
        self.assertEqual(self.run.rmax, 1.2)
        self.assertTrue(self.run.filled)
        self.assertEqual(self.run.H0, 31e-6)
        self.assertEqual(self.run.label(), "validation (kb = 4.67 N/m, r_max = 1.2 r0)")

    def test_summary_and_series(self):
        self.assertEqual(self.run.s("rupture_force_N"), 9e-3)
        self.assertIsNone(self.run.s("no_such_key"))
        np.testing.assert_array_equal(self.run.disp_percent, DISP_PERCENT)
        np.testing.assert_array_equal(self.run.force_N, FORCE_N)

    def test_rows_up_to_rupture_include_the_rupture_row(self):
        # summary.json's 0.40 against the row's 40.0 %: the rupture row counts however 100 * 0.40 rounds.
        np.testing.assert_array_equal(self.run.rows_up_to_rupture(), [0, 1, 2, 3])
        self.assertEqual(float(self.run.force_N[self.run.rows_up_to_rupture()].max()), 12e-3)

    def test_breaking_load_is_the_largest_force_up_to_rupture(self):
        import claims
        self.assertEqual(claims.breaking_load(self.run), (12e-3, 9e-3))

    def test_frames(self):
        self.assertEqual(self.run.n_frames, 3)
        np.testing.assert_allclose(self.run.frame_disp_percent, [0.0, 32.5, 70.0])
        self.assertEqual(self.run.frame_at_or_after_disp(0.40), 2)
        self.assertEqual(self.run.frame_at_or_after_disp(0.325), 1)
        self.assertEqual(self.run.frame_nearest_disp(0.30), 1)
        np.testing.assert_array_equal(self.run.frame_field(1, "species"), SPECIES[1])


class RunWithoutRupture(unittest.TestCase):
    def test_no_rows_up_to_rupture(self):
        with tempfile.TemporaryDirectory() as tmp:
            make_run_folder(tmp, summary=dict(SUMMARY, rupture_displacement=None))
            run = rf.Run(tmp, "validation")
            self.assertIsNone(run.rows_up_to_rupture())
            self.assertEqual(run.frame_at_or_after_disp(0.9), run.n_frames - 1)

    def test_missing_run_stops_with_the_make_target(self):
        with tempfile.TemporaryDirectory() as tmp:
            make_run_folder(tmp, h5=False)
            with self.assertRaises(SystemExit) as e:
                rf.Run(tmp, "validation")
            self.assertIn("run 'validation' is missing", str(e.exception.code))
            self.assertIn("make -C paper", str(e.exception.code))


class SmoothedForce(unittest.TestCase):
    disp = np.arange(0, 0.1001, 0.005)              # 21 rows, 0.5 % of H0 apart

    def test_window_mean(self):
        force = np.arange(len(self.disp), dtype=float)
        # The window +-1 % of H0 around 4.98 % holds rows 8..11 (4 ... 5.5 %), around 5.02 % rows 9..12.
        f = cr.smoothed_force(self.disp, force, [0.0498, 0.0502])
        self.assertAlmostEqual(f[0], 9.5, places=12)
        self.assertAlmostEqual(f[1], 10.5, places=12)

    def test_unsorted_rows(self):
        order = np.random.default_rng(1).permutation(len(self.disp))
        force = 3.0 * self.disp
        self.assertAlmostEqual(cr.smoothed_force(self.disp[order], force[order], 0.05)[0], 0.15, places=12)

    def test_window_past_the_ends(self):
        force = np.ones(len(self.disp))
        covered = cr.smoothed_force(self.disp, force, [0.005, 0.095, 0.2])
        self.assertTrue(np.isnan(covered).all(), covered)
        uncovered = cr.smoothed_force(self.disp, force, [0.005, 0.095, 0.2], require_covered=False)
        np.testing.assert_array_equal(uncovered[:2], [1.0, 1.0])
        self.assertTrue(np.isnan(uncovered[2]), "no row within the window gives NaN")

    def test_half_width(self):
        force = np.arange(len(self.disp), dtype=float)
        self.assertEqual(cr.FORCE_SMOOTH_HALF_WIDTH, 0.01)
        f = cr.smoothed_force(self.disp, force, 0.0502, half_width=0.0025)   # row 10 only
        self.assertEqual(f[0], 10.0)


if __name__ == "__main__":
    unittest.main()

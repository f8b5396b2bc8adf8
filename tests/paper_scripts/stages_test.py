"""paper/scripts/stages.py, the frames of figs. 5 and 6, on made-up runs: four distinct frames for
fig. 6 whether the pressure peaks before the fracture frame or is still rising at the end, and one
panel per frame (stages named together) when the run has too few frames. Run by
tests/paper_scripts_test.py."""
import unittest

import numpy as np

import run_folder as rf
import stages


class FakeRun:
    """frame displacements (%) and mean fluid pressures (Pa) at the frames; rupture at rd (fraction)."""

    def __init__(self, disp, pressure, rd=None):
        self.frame_disp_percent = np.asarray(disp, dtype=float)
        self._p = np.asarray(pressure, dtype=float)
        self.n_frames = len(disp)
        self.summary = {"rupture_displacement": rd}

    def s(self, key):
        return self.summary.get(key)

    def at_frames(self, name):
        assert name == rf.MEAN_FLUID_PRESSURE
        return self._p

    def frame_at_or_after_disp(self, d):
        idx = np.nonzero(self.frame_disp_percent >= 100 * d - 1e-9)[0]
        return int(idx[0]) if len(idx) else self.n_frames - 1


def frames(st):
    return [fr for _, fr in st]


class Fig6(unittest.TestCase):
    def test_peak_before_fracture(self):
        run = FakeRun(np.arange(10) * 5.0, [0, 1, 2, 4, 8, 9, 3, 2, 1, 1], rd=0.30)
        st, ruptured = stages.fig6_stages(run)
        self.assertTrue(ruptured)
        self.assertEqual([n for n, _ in st], ["start", "high deformation", "peak pressure", "fracture"])
        self.assertEqual(frames(st), [0, 2, 5, 6])
        self.assertFalse(stages.pressure_still_rising(st))

    def test_pressure_still_rising_at_the_end_gives_distinct_frames(self):
        # the run that made (c) and (d) one frame: no rupture, pressure highest in the last frame
        run = FakeRun(np.linspace(0, 70, 24), np.linspace(0, 1e5, 24) ** 2)
        st, ruptured = stages.fig6_stages(run)
        self.assertFalse(ruptured)
        self.assertEqual(len(set(frames(st))), 4, st)
        self.assertEqual(frames(st)[2:], [22, 23])
        self.assertEqual(st[2][0], "highest pressure before (d)")
        self.assertTrue(stages.pressure_still_rising(st))

    def test_too_few_frames_name_stages_together(self):
        st, _ = stages.fig6_stages(FakeRun([0.0, 35.0, 70.0], [0, 5, 9]))
        self.assertEqual(frames(st), [0, 1, 2])
        self.assertEqual(len(st), 3)
        st, _ = stages.fig6_stages(FakeRun([0.0, 70.0], [0, 9]))
        self.assertEqual(st, [("start", 0), ("peak pressure = end of run (no rupture)", 1)])


if __name__ == "__main__":
    unittest.main()

"""C16's Hertz reference (paper/scripts/claims.py hertz_force, hertz_check): the closed form worked by hand
for the paper's capsule, its scaling, and the band check on made-up force curves."""
import math
import os
import unittest

import numpy as np

import capsim_runs as cr
import claims as cl

REF = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "reference_data")
# The band's width as the paper stage judges C16 at the paper's resolution.
TOL = float(cr.tolerances(REF, "full")["C16"]["tolerance"])


class FakeRun:
    H0 = 31e-6

    def __init__(self, force_of_disp):
        self.disp_percent = np.linspace(0, 20, 2001)
        self.force_N = force_of_disp(self.disp_percent / 100.0)


class Hertz(unittest.TestCase):
    def test_the_paper_capsule_at_ten_percent(self):
        # sqrt(2)/3 * 4.85e6 / 0.91 * sqrt(15.5e-6) * (3.1e-6)^1.5 = 5.399e-5 N, by hand.
        self.assertAlmostEqual(cl.hertz_force(4.85e6, 0.3, 15.5e-6, 3.1e-6), 5.399e-5, delta=0.002e-5)

    def test_scaling(self):
        f = cl.hertz_force(1e6, 0.3, 1e-5, 1e-6)
        self.assertAlmostEqual(cl.hertz_force(1e6, 0.3, 1e-5, 4e-6) / f, 8.0)
        self.assertAlmostEqual(cl.hertz_force(1e6, 0.3, 4e-5, 1e-6) / f, 2.0)
        self.assertAlmostEqual(cl.hertz_force(1e6, 0.5, 1e-5, 1e-6) / f, (1 - 0.09) / (1 - 0.25))

    def test_band(self):
        E = 4.85e6
        mid = lambda d: cl.hertz_force(E, 0.4, cl.HERTZ_RADIUS, d * FakeRun.H0)
        points, ok = cl.hertz_check(FakeRun(mid), E, TOL)
        self.assertTrue(ok)
        self.assertEqual([p[0] for p in points], [0.05, 0.10])
        low = lambda d: 0.3 * mid(d)  # capsim's shortfall of about 3 x
        self.assertFalse(cl.hertz_check(FakeRun(low), E, TOL)[1])
        self.assertTrue(math.isclose(points[1][1], mid(0.10), rel_tol=0.01))


if __name__ == "__main__":
    unittest.main()

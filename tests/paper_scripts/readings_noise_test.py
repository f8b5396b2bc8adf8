"""The readings' noise floor (paper/scripts/readings_noise.py) on made-up claim values: the floor is the
largest twin difference, a value a twin lacks is unresolved, and the 2-thread difference is kept apart."""
import unittest

import readings_noise as rn


class Floors(unittest.TestCase):
    def test_the_floor_is_the_largest_twin_difference(self):
        base = {"claims/C4/value": 1.0e-4, "claims/C4/result": "FAIL"}
        twins = [{"claims/C4/value": 1.1e-4, "claims/C4/result": "FAIL"},
                 {"claims/C4/value": 0.7e-4, "claims/C4/result": "FAIL"}]
        fl = rn.floors_of(base, twins)
        self.assertAlmostEqual(fl["claims/C4/value"]["floor"], 0.3e-4)
        self.assertEqual(fl["claims/C4/result"], {"floor": 0})

    def test_a_rupture_in_one_twin_only_is_unresolved(self):
        fl = rn.floors_of({"claims/C3/value": None}, [{"claims/C3/value": 0.71}, {"claims/C3/value": None}])
        self.assertEqual(fl["claims/C3/value"], {"unresolved": [None, 0.71]})

    def test_lists_compare_as_a_whole(self):
        fl = rn.floors_of({"claims/C8/value": [1, 2]}, [{"claims/C8/value": [1, 2]}])
        self.assertEqual(fl["claims/C8/value"], {"floor": 0})

    def test_thread_differences(self):
        d = rn.thread_differences({"v": 1.0, "r": "pass"}, {"v": 1.5, "r": "FAIL"})
        self.assertAlmostEqual(d["v"], 0.5)
        self.assertEqual(d["r"], "differs: pass / FAIL")



class StageFloors(unittest.TestCase):
    """scripts/stage_noise.py: the stage's values take the twins' floor where the twins decide them, and
    must be equal elsewhere."""

    def test_mapping(self):
        import stage_noise as sn
        twins = {"literal/claims/C4/value": {"floor": 1e-5}, "P/claims/C3/value": {"unresolved": [0.5, None]}}
        values = {"claims/C4/value": 1e-4, "claims/C5/value": True, "P/claims/C3/value": 0.5,
                  "table2/validation/peak_force_N": 2e-4}
        floors, n = sn.stage_floors(twins, values, "P")
        self.assertEqual(n, 2)
        self.assertEqual(floors["claims/C4/value"], {"floor": 1e-5})
        self.assertEqual(floors["P/claims/C3/value"], {"unresolved": [0.5, None]})
        self.assertEqual(floors["claims/C5/value"], {"floor": 0})
        self.assertEqual(floors["table2/validation/peak_force_N"], {"floor": 0})


if __name__ == "__main__":
    unittest.main()

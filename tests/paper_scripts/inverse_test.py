"""The inverse reading's table (paper/scripts/inverse.py) on made-up design.json results: one kb for both
capsules is a consistent pair, kb values far apart or a search without a result are not."""
import unittest

import inverse as inv


def design(kb, rmax, status="converged"):
    par = {} if kb is None else {"kb": kb, "r_max": rmax}
    return {"runs": [{}, {}, {}], "sets": ["lattice.spacing=1.6e-6"],
            "result": {"status": status, "parameters": par, "achieved": {"breaking_force_N": 1.4e-3},
                       "relative_error": {"breaking_force_N": -0.04}}}


class Inverse(unittest.TestCase):
    def test_one_kb_for_both_is_consistent(self):
        self.assertTrue(inv.consistent(20.0, 21.0))
        self.assertFalse(inv.consistent(20.0, 40.0))
        self.assertFalse(inv.consistent(None, 20.0))

    def test_table_names_the_verdict(self):
        text = "\n".join(inv.lines_of({"V": design(20.0, 1.3), "B": design(50.0, 1.05)}, ["x=1"]))
        self.assertIn("no consistent pair", text)
        self.assertIn("20 (4.28 x 4.67)", text)
        text = "\n".join(inv.lines_of({"V": design(20.0, 1.3), "B": design(20.5, 1.05)}, ["x=1"]))
        self.assertIn("one consistent pair exists", text)

    def test_the_lattice_and_a_stopped_search_are_said(self):
        coarse = "\n".join(inv.lines_of({"V": design(20.0, 1.3), "B": design(20.5, 1.05)}, ["lattice.spacing=1.6e-6"]))
        self.assertIn("coarser lattice", coarse)
        paper = "\n".join(inv.lines_of({"V": design(20.0, 1.3), "B": design(20.5, 1.05, "max_runs")}, ["x=1"]))
        self.assertIn("at the paper's lattice", paper)
        self.assertIn("stopped before its tolerance", paper)

    def test_a_search_without_result(self):
        text = "\n".join(inv.lines_of({"V": design(None, None, "unreachable"), "B": design(20.0, 1.05)}, []))
        self.assertIn("unreachable", text)
        self.assertIn("no consistent pair", text)


if __name__ == "__main__":
    unittest.main()

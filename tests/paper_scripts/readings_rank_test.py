"""The readings ranking rule (paper/scripts/readings.py rank, paper/PREREGISTRATION.md) on made-up
rows: linked claims count once, claims a ranked reading did not run and C15 are left out, calibrated
readings are not ranked, and a margin inside the noise floor names no winner."""
import os
import unittest

import readings as rd

REF = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "reference_data")
PAPER = {"C1": 0.45, "C2": 0.54e-3, "C3": 0.54, "C4": 1.46e-3}


def reading(name, results, error, rank="ranked"):
    rows = {cid: {"result": res} for cid, res in results.items()}
    return {"reading": {"name": name, "rank": rank, "block": 1, "sets": []}, "rows": rows, "error": error,
            "paper": PAPER}


def passes(**overrides):
    base = {"C%d" % k: "FAIL" for k in range(1, 17)}
    base.update(overrides)
    return base


class Rank(unittest.TestCase):
    def setUp(self):
        self.groups = rd.claim_groups(REF)

    def test_the_groups_file_covers_each_claim_once(self):
        seen = [c for members in self.groups.values() for c in members]
        self.assertEqual(len(seen), len(set(seen)))
        self.assertEqual(set(seen), {"C%d" % k for k in range(1, 17)})
        self.assertEqual(self.groups["excluded"], ["C15"])

    def test_linked_claims_count_once(self):
        # a passes C3, C11 and C14 (one rupture); b passes C1 and C2 (two independent claims).
        a = reading("a", passes(C3="pass", C11="pass", C14="pass", C15="pass"), 2.0)
        b = reading("b", passes(C1="pass", C2="pass", C15="pass"), 2.0)
        order, common, _ = rd.rank([a, b], self.groups)
        self.assertNotIn("C15", common)
        self.assertAlmostEqual(a["score"], 1.0)
        self.assertAlmostEqual(b["score"], 2.0)
        self.assertEqual(order[0]["reading"]["name"], "b")

    def test_claims_not_run_by_a_ranked_reading_are_left_out(self):
        a = reading("a", passes(C5="pass", C6="pass"), 1.0)
        b = reading("b", passes(C5="not run", C6="not run"), 1.0)
        _, common, _ = rd.rank([a, b], self.groups)
        self.assertNotIn("C5", common)
        self.assertEqual(a["score"], b["score"])

    def test_calibrated_readings_are_reported_not_ranked(self):
        a = reading("a", passes(C1="pass"), 1.0)
        cal = reading("cal", passes(C1="pass", C2="pass", C3="pass"), 0.1, rank="calibrated")
        order, _, _ = rd.rank([a, cal], self.groups)
        self.assertEqual([r["reading"]["name"] for r in order], ["a"])

    def test_tie_on_score_inside_the_error_floor_names_no_winner(self):
        a = reading("a", passes(C1="pass"), 1.00)
        b = reading("b", passes(C1="pass"), 1.04)
        noise = {"floors": {"%s/claims/%s/value" % (n, c): {"floor": 0.01 * PAPER[c]}
                            for n in ("a", "b") for c in PAPER}}
        order, _, margin = rd.rank([a, b], self.groups, noise)
        self.assertEqual(order[0]["reading"]["name"], "a")
        self.assertAlmostEqual(margin["error"], 0.04)
        self.assertAlmostEqual(margin["error_floor"], 0.08)
        self.assertFalse(margin["resolved"])
        far = reading("b", passes(C1="pass"), 1.5)
        self.assertTrue(rd.rank([a, far], self.groups, noise)[2]["resolved"])

    def test_without_a_noise_floor_a_score_tie_is_unresolved(self):
        a = reading("a", passes(C1="pass"), 1.0)
        b = reading("b", passes(C1="pass"), 2.0)
        self.assertFalse(rd.rank([a, b], self.groups)[2]["resolved"])


REL25 = {"kind": "rel", "tolerance": "0.25"}


def row(cid, value, result):
    return {"claim": cid, "value": value, "result": result}


class Verdict(unittest.TestCase):
    """A claim within its noise floor of a tolerance edge is unresolved, not passed or failed."""

    def noise(self, who, cid, floor):
        return {"floors": {"%s/claims/%s/value" % (who, cid): floor}}

    def test_inside_the_floor_of_an_edge_is_unresolved(self):
        r = {"name": "a", "block": 1, "sets": []}
        n = self.noise("a", "C4", {"floor": 0.02e-3})
        # paper 1.46 mN, band [1.095, 1.825] mN: 1.10 mN is 0.005 mN inside the lower edge
        self.assertEqual(rd.verdict(row("C4", 1.10e-3, "pass"), REL25, 1.46e-3, n, r), "unresolved")
        self.assertEqual(rd.verdict(row("C4", 1.40e-3, "pass"), REL25, 1.46e-3, n, r), "pass")
        self.assertEqual(rd.verdict(row("C4", 0.30e-3, "FAIL"), REL25, 1.46e-3, n, r), "FAIL")

    def test_twins_that_disagree_in_kind_leave_it_unresolved(self):
        r = {"name": "a", "block": 1, "sets": []}
        n = self.noise("a", "C3", {"unresolved": [0.69, None]})
        self.assertEqual(rd.verdict(row("C3", 0.69, "FAIL"), REL25, 0.54, n, r), "unresolved")

    def test_a_block_one_reading_on_the_paper_plate_takes_the_literal_floor(self):
        n = self.noise("literal", "C4", {"floor": 1e-5})
        n["floors"]["c0-1100-plate-1/claims/C4/value"] = {"floor": 2e-5}
        plate = {"name": "shell-n1", "block": 1, "sets": ["shell.spring_constant=14"]}
        fast = {"name": "x", "block": 1, "sets": ["plates.speed=1"]}
        both = {"name": "y", "block": 2, "sets": ["plates.speed=1"]}
        self.assertEqual(rd.floor_reading(plate, n), "literal")
        self.assertIsNone(rd.floor_reading(fast, n))
        self.assertEqual(rd.floor_reading(both, n), "c0-1100-plate-1")
        self.assertIsNone(rd.floor_reading(plate, None))

    def test_a_proxy_floor_lends_its_scatter_not_its_verdict(self):
        # The literal twins disagree on the literal C1 result; a reading that takes their floor is judged
        # by its own value against the floor (0.22 of H0) of the band's edges [0.40, 0.50].
        n = {"floors": {"literal/claims/C1/result": {"unresolved": ["FAIL", "pass"]},
                        "literal/claims/C1/value": {"floor": 0.22}}}
        lit = {"name": "literal", "block": 0, "sets": []}
        other = {"name": "shell-n1", "block": 1, "sets": ["shell.spring_constant=14"]}
        ABS5 = {"kind": "abs", "tolerance": "0.05"}
        self.assertEqual(rd.verdict(row("C1", 0.10, "FAIL"), ABS5, 0.45, n, lit), "unresolved")
        self.assertEqual(rd.verdict(row("C1", 0.10, "FAIL"), ABS5, 0.45, n, other), "FAIL")
        self.assertEqual(rd.verdict(row("C1", 0.30, "FAIL"), ABS5, 0.45, n, other), "unresolved")

    def test_no_rupture_by_the_end_point_is_judged_from_the_end_point(self):
        n = {"floors": {"literal/claims/C1/value": {"floor": 0.22}}}
        other = {"name": "shell-n1", "block": 1, "sets": ["shell.spring_constant=14"]}
        ABS5 = {"kind": "abs", "tolerance": "0.05"}
        none = dict(row("C1", None, "FAIL"), end_point=0.75)
        # 0.75 - 0.22 = 0.53 lies beyond the upper edge 0.50: no twin could rupture inside the band
        self.assertEqual(rd.verdict(none, ABS5, 0.45, n, other), "FAIL")
        n["floors"]["literal/claims/C1/value"] = {"floor": 0.30}
        self.assertEqual(rd.verdict(none, ABS5, 0.45, n, other), "unresolved")

    def test_an_unresolved_value_leaves_the_error_floor_unmeasured(self):
        r = {"name": "a", "block": 1, "sets": []}
        n = {"floors": {"a/claims/%s/value" % c: {"floor": 0.01 * PAPER[c]} for c in PAPER}}
        self.assertAlmostEqual(rd.error_floor(n, r, PAPER), 0.04)
        n["floors"]["a/claims/C3/value"] = {"unresolved": [0.7, None]}
        self.assertIsNone(rd.error_floor(n, r, PAPER))


if __name__ == "__main__":
    unittest.main()

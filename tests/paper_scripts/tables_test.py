"""paper/scripts/tables.py: the Markdown, TSV and JSON the paper stage's tables are written in, byte
for byte, and that capsim_runs.read_tsv (reference_values.py's reader) reads the TSV back.
Run by tests/paper_scripts_test.py."""
import os
import tempfile
import unittest

import capsim_runs as cr
import tables as tb


class Markdown(unittest.TestCase):
    def test_table_lines(self):
        self.assertEqual(tb.markdown_table(["a", "b"], [["1", "x|y"], [2, None]]),
                         ["| a | b |", "|---|---|", "| 1 | x\\|y |", "| 2 | None |"])

    def test_alignment(self):
        self.assertEqual(tb.markdown_table(["n", "v"], [], ["---", "---:"]), ["| n | v |", "|---|---:|"])


class Files(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.tmp.name, name)

    def read(self, name):
        with open(self.path(name)) as f:
            return f.read()

    def test_tsv_with_commented_header_reads_back(self):
        tb.write_tsv(self.path("t.tsv"), ["run", "force_N", "mode"], [["v", 1.5e-3, None], ["e", 2, "a\tb"]],
                     comments=["made-up"])
        self.assertEqual(self.read("t.tsv"), "# made-up\n# run\tforce_N\tmode\nv\t0.0015\t\ne\t2\ta b\n")
        self.assertEqual(cr.read_tsv(self.path("t.tsv")),
                         [{"run": "v", "force_N": "0.0015", "mode": ""}, {"run": "e", "force_N": "2", "mode": "a b"}])

    def test_tsv_with_plain_header(self):
        tb.write_tsv(self.path("p.tsv"), ["k", "v"], [[1, True]], commented_header=False)
        self.assertEqual(self.read("p.tsv"), "k\tv\n1\tTrue\n")

    def test_text_lines(self):
        tb.write_text(self.path("t.md"), ["| a |", "", "note"])
        self.assertEqual(self.read("t.md"), "| a |\n\nnote\n")

    def test_json(self):
        tb.write_json(self.path("c.json"), {"b": 1, "a": [None, 0.5]})
        self.assertEqual(self.read("c.json"), '{\n "b": 1,\n "a": [\n  null,\n  0.5\n ]\n}')
        tb.write_json(self.path("v.json"), {"b": 1, "a": 2}, sort_keys=True, final_newline=True)
        self.assertEqual(self.read("v.json"), '{\n "a": 2,\n "b": 1\n}\n')


if __name__ == "__main__":
    unittest.main()

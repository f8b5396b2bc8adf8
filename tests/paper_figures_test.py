#!/usr/bin/python3
"""The paper's figures fit for print: each figure of the QUICK stage (figs. 3-8 and the release
figure of the literal runs; figs. 4, 7, 8 and the release figure of the best-reading preset) is
built again from paper/runs-quick/ (made by the paper_quick test) and must pass
paper/scripts/figure_check.py: no overlapping text, no text over another panel or off the canvas, no
font below plot_style.MIN_FONT_PT at print width, no two panels showing the same frame; and the
figure must be plot_style.PRINT_WIDTH_IN wide. The checks are tested to fail on made-up figures by
tests/paper_scripts/figure_check_test.py.
Usage: paper_figures_test.py CAPSIM [PRESET]"""
import argparse
import importlib
import os
import re
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
PAPER = os.path.join(os.path.dirname(HERE), "paper")
sys.path.insert(0, os.path.join(PAPER, "scripts"))

import figure_check as fc  # noqa: E402
import plot_style as ps  # noqa: E402

CAPSIM = None
PRESET = None          # paper/Makefile's PRESET unless given
LITERAL = ["fig3", "fig4", "fig5", "fig6", "fig7", "fig8", "release"]
PRESET_FIGS = ["fig4", "fig7", "fig8", "release"]


class Figures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.plt = ps.mpl()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def check(self, name, runs):
        if not os.path.isdir(runs):
            self.fail("%s is missing: make -C paper QUICK=1 all first (the paper_quick test)" % runs)
        a = argparse.Namespace(runs=runs, mode="quick", capsim=CAPSIM,
                               ref=os.path.join(os.path.dirname(PAPER), "reference_data"),
                               out=os.path.join(self.tmp.name, os.path.basename(runs), name))
        fig = importlib.import_module(name).figure(a, self.plt)
        try:
            self.assertAlmostEqual(fig.get_figwidth(), ps.PRINT_WIDTH_IN, places=6)
            found = fc.problems(fig)
            self.assertEqual(found, [], "%s of %s:\n  %s" % (name, runs, "\n  ".join(found)))
            # saving must not move what was checked (plot_style.freeze)
            os.makedirs(os.path.dirname(a.out), exist_ok=True)
            fig.savefig(a.out + ".png")
            self.assertEqual(fc.problems(fig), [], "%s of %s after saving" % (name, runs))
        finally:
            self.plt.close(fig)


def add(name, runs, tag):
    setattr(Figures, "test_%s_%s" % (tag, name), lambda self: self.check(name, runs))


def makefile_preset():
    """The best-reading preset the paper stage makes (paper/Makefile: PRESET := NAME)."""
    with open(os.path.join(PAPER, "Makefile")) as f:
        for line in f:
            m = re.match(r"PRESET\s*:=\s*(\S+)", line)
            if m:
                return m.group(1)
    sys.exit("paper/Makefile defines no PRESET")


def main():
    global CAPSIM, PRESET
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    CAPSIM = os.path.abspath(sys.argv[1])
    PRESET = sys.argv[2] if len(sys.argv) > 2 else makefile_preset()
    runs = os.path.join(PAPER, "runs-quick")
    for n in LITERAL:
        add(n, runs, "literal")
    for n in PRESET_FIGS:
        add(n, os.path.join(runs, "readings", PRESET), "preset")
    suite = unittest.TestLoader().loadTestsFromTestCase(Figures)
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    sys.exit(0 if result.wasSuccessful() and result.testsRun else 1)


if __name__ == "__main__":
    main()

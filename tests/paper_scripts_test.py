#!/usr/bin/python3
"""Every test of the paper stage's scripts (paper/scripts/), in one unittest run: the modules
tests/paper_scripts/*_test.py. CAPSIM, the binary, is needed by the preset checks of
convergence_metrics_test.py (they are skipped without it).
Usage: paper_scripts_test.py [CAPSIM] [unittest options, e.g. -k run_folder]"""
import os
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TESTS = os.path.join(HERE, "paper_scripts")
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "paper", "scripts"))


def main():
    args = sys.argv[1:]
    if args and not args[0].startswith("-"):
        os.environ["CAPSIM"] = os.path.abspath(args.pop(0))
    pattern = None
    if len(args) == 2 and args[0] == "-k":
        pattern = args[1]
    elif args:
        sys.exit(__doc__)
    loader = unittest.TestLoader()
    if pattern:
        loader.testNamePatterns = ["*%s*" % pattern]
    suite = loader.discover(TESTS, pattern="*_test.py", top_level_dir=TESTS)
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    sys.exit(0 if result.wasSuccessful() and result.testsRun else 1)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""scripts/check_layers.py on made-up source trees: an include down the layers
or within a folder passes; one up the layers, or to a later peer folder of the
same layer, fails naming file, line and both layers; a folder of src/ that no
layer lists fails. Then the real tree with the build's layers file (argv[1])."""
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
CHECK = os.path.join(ROOT, "scripts", "check_layers.py")
LAYERS = "low: common\nmid: alpha beta\nhigh: top\n"
LAYERS_FILE = sys.argv[1] if len(sys.argv) > 1 else None  # the build's, for the real tree


def tree(files):
    d = tempfile.mkdtemp()
    for path, text in files.items():
        os.makedirs(os.path.join(d, os.path.dirname(path)), exist_ok=True)
        with open(os.path.join(d, path), "w") as f:
            f.write(text)
    with open(os.path.join(d, "layers.txt"), "w") as f:
        f.write(LAYERS)
    return d


def check(d):
    return subprocess.run([sys.executable, CHECK, os.path.join(d, "layers.txt"), d], capture_output=True, text=True)


class CheckLayers(unittest.TestCase):
    def test_downward_and_own_folder_includes_pass(self):
        d = tree({"src/common/a.hpp": "", "src/alpha/b.cpp": '#include "common/a.hpp"\n#include "alpha/b.hpp"\n',
                  "src/top/c.cpp": '#include "beta/x.hpp"\n#include <vector>\n'})
        r = check(d)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("no include points up", r.stdout)

    def test_upward_include_fails_with_file_line_and_layers(self):
        d = tree({"src/common/a.cpp": '// x\n#include "top/t.hpp"\n', "src/top/t.hpp": ""})
        r = check(d)
        self.assertEqual(r.returncode, 1)
        self.assertIn("src/common/a.cpp:2: common (low) includes top/ (high)", r.stderr)

    def test_later_peer_of_the_same_layer_fails(self):
        d = tree({"src/alpha/a.hpp": '#include "beta/b.hpp"\n', "src/beta/b.hpp": ""})
        r = check(d)
        self.assertEqual(r.returncode, 1)
        self.assertIn("alpha (mid) includes beta/ (mid)", r.stderr)

    def test_unlisted_folder_fails(self):
        d = tree({"src/common/a.hpp": "", "src/stray/s.cpp": ""})
        r = check(d)
        self.assertEqual(r.returncode, 1)
        self.assertIn("src/stray/ is in no layer", r.stderr)

    @unittest.skipUnless(LAYERS_FILE, "needs the build's layers.txt")
    def test_the_real_tree(self):
        r = subprocess.run([sys.executable, CHECK, LAYERS_FILE, ROOT], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])

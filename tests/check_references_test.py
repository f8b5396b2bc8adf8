#!/usr/bin/python3
"""scripts/check_references.py on made-up trees, then on the real one: a
citation of a deviation that paper/DEVIATIONS.md does not define, of notes
or a folder outside the repository, of a tracker number, a path of one
machine, or a repository path that does not exist (in backticks, bare in
Markdown, or a Markdown link, whose #fragment must name a heading or an id of
its target) is a finding with file and line; defined entries, existing paths,
placeholders (OUTDIR, {a,b}, *) and generated outputs the .gitignore names are
not. paper/DEVIATIONS.md itself must be in order: every entry a `###` heading
with its anchor under a part, listed in the contents in order and with its
title, and each entry of part 1 stating the paper's words, what capsim does,
the measured effect and a test file. The made-up citations are assembled at
run time so that this file passes the check."""
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
CHECK = os.path.join(ROOT, "scripts", "check_references.py")
Q = "`"  # backticks, joined at run time: "`" "docs/foo.md" "`" would be a citation of this file


def entry(d, title, body=""):
    return '<a id="%s"></a>\n### %s. %s\n%s\n' % (d, d, title, body)


PART1_BODY = ("- **Paper** (Table 1): \"dL 1.24\".\n- **capsim**: 1.07.\n- **Measured effect**: not measured.\n"
              "- **Test**: " + Q + "tests/a_test.cpp" + Q + ".\n")


def deviations(part1=None, part2=None, contents=None):
    """A DEVIATIONS.md with D1 and D5b in part 1 and D20 in part 2, their contents generated unless given."""
    part1 = part1 if part1 is not None else [("D1", "One", PART1_BODY), ("D5b", "Two", PART1_BODY)]
    part2 = part2 if part2 is not None else [("D20", "Three", "Words.")]
    if contents is None:
        contents = "".join("  - [%s. %s](#%s)\n" % (d, title, d) for d, title, _ in part1 + part2)
    return ("# Deviations\n\n## Contents\n\n" + contents + "\n## Part 1. Deviations from the paper\n\n"
            + "".join(entry(*e) for e in part1) + "\n## Part 2. Decisions where the paper is silent\n\n"
            + "".join(entry(*e) for e in part2))


DEVIATIONS = deviations()


def tree(files):
    d = tempfile.mkdtemp()
    files = dict(files)
    files.setdefault("paper/DEVIATIONS.md", DEVIATIONS)
    files.setdefault(".gitignore", "out/\npaper/REPORT.md\n")
    files.setdefault("scripts/tool.py", "print()\n")
    files.setdefault("docs/guide.md", "# guide\n")
    files.setdefault("tests/a_test.cpp", "int main() {}\n")
    for path, text in files.items():
        os.makedirs(os.path.join(d, os.path.dirname(path)), exist_ok=True)
        with open(os.path.join(d, path), "w") as f:
            f.write(text)
    return d  # not a git checkout: the checker walks every file


def check(d):
    return subprocess.run([sys.executable, CHECK, d], capture_output=True, text=True)


class MadeUpTrees(unittest.TestCase):
    def assertFinding(self, files, *fragments):
        r = check(tree(files))
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        for frag in fragments:
            self.assertIn(frag, r.stdout)

    def assertClean(self, files):
        r = check(tree(files))
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertEqual(r.stdout, "")

    def test_clean_tree_passes(self):
        self.assertClean({"README.md": "See D1, D5b and D20 (" + Q + "scripts/tool.py" + Q + ", [guide](docs/guide.md)).\n",
                          "src/a.cpp": "// paper/DEVIATIONS.md D20\nint x = 1;  // 3D, not a deviation\n"})

    def test_undefined_deviation(self):
        self.assertFinding({"src/a.cpp": "// ok\n// as " + "D" + "17 says\n"},
                           "src/a.cpp:2: " + "D" + "17 is not an entry of paper/DEVIATIONS.md")
        self.assertFinding({"paper/x.tsv": "a\t" + "D" + "5c\n"}, "paper/x.tsv:1: " + "D" + "5c")

    def test_notes_outside(self):
        self.assertFinding({"tests/t.py": "# from " + "MODEL" + "_NOTES.md\n"}, "tests/t.py:1: cites notes outside")
        self.assertFinding({"docs/a.md": "see " + ".." + "/shared/seed\n"}, "docs/a.md:1: cites a folder outside")

    def test_tracker_numbers(self):
        self.assertFinding({"Makefile.cmake": "# the hard cases of " + "issue" + " 6\n"}, "cites a tracker number")
        self.assertFinding({"docs/a.md": "fixed in " + "#" + "12.\n"}, "docs/a.md:1: cites a tracker number")
        self.assertClean({"src/a.cpp": "#include <x>\nint y;  // colour #fff, &#39;\n"})

    def test_machine_paths(self):
        self.assertFinding({"docs/a.md": "built in " + Q + "/" + "work/main/build" + Q + "\n"},
                           "docs/a.md:1: names a path of one machine")
        self.assertFinding({"scripts/x.py": "ROOT = '/" + "home/me/capsim'\n"}, "scripts/x.py:1: names a path")
        self.assertClean({"docs/a.md": "a loop (" + Q + "/tmp/spin" + Q + "), /usr/bin/python3, ~/work/x\n"})

    def test_missing_path_in_backticks(self):
        self.assertFinding({"README.md": "run " + Q + "scripts/bar.py --x" + Q + " and read " + Q + "docs/foo.md" + Q + "\n"},
                           "README.md:1: no such file: scripts/bar.py", "README.md:1: no such file: docs/foo.md")
        self.assertFinding({"src/b.hpp": "// as " + Q + "docs/gone.md" + Q + " says\n"}, "src/b.hpp:1: no such file: docs/gone.md")

    def test_missing_link_target(self):
        self.assertFinding({"docs/a.md": "[the guide](gone.md) and [x](../README.md)\n"},
                           "docs/a.md:1: no such file: gone.md")
        self.assertClean({"docs/a.md": "[the guide](guide.md), [tool](../scripts/tool.py#L1), [w](https://x.org/a)\n"})

    def test_link_leaving_the_tree(self):
        self.assertFinding({"docs/a.md": "[notes](../../elsewhere/notes.md)\n"}, "link leaves the repository")

    def test_placeholders_and_generated_outputs(self):
        self.assertClean({"paper/scenes/grid-kb1-rmax2.ini": "", "paper/scenes/grid-kb3-rmax2.ini": "",
                          "README.md": Q + "paper/scenes/grid-kb{1,3}-rmax2.ini" + Q + ", " + Q + "paper/scenes/*.ini"
                                       + Q + ", " + Q + "paper/NAME/grid-kb1-rmax2.ini" + Q + ", generated: " + Q
                                       + "paper/REPORT.md" + Q + ", " + Q + "out/validation/run.h5" + Q + "\n"})
        self.assertFinding({"README.md": Q + "paper/scenes/grid-kb{1,4}-rmax2.ini" + Q + "\n",
                            "paper/scenes/grid-kb1-rmax2.ini": ""},
                           "no such file: paper/scenes/grid-kb{1,4}-rmax2.ini")

    def test_undefined_deviation_in_other_kinds_of_file(self):
        d17 = "D" + "17"
        for path, text in [("scripts/packages/main.txt", "cmake  # " + d17 + "\n"),
                           ("paper/Makefile", "# frames (" + d17 + ")\nall:\n"),
                           ("paper/reference/values.json", '{"deviations": "D1, ' + d17 + '"}\n'),
                           ("scripts/build", "#!/bin/sh\n# see " + d17 + "\n"),
                           ("render/speed.sh", "echo " + d17 + "\n")]:
            self.assertFinding({path: text}, path + ":", d17 + " is not an entry")
        self.assertClean({"scripts/data": "no shebang, " + d17 + "\n"})  # not a text file capsim reads

    def test_deviations_in_order(self):
        self.assertClean({"paper/DEVIATIONS.md": deviations(),
                          "README.md": "[D20](paper/DEVIATIONS.md#D20), [part 2](paper/DEVIATIONS.md#part-2-"
                                       "decisions-where-the-paper-is-silent), D5b.\n"})

    def test_entry_appended_at_the_wrong_level_or_without_anchor(self):
        d66 = "D" + "66"
        text = deviations() + "\n## " + d66 + ". Appended\nWords.\n"
        r = check(tree({"paper/DEVIATIONS.md": text, "src/a.cpp": "// " + d66 + "\n"}))
        self.assertEqual(r.returncode, 1, r.stdout)
        self.assertIn("an entry is a `### " + d66 + ". Title` heading", r.stdout)
        self.assertIn(d66 + " has no anchor", r.stdout)
        self.assertIn(d66 + " is not in the contents", r.stdout)
        self.assertNotIn("src/a.cpp", r.stdout)  # it is defined, so citing it is no finding
        self.assertFinding({"paper/DEVIATIONS.md": deviations().replace('<a id="D20"></a>', '<a id="D2"></a>')},
                           "D20 has no anchor")

    def test_contents_must_list_every_entry_in_order(self):
        toc = lambda *ls: "".join("  - [%s](#%s)\n" % l for l in ls)
        self.assertFinding({"paper/DEVIATIONS.md": deviations(contents=toc(("D1. One", "D1"), ("D20. Three", "D20")))},
                           "D5b is not in the contents")
        self.assertFinding({"paper/DEVIATIONS.md": deviations(contents=toc(("D5b. Two", "D5b"), ("D1. One", "D1"),
                                                                          ("D20. Three", "D20")))},
                           "contents: not in the order of the entries")
        self.assertFinding({"paper/DEVIATIONS.md": deviations(contents=toc(("D1. One", "D1"), ("D5b. Two", "D5b"),
                                                                          ("D20. Old title", "D20")))},
                           "contents: D20's title is not its heading's")
        self.assertFinding({"paper/DEVIATIONS.md": deviations(contents=toc(("D1. One", "D1"), ("D5b. Two", "D5"),
                                                                          ("D20. Three", "D20")))},
                           "contents: D5b links to #D5, not #D5b")
        self.assertFinding({"paper/DEVIATIONS.md": deviations(contents=toc(("D1. One", "D1"), ("D5b. Two", "D5b"),
                                                                          ("D20. Three", "D20"), ("D9. Gone", "D9")))},
                           "contents: D9 is not an entry")
        self.assertFinding({"paper/DEVIATIONS.md": deviations(part2=[("D20", "Three", ""), ("D20", "Three", "")])},
                           "D20 is defined twice")

    def test_deviation_from_the_paper_states_paper_capsim_effect_and_test(self):
        for field in ("- **Paper**", "- **capsim**", "- **Measured effect**", "- **Test**"):
            body = "\n".join(l for l in PART1_BODY.splitlines() if not l.startswith(field))
            self.assertFinding({"paper/DEVIATIONS.md": deviations(part1=[("D1", "One", body),
                                                                         ("D5b", "Two", PART1_BODY)])},
                               "D1 (deviation from the paper) lacks " + Q + field + Q)
        no_file = PART1_BODY.replace(Q + "tests/a_test.cpp" + Q, "the unit tests")
        self.assertFinding({"paper/DEVIATIONS.md": deviations(part1=[("D1", "One", PART1_BODY),
                                                                     ("D5b", "Two", no_file)])},
                           "D5b: its **Test** names no " + Q + "tests/...")
        gone = PART1_BODY.replace("a_test.cpp", "gone_test.cpp")
        self.assertFinding({"paper/DEVIATIONS.md": deviations(part1=[("D1", "One", gone), ("D5b", "Two", PART1_BODY)])},
                           "paper/DEVIATIONS.md:", "no such file: tests/gone_test.cpp")
        # part 2 needs none of them
        self.assertClean({"paper/DEVIATIONS.md": deviations(part2=[("D20", "Three", "Only words.")])})

    def test_bare_path_in_markdown(self):
        self.assertFinding({"docs/a.md": "as docs/gone.md and scripts/tool.py say\n"},
                           "docs/a.md:1: no such file: docs/gone.md")
        self.assertClean({"docs/a.md": "as docs/guide.md, scripts/tool.py, kb/dL and out/run.h5 say\n",
                          "scripts/x.py": "FIXTURE = 'docs/made_up.md'  # a string of code, not a citation\n"})

    def test_bare_path_in_a_comment(self):
        self.assertFinding({"src/app/main.cpp": "", "paper/scripts/a.py": "x = 1  # as src/app/gone.cpp does\n"},
                           "paper/scripts/a.py:1: no such file: src/app/gone.cpp")
        self.assertFinding({"src/a.cpp": "int x;  // see docs/gone.md\n"}, "src/a.cpp:1: no such file: docs/gone.md")
        self.assertFinding({"tests/CMakeLists.txt": "# runs scripts/gone.py\n"}, "no such file: scripts/gone.py")
        self.assertFinding({"scripts/run": "#!/bin/sh\nexec x  # scripts/gone.sh\n"}, "scripts/run:2: no such file")
        # a string of code is not a citation; a path relative to paper/ from paper/scripts/ is found
        self.assertClean({"paper/scripts/tool.py": "",
                          "paper/scripts/a.py": "F = 'docs/made_up.md#x'  # scripts/tool.py\n",
                          "src/a.cpp": '#include "src/gone.hpp"\nconst char* s = "// docs/made_up.md";\n'})

    def test_link_fragment_names_a_heading_or_an_id(self):
        files = {"docs/guide.md": "# The guide\n## Step 2: build it\n<a id=\"D20\"></a>\n### D20. A note\n"}
        self.assertClean(dict(files, **{"docs/a.md": "[a](guide.md#step-2-build-it), [b](guide.md#D20), "
                                                      "[c](guide.md#d20-a-note), [d](#top)\n# Top\n"}))
        self.assertFinding(dict(files, **{"docs/a.md": "[a](guide.md#step-3)\n"}),
                           "docs/a.md:1: no anchor #step-3 in docs/guide.md")
        self.assertFinding({"docs/a.md": "# A\n[self](#b)\n"}, "docs/a.md:2: no anchor #b in docs/a.md")


class RealTree(unittest.TestCase):
    def test_repository_stands_alone(self):
        r = check(ROOT)
        self.assertEqual(r.returncode, 0, "\n" + r.stdout + r.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)

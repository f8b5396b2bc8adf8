#!/usr/bin/python3
"""scripts/dist on a made-up git checkout: the archive holds HEAD's files (and no untracked one) under
capsim-VERSION/, the .sha256 file is the archive's sha256 (also by `sha256sum -c`), the deposit's
metadata has its fields from CITATION.cff and the commit; a tree with uncommitted changes, tracked or
untracked, is refused and nothing is written; a CITATION.cff version other than CMakeLists.txt's is
refused. Its CITATION.cff reader agrees with python3-yaml on the real CITATION.cff."""
import hashlib
import importlib.machinery
import importlib.util
import json
import os
import shutil
import subprocess
import sys
import tarfile
import tempfile
import unittest

import yaml

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
DIST = os.path.join(ROOT, "scripts", "dist")


def git(d, *args):
    subprocess.run(["git", "-C", d, *args], check=True, capture_output=True,
                   env=dict(os.environ, GIT_AUTHOR_NAME="t", GIT_AUTHOR_EMAIL="t@t", GIT_COMMITTER_NAME="t",
                            GIT_COMMITTER_EMAIL="t@t"))


def checkout(version="9.8.7"):
    d = tempfile.mkdtemp()
    with open(os.path.join(ROOT, "CITATION.cff"), encoding="utf-8") as f:
        cff = f.read()
    cff = cff.replace(f"version: {yaml.safe_load(cff)['version']}", f"version: {version}", 1)
    files = {"CMakeLists.txt": "project(capsim VERSION 9.8.7 LANGUAGES CXX)\n", "CITATION.cff": cff,
             "src/a.cpp": "int main() {}\n", ".gitignore": "build/\n"}
    for path, text in files.items():
        os.makedirs(os.path.join(d, os.path.dirname(path)), exist_ok=True)
        with open(os.path.join(d, path), "w", encoding="utf-8") as f:
            f.write(text)
    git(d, "init", "-q")
    git(d, "add", ".")
    git(d, "commit", "-qm", "one")
    os.makedirs(os.path.join(d, "build"))
    with open(os.path.join(d, "build", "ignored.o"), "w") as f:
        f.write("x")  # ignored: neither refused nor archived
    return d


def dist(d, out):
    return subprocess.run([sys.executable, "-B", DIST, "--root", d, "--out", out], capture_output=True, text=True)


class MadeUpCheckout(unittest.TestCase):
    def test_archive_sha256_and_metadata(self):
        d, out = checkout(), tempfile.mkdtemp()
        r = dist(d, out)
        self.assertEqual(r.returncode, 0, r.stderr)
        archive = os.path.join(out, "capsim-9.8.7.tar.gz")
        with tarfile.open(archive) as t:
            names = t.getnames()
        self.assertIn("capsim-9.8.7/src/a.cpp", names)
        self.assertIn("capsim-9.8.7/CITATION.cff", names)
        self.assertFalse([n for n in names if "ignored.o" in n])
        with open(archive, "rb") as f:
            sha = hashlib.sha256(f.read()).hexdigest()
        with open(archive + ".sha256") as f:
            self.assertEqual(f.read(), f"{sha}  capsim-9.8.7.tar.gz\n")
        self.assertEqual(subprocess.run(["sha256sum", "-c", "capsim-9.8.7.tar.gz.sha256"], cwd=out,
                                        capture_output=True).returncode, 0)
        with open(os.path.join(out, "capsim-9.8.7.deposit.json")) as f:
            meta = json.load(f)
        head = subprocess.run(["git", "-C", d, "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()
        with open(os.path.join(d, "CITATION.cff")) as f:
            cff = yaml.safe_load(f)
        self.assertEqual(meta["commit"], head)
        self.assertEqual(meta["version"], "9.8.7")
        self.assertEqual(meta["title"], cff["title"])
        self.assertEqual(meta["license"], cff["license"])
        self.assertEqual(meta["publication_date"], str(cff["date-released"]))
        self.assertEqual([c["name"] for c in meta["creators"]], [a["name"] for a in cff["authors"]])
        self.assertEqual(meta["files"], [{"name": "capsim-9.8.7.tar.gz", "size": os.path.getsize(archive),
                                          "sha256": sha}])
        self.assertEqual(meta["related_identifiers"][0]["identifier"], cff["references"][0]["doi"])
        self.assertEqual(meta["repository"], cff.get("repository-code"))
        self.assertTrue(meta["description"] and meta["keywords"])
        # the same commit gives the same archive, byte for byte
        out2 = tempfile.mkdtemp()
        self.assertEqual(dist(d, out2).returncode, 0)
        with open(os.path.join(out2, "capsim-9.8.7.tar.gz"), "rb") as f:
            self.assertEqual(hashlib.sha256(f.read()).hexdigest(), sha)

    def test_dirty_tree_refused(self):
        for change in ("tracked", "untracked"):
            d, out = checkout(), os.path.join(tempfile.mkdtemp(), "out")
            path = os.path.join(d, "src", "a.cpp" if change == "tracked" else "b.cpp")
            with open(path, "a") as f:
                f.write("// edit\n")
            r = dist(d, out)
            self.assertEqual(r.returncode, 1, change)
            self.assertIn("changes that are not committed", r.stderr)
            self.assertFalse(os.path.exists(out), change)

    def test_version_mismatch_refused(self):
        d = checkout(version="1.2.3")
        r = dist(d, tempfile.mkdtemp())
        self.assertEqual(r.returncode, 1)
        self.assertIn("is not CMakeLists.txt's 9.8.7", r.stderr)

    def test_not_a_checkout(self):
        d = tempfile.mkdtemp()
        shutil.copy(os.path.join(ROOT, "CITATION.cff"), d)
        r = dist(d, tempfile.mkdtemp())
        self.assertEqual(r.returncode, 2)


class CitationReader(unittest.TestCase):
    def test_agrees_with_yaml_on_the_real_file(self):
        loader = importlib.machinery.SourceFileLoader("dist_script", DIST)
        spec = importlib.util.spec_from_loader("dist_script", loader)
        mod = importlib.util.module_from_spec(spec)
        loader.exec_module(mod)
        path = os.path.join(ROOT, "CITATION.cff")
        mine = mod.read_cff(path)
        with open(path) as f:
            ref = yaml.safe_load(f)
        for key, value in ref.items():
            if key == "references":
                continue  # nested: read by the DOI pattern
            self.assertEqual(mine.get(key), value if not hasattr(value, "isoformat") else value.isoformat(), key)


if __name__ == "__main__":
    unittest.main()

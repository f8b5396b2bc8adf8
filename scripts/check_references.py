#!/usr/bin/python3
"""Check that the repository's text stands alone: every cited deviation
(D1, D5b, ...) is an entry of paper/DEVIATIONS.md, nothing cites notes or
trackers outside the repository, no path of one machine (an absolute path
under /home, /work, /root or /Users), every repository path named in the text
exists, and paper/DEVIATIONS.md is in order (its contents list every entry).

  scripts/check_references.py [ROOT]

ROOT defaults to the repository this script is in. The files checked are
the tracked ones (`git ls-files`; all files when ROOT is not a git
checkout) ending in .md, .md.in, .py, .tsv, .cpp, .hpp, .ini, .cmake, .txt,
.json, .sh or .cff, named Makefile, or starting with #! (the scripts without
an ending). Paths are checked in backticks, as bare words in Markdown and in
comments (Python's by its tokenizer, C++'s after //, the others' after #), and
in Markdown as link targets (relative to the file's folder), a link's
#fragment against the target's headings and explicit ids. A
path counts as a repository path when its first component is a top-level
folder of ROOT; a path that ROOT's .gitignore matches is a generated output
(paper/REPORT.md, out/...) and is not required to exist. Upper-case
components (OUTDIR, MODE), `*` and `{a,b}` stand for any name.

paper/DEVIATIONS.md: an entry is a heading `### D<n>. Title` with
`<a id="D<n>"></a>` on the line before, under one of its `## Part` headings;
its `## Contents` lists every entry as `- [D<n>. Title](#D<n>)`, in the
order of the file, with the heading's title; each entry of the part on
deviations from the paper states **Paper**, **capsim**, **Measured effect**
and **Test**, the test naming a file in backticks.

Prints one line per finding (file:line: what) and exits 1 if there is any.
"""
import fnmatch
import io
import itertools
import os
import re
import subprocess
import sys
import tokenize

TEXT_ENDINGS = (".md", ".md.in", ".py", ".tsv", ".cpp", ".hpp", ".ini", ".cmake", ".txt", ".json", ".sh", ".cff")
TEXT_NAMES = ("Makefile",)
SKIP_DIRS = {".git", "__pycache__"}

DEVIATIONS = "paper/DEVIATIONS.md"
DEVIATION_HEADING = re.compile(r"^(#{2,3}) (D\d+[a-z]?)\. *(.*)$")
ANCHOR = re.compile(r'^<a id="(D\d+[a-z]?)"></a>$')
CONTENTS_LINE = re.compile(r"^\s*- \[(D\d+[a-z]?)\. (.*)\]\(#([^)]*)\)\s*$")
DEVIATIONS_PART = "## Part 1."  # the part whose entries must state the paper's words, effect and test
PART1_FIELDS = ("- **Paper**", "- **capsim**", "- **Measured effect**", "- **Test**")
DEVIATION_CITE = re.compile(r"(?<![\w/.-])(D\d+[a-z]?)\b")
# Notes kept outside the repository, and tracker numbers a reader cannot open; assembled so that this file
# does not cite them itself.
OUTSIDE = [(re.compile(re.escape("MODEL" + "_NOTES")), "cites notes outside the repository"),
           (re.compile(re.escape(".." + "/shared/")), "cites a folder outside the repository"),
           (re.compile(r"\b[Ii]ssues? #?\d+\b|(?<![\w&])#\d{1,3}\b(?![\w-])"), "cites a tracker number"),
           (re.compile(r"(?<![\w.~-])/(?:work|home|root|Users)/[\w.-]+"), "names a path of one machine")]
BACKTICKS = re.compile(r"`([^`\n]+)`")
MD_LINK = re.compile(r"\]\(([^)\s]+)\)")
PATH_TOKEN = re.compile(r"[A-Za-z0-9_.{},*+-]+(?:/[A-Za-z0-9_.{},*+-]*)+")
# A bare path: a top-level folder and a file name with an ending (`paper/DEVIATIONS.md`, docs/model.md),
# outside backticks and links; folders alone (src/io/) are too often words ("kb/dL") to check bare.
BARE_PATH = re.compile(r"(?<![\w./~$-])((?:[A-Za-z0-9_.{},*+-]+/)+[A-Za-z0-9_{},*+-]+"
                       r"\.[a-z][a-z0-9]{0,4}(?:\.in)?)(?![\w/])")
PLACEHOLDER = re.compile(r"^[A-Z][A-Z0-9_]*(?=\.|$)")  # OUTDIR, MODE, NAME.png


def tracked_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z"], capture_output=True, check=True).stdout
        files = [f for f in out.decode().split("\0") if f]
        if files:
            return files
    except (OSError, subprocess.CalledProcessError):
        pass
    files = []
    for d, subdirs, names in os.walk(root):
        subdirs[:] = [s for s in subdirs if s not in SKIP_DIRS]
        files += [os.path.relpath(os.path.join(d, n), root) for n in names]
    return files


def is_text(root, path):
    if path.endswith(TEXT_ENDINGS) or os.path.basename(path) in TEXT_NAMES:
        return True
    if "." in os.path.basename(path):
        return False
    try:  # a script without an ending
        with open(os.path.join(root, path), "rb") as f:
            return f.read(2) == b"#!"
    except OSError:
        return False


def deviation_entries(text):
    """(line, level, id, title) of every entry heading of paper/DEVIATIONS.md."""
    for lineno, line in enumerate(text.splitlines(), 1):
        m = DEVIATION_HEADING.match(line)
        if m:
            yield lineno, m.group(1), m.group(2), m.group(3).strip()


def check_deviations(text):
    """Findings on the form of paper/DEVIATIONS.md: anchors, parts, contents, the fields of part 1."""
    lines = text.splitlines()
    found = []
    entries = list(deviation_entries(text))
    at = lambda n, what: found.append("%s:%d: %s" % (DEVIATIONS, n, what))
    seen = {}
    for n, level, d, title in entries:
        if d in seen:
            at(n, "%s is defined twice (first on line %d)" % (d, seen[d]))
        seen.setdefault(d, n)
        if level != "###":
            at(n, "%s: an entry is a `### %s. Title` heading under a part" % (d, d))
        before = next((lines[i].strip() for i in range(n - 2, -1, -1) if lines[i].strip()), "")
        m = ANCHOR.match(before)
        if not m or m.group(1) != d:
            at(n, '%s has no anchor: put `<a id="%s"></a>` on the line above its heading' % (d, d))
        if not any(l.startswith("## Part ") for l in lines[: n - 1]):
            at(n, "%s is not under a `## Part` heading" % d)
    # the contents: from "## Contents" to the next "## " heading
    start = next((i for i, l in enumerate(lines) if l.strip() == "## Contents"), None)
    if start is None:
        at(1, "no `## Contents` section")
        return found
    end = next((i for i in range(start + 1, len(lines)) if lines[i].startswith("## ")), len(lines))
    listed = []
    for i in range(start + 1, end):
        m = CONTENTS_LINE.match(lines[i])
        if not m:
            continue
        d, title, frag = m.groups()
        listed.append(d)
        if frag != d:
            at(i + 1, "contents: %s links to #%s, not #%s" % (d, frag, d))
        if d not in seen:
            at(i + 1, "contents: %s is not an entry" % d)
            continue
        heading = next(e for e in entries if e[2] == d)
        if title != heading[3]:
            at(i + 1, "contents: %s's title is not its heading's (%r)" % (d, heading[3]))
    for n, _, d, title in entries:
        if d not in listed:
            at(n, "%s is not in the contents: add `- [%s. %s](#%s)` under its part" % (d, d, title, d))
    order = [e[2] for e in entries if e[2] in listed]
    if [d for d in listed if d in seen] != order:
        at(start + 1, "contents: not in the order of the entries (%s)" % ", ".join(order))
    # part 1: the paper's words, what capsim does, the measured effect, the test
    p1 = next((i for i, l in enumerate(lines) if l.startswith(DEVIATIONS_PART)), None)
    p2 = next((i for i in range((p1 or 0) + 1, len(lines)) if lines[i].startswith("## ")), len(lines))
    if p1 is None:
        at(1, "no `%s` part" % DEVIATIONS_PART)
        return found
    starts = [e for e in entries if p1 < e[0] - 1 < p2]
    for k, (n, _, d, _) in enumerate(starts):
        stop = starts[k + 1][0] - 1 if k + 1 < len(starts) else p2
        body = lines[n:stop]
        for field in PART1_FIELDS:
            if not any(l.startswith(field) for l in body):
                at(n, "%s (deviation from the paper) lacks `%s`" % (d, field))
        j = next((j for j, l in enumerate(body) if l.startswith("- **Test**")), None)
        if j is not None:
            field = [body[j]] + list(itertools.takewhile(lambda l: l.startswith("  "), body[j + 1:]))
            if not re.search(r"`tests/[^`]+`", " ".join(field)):
                at(n, "%s: its **Test** names no `tests/...` file" % d)
    return found


def slug(heading):
    """The anchor GitHub gives a Markdown heading."""
    s = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return s.replace(" ", "-")


def anchors(path):
    """Fragments a link into the Markdown file at path may name: heading slugs and explicit ids."""
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except (OSError, UnicodeDecodeError):
        return None
    out = set(re.findall(r'<a (?:id|name)="([^"]+)"', text))
    counts = {}
    for m in re.finditer(r"^#{1,6} +(.*?) *#*$", text, re.M):
        s = slug(m.group(1))
        out.add(s if s not in counts else "%s-%d" % (s, counts[s]))
        counts[s] = counts.get(s, 0) + 1
    return out


def ignore_patterns(root):
    try:
        with open(os.path.join(root, ".gitignore")) as f:
            return [l.strip() for l in f if l.strip() and not l.startswith("#")]
    except OSError:
        return []


def ignored(path, patterns):
    """A path under a .gitignore pattern: a generated output, not required to exist."""
    parts = path.strip("/").split("/")
    for pat in patterns:
        anchored = "/" in pat.rstrip("/")
        p = pat.strip("/")
        for i in range(len(parts)):
            prefix = "/".join(parts[: i + 1])
            if fnmatch.fnmatch(prefix, p) or (not anchored and fnmatch.fnmatch(parts[i], p)):
                return True
    return False


def expand_braces(s):
    m = re.search(r"\{([^{}]*)\}", s)
    if not m:
        return [s]
    return [x for alt in m.group(1).split(",") for x in expand_braces(s[: m.start()] + alt + s[m.end():])]


def exists(root, path, all_paths):
    """path (relative to root) names files or folders of the tree: each of its {a,b} alternatives, a
    placeholder or * matching at least one name."""
    return all(_exists_one(root, c, all_paths) for c in expand_braces(path))


def _exists_one(root, path, all_paths):
    parts = [PLACEHOLDER.sub("*", c) for c in path.strip("/").split("/") if c not in ("", ".")]
    pattern = "/".join(parts)
    if not any(ch in pattern for ch in "*?["):
        return os.path.exists(os.path.join(root, pattern))
    return any(fnmatch.fnmatch(p, pattern) or fnmatch.fnmatch(p, pattern + "/*") for p in all_paths)


def comments(text, path):
    """(line, text) of the comments of a source file: Python's by its tokenizer, C++'s from //, the
    others' from a # that starts the line or follows a blank; none for Markdown and JSON."""
    if path.endswith(".py") or (not os.path.basename(path).count(".") and text.startswith("#!")
                                and "python" in text.split("\n", 1)[0]):
        try:
            for tok in tokenize.generate_tokens(io.StringIO(text).readline):
                if tok.type == tokenize.COMMENT:
                    yield tok.start[0], tok.string
        except (tokenize.TokenError, SyntaxError):
            pass
        return
    if path.endswith((".md", ".md.in", ".json")):
        return
    cxx = path.endswith((".cpp", ".hpp", ".hpp.in"))
    for lineno, line in enumerate(text.splitlines(), 1):
        start = cxx_comment_start(line) if cxx else next((m.end() for m in [re.search(r"(?:^|\s)#", line)] if m),
                                                          None)
        if start is not None:
            yield lineno, line[start:]


def cxx_comment_start(line):
    """Where the // comment of a C++ line starts (after the //), outside string and character literals."""
    quote, i = None, 0
    while i < len(line):
        ch = line[i]
        if quote:
            if ch == "\\":
                i += 1
            elif ch == quote:
                quote = None
        elif ch in "\"'":
            quote = ch
        elif line.startswith("//", i):
            return i + 2
        i += 1
    return None


def path_candidates(text, markdown):
    """(line, token, kind) for every path-like token: in backticks ("code"), and in Markdown only a bare
    word ("bare") or a link target ("link", with its #fragment)."""
    for lineno, line in enumerate(text.splitlines(), 1):
        quoted = BACKTICKS.findall(line)
        for q in quoted:
            for tok in PATH_TOKEN.findall(q):
                yield lineno, tok, "code"
        links = MD_LINK.findall(line) if markdown else []
        for target in links:
            if "://" not in target and not target.startswith("mailto:"):
                yield lineno, target, "link"
        for tok in BARE_PATH.findall(MD_LINK.sub("]", BACKTICKS.sub(" ", line))) if markdown else ():
            yield lineno, tok, "bare"


def check(root):
    root = os.path.abspath(root)
    files = tracked_files(root)
    all_paths = set(files)
    for f in files:  # folders too, for paths like `src/io/` or `tests/*.py`
        parts = f.split("/")
        all_paths.update("/".join(parts[:i]) for i in range(1, len(parts)))
    top_dirs = {f.split("/")[0] for f in files if "/" in f}
    patterns = ignore_patterns(root)
    findings = []
    try:
        with open(os.path.join(root, DEVIATIONS), encoding="utf-8") as fh:
            deviations = fh.read()
        defined = {d for _, _, d, _ in deviation_entries(deviations)}
        findings += check_deviations(deviations)
    except OSError:
        defined = set()
    anchor_cache = {}
    for f in sorted(files):
        if not is_text(root, f):
            continue
        try:
            with open(os.path.join(root, f), encoding="utf-8") as fh:
                text = fh.read()
        except (OSError, UnicodeDecodeError):
            continue
        for lineno, line in enumerate(text.splitlines(), 1):
            for m in DEVIATION_CITE.finditer(line):
                if m.group(1) not in defined:
                    findings.append("%s:%d: %s is not an entry of paper/DEVIATIONS.md" % (f, lineno, m.group(1)))
            for rx, what in OUTSIDE:
                for m in rx.finditer(line):
                    findings.append("%s:%d: %s (%r)" % (f, lineno, what, m.group(0)))
        here = os.path.dirname(f)
        markdown = f.endswith((".md", ".md.in"))
        candidates = list(path_candidates(text, markdown))
        candidates += [(lineno, tok, "bare") for lineno, c in comments(text, f)
                       for tok in BARE_PATH.findall(BACKTICKS.sub(" ", c))]
        for lineno, tok, kind in candidates:
            frag = None
            if kind == "link":
                tok, _, frag = tok.partition("#")
                if not tok:  # a link within the file
                    tok = os.path.basename(f)
            tok = tok.rstrip(".,;:)")
            if tok.startswith("./"):
                tok = tok[2:]
            rel_here = os.path.normpath(os.path.join(here, tok)) if here else tok
            first = tok.split("/")[0]
            if kind == "link":
                target = next((p for p in (rel_here, tok) if exists(root, p, all_paths)), None)
                if target is None:
                    if rel_here.startswith(".."):
                        findings.append("%s:%d: link leaves the repository: %s" % (f, lineno, tok))
                    elif not ignored(rel_here, patterns):
                        findings.append("%s:%d: no such file: %s" % (f, lineno, tok))
                    continue
                if frag and target.endswith(".md"):
                    if target not in anchor_cache:
                        anchor_cache[target] = anchors(os.path.join(root, target))
                    known = anchor_cache[target]
                    if known is not None and frag not in known:
                        findings.append("%s:%d: no anchor #%s in %s" % (f, lineno, frag, target))
            elif first in top_dirs and "/" in tok:
                # from the root, or from the file's folder or the one above it (paper/scripts/ name their
                # neighbours as paper/Makefile does, relative to paper/)
                bases = {"", here, os.path.dirname(here)}
                if any(exists(root, os.path.normpath(os.path.join(b, tok)), all_paths) for b in bases) \
                        or ignored(tok, patterns):
                    continue
                findings.append("%s:%d: no such file: %s" % (f, lineno, tok))
    return findings


def main(argv):
    root = argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    findings = check(root)
    for line in findings:
        print(line)
    if findings:
        print("check_references: %d finding(s)" % len(findings), file=sys.stderr)
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

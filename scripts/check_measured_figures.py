#!/usr/bin/python3
"""Check that every figure of time or speed in README.md, ARTIFACT.md and docs/*.md comes from
docs/measured.json.

  scripts/check_measured_figures.py [--root ROOT] [--measured FILE] [--pending FILE] [--update-pending]

A figure is a number with a unit of computing time or speed (s, min, h, CPU s, ms/step,
particle-steps/s, ...; a range "15-145 s" is one figure) or a speed-up written "4.9x". It is
sourced when an HTML comment right after it names its entry:

    the QUICK stage took 6.7 min<!-- m:quick_stage.wall_s -->
    single runs took 15-145 s<!-- m:runs.quick.empty-shell.wall_s m:runs.quick.grid-kb14-rmax1.03.wall_s -->

(one key per number of the figure). The written number, in its unit, must equal the entry's value
rounded to as many decimals as it is written with; "about", "~" or "." do not loosen that. A number
that is a setting, not a measurement (a progress line every 10 s, a time limit), is marked
<!-- m:setting -->, and one that only looks like a time (a length w = 2 h) <!-- m:not-time -->.
Numbers written in scientific notation (dt = 1e-10 s) are simulated time, not computing time, and are
not figures here.

Documents not yet converted are listed in the pending file (tests/measured_figures_pending.tsv:
document, count of unsourced figures allowed); the count may only fall, and README.md and ARTIFACT.md
are never pending. --update-pending rewrites that file with today's counts (after removing or sourcing
figures). Prints one line per finding (file:line: what) and exits 1 if there is any.
"""
import argparse
import json
import os
import re
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
NEVER_PENDING = ("README.md", "ARTIFACT.md")

NUM = r"\d(?:[\d,]*\d)?(?:\.\d+)?"
# Longest units first, so "CPU s" is not read as "CPU" + "s" and "min" not as "m".
UNIT = (r"ms/step|us/step|s/step|particle-steps/s|steps/s|CPU hours?|CPU minutes?|CPU s|"
        r"s of CPU|seconds|second|minutes|minute|min|hours|hour|ms|s|h")
FIGURE = re.compile(
    r"(?<![\w.,/-])(?<!e-)(?P<a>" + NUM + r")(?:\s?(?:-|to)\s?(?P<b>" + NUM + r"))?"
    r"(?:(?:\s|&nbsp;)?(?P<unit>" + UNIT + r")\b|(?P<x>x)(?=[\s,;.)]|$))")
MARKER = re.compile(r"\s*(?:\*\*)?\s*<!--\s*(?P<body>m:[^>]*?)\s*-->")
SECONDS = {"s": 1, "second": 1, "seconds": 1, "CPU s": 1, "s of CPU": 1, "ms": 1e-3,
           "min": 60, "minute": 60, "minutes": 60, "CPU minutes": 60, "CPU minute": 60,
           "h": 3600, "hour": 3600, "hours": 3600, "CPU hours": 3600, "CPU hour": 3600}


def documents(root):
    docs = [d for d in NEVER_PENDING if os.path.exists(os.path.join(root, d))]
    folder = os.path.join(root, "docs")
    if os.path.isdir(folder):
        docs += sorted("docs/" + n for n in os.listdir(folder) if n.endswith(".md"))
    return docs


def decimals(text):
    return len(text.split(".", 1)[1]) if "." in text else 0


def number(text):
    return float(text.replace(",", ""))


def in_unit(entry, unit):
    """The entry's value in the unit the document writes, or None when the units do not convert."""
    value, eunit = entry["value"], entry["unit"]
    if unit is None:  # a speed-up "4.9x": a ratio entry
        return value if eunit == "x" else None
    if eunit == "s" and unit in SECONDS:
        return value / SECONDS[unit]
    return value if unit == eunit else None


def check_figure(fig, keys, figures):
    """Findings for one marked figure: the keys exist and each number equals its entry as written."""
    texts = [fig.group("a")] + ([fig.group("b")] if fig.group("b") else [])
    unit = fig.group("unit")
    if len(keys) != len(texts):
        return [f"{fig.group(0)!r}: {len(texts)} number(s) but {len(keys)} key(s) in its marker"]
    found = []
    for text, key in zip(texts, keys):
        entry = figures.get(key)
        if entry is None:
            found.append(f"{fig.group(0)!r}: {key} is not in measured.json")
            continue
        value = in_unit(entry, unit)
        if value is None:
            found.append(f"{fig.group(0)!r}: {key} is in {entry['unit']}, the text in {unit or 'x'}")
        elif round(value, decimals(text)) != number(text):
            found.append(f"{fig.group(0)!r}: measured.json has {key} = {entry['value']} {entry['unit']}"
                         f" ({round(value, decimals(text))} {unit or 'x'} as written)")
    return found


def strip_other_comments(line):
    """Blanks out HTML comments that are not markers, keeping the columns."""
    return re.sub(r"<!--(?!\s*m:).*?-->", lambda m: " " * len(m.group(0)), line)


def check_document(path, figures):
    """(findings as (line, what), count of unsourced figures) of one document."""
    findings, unsourced = [], 0
    in_comment = False
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    for n, raw in enumerate(lines, 1):
        line = raw
        if in_comment:  # inside a multi-line HTML comment
            if "-->" not in line:
                continue
            line, in_comment = " " * (line.index("-->") + 3) + line[line.index("-->") + 3:], False
        line = strip_other_comments(line)
        if "<!--" in line and "-->" not in line[line.index("<!--"):]:
            line, in_comment = line[:line.index("<!--")], True
        for fig in FIGURE.finditer(line):
            marker = MARKER.match(line, fig.end())
            if marker is None:
                unsourced += 1
                findings.append((n, f"figure {fig.group(0)!r} has no <!-- m:KEY --> from measured.json"))
                continue
            keys = marker.group("body").split()
            if keys in (["m:setting"], ["m:not-time"]):
                continue
            if not all(k.startswith("m:") for k in keys):
                findings.append((n, f"marker {marker.group(0).strip()!r}: every key starts with m:"))
                continue
            findings += [(n, what) for what in check_figure(fig, [k[2:] for k in keys], figures)]
        for marker in MARKER.finditer(line):  # a marker must follow a figure
            before = line[:marker.start()]
            if not any(f.end() == len(before.rstrip().rstrip("*").rstrip()) or f.end() == len(before)
                       for f in FIGURE.finditer(before)):
                findings.append((n, f"marker {marker.group(0).strip()!r} follows no figure"))
    return findings, unsourced


def read_pending(path):
    pending = {}
    if path and os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            for line in f:
                if line.strip() and not line.startswith("#"):
                    doc, count = line.rstrip("\n").split("\t")
                    pending[doc] = int(count)
    return pending


def write_pending(path, counts):
    with open(path, "w", encoding="utf-8") as f:
        f.write("# document\tunsourced figures of time or speed still allowed (may only fall; "
                "scripts/check_measured_figures.py --update-pending)\n")
        for doc, count in sorted(counts.items()):
            if count:
                f.write(f"{doc}\t{count}\n")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--root", default=ROOT)
    p.add_argument("--measured", help="default: ROOT/docs/measured.json")
    p.add_argument("--pending", help="default: ROOT/tests/measured_figures_pending.tsv")
    p.add_argument("--update-pending", action="store_true")
    a = p.parse_args()
    measured_path = a.measured or os.path.join(a.root, "docs", "measured.json")
    pending_path = a.pending or os.path.join(a.root, "tests", "measured_figures_pending.tsv")
    try:
        with open(measured_path, encoding="utf-8") as f:
            figures = json.load(f)["figures"]
    except (OSError, ValueError, KeyError) as e:
        print(f"{measured_path}: not a measurement file: {e}")
        return 1
    pending = read_pending(pending_path)
    bad, counts = 0, {}
    for doc in documents(a.root):
        findings, counts[doc] = check_document(os.path.join(a.root, doc), figures)
        allowed = 0 if doc in NEVER_PENDING else pending.get(doc, 0)
        marked_wrong = [f for f in findings if "has no <!-- m:KEY" not in f[1]]
        unsourced = [f for f in findings if "has no <!-- m:KEY" in f[1]]
        for n, what in marked_wrong:
            print(f"{doc}:{n}: {what}")
            bad += 1
        if counts[doc] > allowed:
            for n, what in unsourced:
                print(f"{doc}:{n}: {what}")
            print(f"{doc}: {counts[doc]} unsourced figure(s), {allowed} allowed")
            bad += 1
    if a.update_pending:
        write_pending(pending_path, {d: c for d, c in counts.items() if d not in NEVER_PENDING})
    elif any(counts.get(d, 0) < c for d, c in pending.items()):
        for d, c in pending.items():
            if counts.get(d, 0) < c:
                print(f"{d}: {counts.get(d, 0)} unsourced figure(s) now, the pending file allows {c}: "
                      "lower it (--update-pending)")
        bad += 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

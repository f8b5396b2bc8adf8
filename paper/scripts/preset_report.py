"""The report's section on the best-reading preset (scenes/PRESET/): its
claims beside the literal reading's, claim by claim, and its grid outputs
(fig4, fig7, fig8, release, table 2). Used by report.py."""
import json
import os

import capsim_runs as cr
import tables as tb

PRESET_FIGS = [("fig4", "Force against displacement, filled and empty (cf. the paper's Fig. 4)."),
               ("fig7", "Force curves of the 3 x 3 grid (cf. the paper's Fig. 7)."),
               ("fig8", "Top views of the grid at the end of the run (cf. the paper's Fig. 8)."),
               ("release", "Liquid release of the grid runs (beyond the paper).")]


def load_claims(figdir, mode):
    path = os.path.join(figdir, "claims.json")
    with open(path) as f:
        cj = json.load(f)
    if cj["mode"] != mode:
        cr.die("%s is for mode %s, not %s" % (path, cj["mode"], mode))
    return cj["claims"]


def study_best(figdir):
    """The readings study's best reading, or None when the study has not been made."""
    path = os.path.join(figdir, "readings.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)["best"]


def label_of(preset):
    import readings
    return readings.reading(preset)["label"]


def npass(res):
    return sum(r["result"] == "pass" for r in res)


def side_by_side(literal, best, preset):
    by_id = {r["claim"]: r for r in best}
    rows = [["**%s** %s" % (r["claim"], r["statement"]), r["paper"], r["capsim"], verdict(r),
             by_id[r["claim"]]["capsim"], verdict(by_id[r["claim"]])] for r in literal]
    return tb.markdown_table(["claim", "paper", "literal: capsim", "literal", "%s: capsim" % preset, preset], rows)


def verdict(r):
    return "pass" if r["result"] == "pass" else "**FAIL**"


def summary_line(a, literal):
    best = load_claims(a.preset_figdir, a.mode)
    return ("- The preset, the best reading of the fluid and the drive (block 0 of the readings study), `%s` (%s; "
            "scene files `paper/scenes/%s/`): **%d of %d claims "
            "pass**, against %d of %d under the literal reading; side by side below (\"The best reading beside "
            "the literal one\")." % (a.preset, label_of(a.preset), a.preset, npass(best), len(best),
                                     npass(literal), len(literal)))


def preset_section(a, literal, read_md):
    best = load_claims(a.preset_figdir, a.mode)
    L = ["## The best reading beside the literal one", ""]
    found = study_best(a.figdir)
    L.append("The preset `%s` (%s) is the reading that the readings study ranks first by its rule, fixed before "
             "the runs (most claims, then the smallest C1-C4 error; \"Which reading reproduces the paper\" below). "
             "Its scene files are `paper/scenes/%s/`: the literal ones with `paper/readings.tsv`'s overrides "
             "written in (`paper/scripts/preset_scenes.py`); its runs are `paper/%s/`. Nothing in it is fitted "
             "to the paper's numbers: it is one of the stated readings." % (a.preset, label_of(a.preset), a.preset,
                                                                             a.preset_runs))
    if found is not None and found != a.preset:
        L += ["", "**Note:** the readings study made for this report ranks `%s` first, not the preset `%s`: the "
              "preset (paper/Makefile PRESET) is out of date with the runs." % (found, a.preset)]
    elif found is None:
        L += ["", "(The readings study was not made for this report, so the ranking is not re-checked here: "
              "`make -C paper%s readings`.)" % (" QUICK=1" if a.mode == "quick" else "")]
    L += ["", "**Literal: %d of %d claims pass; %s: %d of %d.**" % (npass(literal), len(literal), a.preset,
                                                                  npass(best), len(best)), ""]
    L += side_by_side(literal, best, a.preset)
    L.append("")
    for fig, caption in PRESET_FIGS:
        L += ["### %s under %s" % (fig.replace("fig", "Figure ") if fig != "release" else "Liquid release", a.preset),
              "", "![%s %s](%s/%s.png)" % (fig, a.preset, a.preset_figdir, fig), "",
              "%s PDF: `paper/%s/%s.pdf`." % (caption, a.preset_figdir, fig), ""]
    L += ["### Table 2 under %s" % a.preset, ""] + read_md(os.path.join(a.preset_figdir, "table2.md")) + [""]
    return L

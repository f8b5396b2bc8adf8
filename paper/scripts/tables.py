"""The one table writer of the paper stage: Markdown tables (for the report), TSV (read back by
reference_values.py and by people) and JSON, in the formats the scripts have always written.
Standard library only (map.py and the launcher run without numpy)."""
import json


def cell(text):
    """A Markdown table cell: pipes escaped."""
    return str(text).replace("|", "\\|")


def markdown_table(header, rows, align=None):
    """The lines of a Markdown table; align: one '---' / '---:' per column (default '---')."""
    align = align or ["---"] * len(header)
    lines = ["| " + " | ".join(map(cell, header)) + " |", "|" + "".join(a + "|" for a in align)]
    lines += ["| " + " | ".join(map(cell, row)) + " |" for row in rows]
    return lines


def tsv_cell(value):
    """A TSV cell: None empty, tabs (which would split the cell) as spaces."""
    return "" if value is None else str(value).replace("\t", " ")


def write_tsv(path, header, rows, comments=(), commented_header=True):
    """PATH: '# ' comment lines, the header (itself a '# ' comment unless commented_header is False;
    capsim_runs.read_tsv reads that form) and one line per row."""
    with open(path, "w") as f:
        for c in comments:
            f.write("# " + c + "\n")
        f.write(("# " if commented_header else "") + "\t".join(header) + "\n")
        for row in rows:
            f.write("\t".join(map(tsv_cell, row)) + "\n")


def write_text(path, lines):
    """PATH: the lines, each ended by a newline (a Markdown table with its notes)."""
    with open(path, "w") as f:
        f.write("".join(line + "\n" for line in lines))


def write_json(path, obj, sort_keys=False, final_newline=False):
    """PATH: OBJ as JSON indented by one space. The tables (claims.json, readings.json) have always
    ended without a newline, the values files (values.json, noise.json) with one, sorted by key."""
    with open(path, "w") as f:
        json.dump(obj, f, indent=1, sort_keys=sort_keys)
        if final_newline:
            f.write("\n")

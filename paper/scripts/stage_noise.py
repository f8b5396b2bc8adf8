#!/usr/bin/python3
"""The paper stage's noise floor at the paper's resolution (MODE/noise.json for `make -C paper compare`),
from the readings' twins (scripts/readings_noise.py) instead of two more stages (D61's QUICK method,
which at this resolution would cost two stages, about 3 CPU hours).

A value of values.json whose claim the twins decide (the literal reading's claims/CID/..., the preset's
PRESET/claims/CID/...) takes the twins' floor. Every other value (table 1 and 2, the grid's claims C5-C9)
must be equal: its runs have no twins, and the same binary at the same thread count gives the same bits
on any x86-64 machine; a rebuilt or changed binary may move them, and compare then says so.

usage: stage_noise.py --readings-noise READINGS-NOISE.json --values VALUES.json --preset P --out NOISE.json
"""
import argparse

import run_folder as rf
import tables as tb


def stage_floors(readings_floors, values, preset):
    """{value name: floor} for every value of values.json, and how many came from the twins."""
    out, from_twins = {}, 0
    for name in values:
        key = ("literal/" + name) if name.startswith("claims/") else name if name.startswith(preset + "/claims/") \
            else None
        fl = readings_floors.get(key) if key else None
        if fl is None:
            out[name] = {"floor": 0}
        else:
            out[name] = fl
            from_twins += 1
    return out, from_twins


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--readings-noise", required=True)
    p.add_argument("--values", required=True)
    p.add_argument("--preset", required=True)
    p.add_argument("--out", required=True)
    a = p.parse_args()
    twins = rf.read_json(a.readings_noise)
    values = rf.read_json(a.values)["values"]
    floors, n = stage_floors(twins["floors"], values, a.preset)
    tb.write_json(a.out, {"mode": "full", "twins": twins["twins"], "source": "readings' twins (stage_noise.py)",
                          "floors": floors}, sort_keys=True, final_newline=True)
    print("wrote %s: %d values, %d with the twins' floor, %d must be equal" % (a.out, len(floors), n, len(floors) - n))


if __name__ == "__main__":
    main()

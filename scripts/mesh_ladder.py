#!/usr/bin/env python3
"""Mesh ladder of a study's indices: three summary.json files of the same protocol at h, h/2, h/4
(same case names). Prints a Markdown table: the values, the change from h/2 to h/4, the observed
order p = log2((f_h - f_h/2) / (f_h/2 - f_h/4)) and, where the differences are monotone with
0.5 <= p <= 4, the Richardson value f_h/4 + (f_h/4 - f_h/2) / (2^p - 1) and the finest level's
distance to it.
Usage: scripts/mesh_ladder.py COARSE/summary.json MEDIUM/summary.json FINE/summary.json [quantity ...]
For studies run separately (three protocols). A protocol with `uncertainty.levels` 3 has the study
run its ladder itself and adds the error bars (Roy's rule) to summary.json and the report
(docs/results.md, "Error bars")."""
import json
import math
import sys

DEFAULT = ["el_true", "dissipation_cycle", "dissipation_with_stabilisation_cycle", "tpg_catheter_mean", "tpg_net_mean", "tpg_doppler_mean",
           "el_garcia", "eoa_doppler", "eoa_gorlin_vc", "eoa_gorlin_net", "eoa_true_jet", "elco"]


def value(case, key):
    """The quantity's value, or None where the case is missing (failed) or the value undefined."""
    v = case["quantities"].get(key) if case else None
    return v.get("value") if isinstance(v, dict) else v


def percent(a, b):
    return f"{100 * a / b:+.1f} %" if b else "n/a"


def main(argv):
    if len(argv) < 4:
        sys.exit(__doc__)
    levels = [{c["name"]: c for c in json.load(open(f))["cases"]} for f in argv[1:4]]
    keys = argv[4:] or DEFAULT
    print("| case | quantity | h | h/2 | h/4 | h/2 vs h/4 | observed order | Richardson | h/4 vs Richardson |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name in levels[0]:
        for key in keys:
            f = [value(level.get(name), key) for level in levels]
            if any(not isinstance(x, (int, float)) for x in f):
                continue
            d1, d2 = f[0] - f[1], f[1] - f[2]
            p = math.log2(d1 / d2) if d2 != 0 and d1 / d2 > 0 else None
            row = f"| {name} | {key} | {f[0]:.4g} | {f[1]:.4g} | {f[2]:.4g} | {percent(d2, f[2])} |"
            if p is not None and 0.5 <= p <= 4:
                rich = f[2] - d2 / (2 ** p - 1)
                row += f" {p:.2f} | {rich:.4g} | {percent(f[2] - rich, rich)} |"
            else:
                row += f" {'%.2f' % p if p is not None else 'n/m'} | | |"
            print(row)


if __name__ == "__main__":
    main(sys.argv)

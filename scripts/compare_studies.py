#!/usr/bin/env python3
"""Two runs of the same cases side by side (a mesh or a time step and its half): two summary.json
files whose cases share their names. Prints a Markdown table, one row per index and one column
per case: the value of run A, of run B and the change from A to B; then the largest change of the
mean indices per case (the peak gradients left out: they have no limit as dt -> 0, docs/performance.md),
each case's periodicity and worker time, and each run's broken checks.
Usage: scripts/compare_studies.py A/summary.json B/summary.json [quantity ...]"""
import json
import sys

DEFAULT = ["el_true", "dissipation_cycle", "dissipation_with_stabilisation_cycle", "tpg_catheter_mean", "tpg_net_mean", "tpg_doppler_mean",
           "tpg_simplified_mean", "el_garcia", "el_garcia_true_jet", "eoa_doppler", "eoa_gorlin_vc",
           "eoa_gorlin_net", "eoa_true_jet", "elco", "v_vc_peak", "forward_volume", "regurgitant_fraction",
           "tpg_catheter_peak"]


def value(case, key):
    v = case["quantities"].get(key)
    return v.get("value") if isinstance(v, dict) else v


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    runs = [json.load(open(f)) for f in argv[1:3]]
    cases = [{c["name"]: c for c in r["cases"]} for r in runs]
    names = [n for n in cases[0] if n in cases[1]]
    keys = argv[3:] or DEFAULT
    print("| quantity | " + " | ".join(names) + " |")
    print("|---" * (len(names) + 1) + "|")
    worst = {n: (0.0, "") for n in names}
    for k in keys:
        cells = []
        for n in names:
            a, b = value(cases[0][n], k), value(cases[1][n], k)
            if a is None or b is None or a == 0:
                cells.append("")
                continue
            change = 100 * (b - a) / abs(a)
            cells.append(f"{a:.4g} / {b:.4g} ({change:+.2f} %)")
            if not k.endswith("_peak") and abs(change) > abs(worst[n][0]):
                worst[n] = (change, k)
        print(f"| {k} | " + " | ".join(cells) + " |")
    print()
    for n in names:
        qa, qb = cases[0][n]["quality"], cases[1][n]["quality"]
        print(f"- {n}: largest change of a mean index {worst[n][0]:+.2f} % ({worst[n][1]}); "
              f"periodic {qa.get('periodic')} / {qb.get('periodic')}, periodicity "
              f"{qa.get('periodicity', float('nan')):.4f} / {qb.get('periodicity', float('nan')):.4f}; "
              f"worker time {cases[0][n]['runtime_s']:.1f} / {cases[1][n]['runtime_s']:.1f} s")
    for label, r in zip("AB", runs):
        print(f"- run {label}: wall {r['run']['wall_s']:.1f} s on {r['run']['jobs']} workers, "
              f"broken checks: {', '.join(r['guard']['broken']) or 'none'}")


if __name__ == "__main__":
    main(sys.argv)

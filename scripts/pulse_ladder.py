#!/usr/bin/env python3
"""The body-fitted pulse ladder from the series test_bodyfitted_pulse_long writes (AVS_PULSE_CSV):
the quantities of reference.json over the forward phase [0, 0.4], the reverse phase [0.4, 0.8]
and the first cycle, per level, with the last change and the observed order at ratio sqrt 2.
A study's reference_series.csv (reference.body_fitted) reads as one level.
Levels run in separate processes (one per core) give the same series as one run of the ladder.
With --embedded, the embedded cases (study case folders, their series.csv) against the finest
level: the dissipation interval [P_visc, P_visc + D_pstab + D_supg] and the gaps.

    python3 scripts/pulse_ladder.py /tmp/pulse/t45_64.csv /tmp/pulse/t45_91.csv /tmp/pulse/t45_128.csv \
        --embedded /tmp/refx/flp/h16 /tmp/refx/flp/h32 /tmp/refx/flp/h64
"""
import csv
import math
import os
import sys

WINDOWS = [("forward phase [0, 0.4]", 0.0, 0.4), ("reverse phase [0.4, 0.8]", 0.4, 0.8), ("first cycle [0, 0.8]", 0.0, 0.8)]


def read(path):
    """The long test's CSV, or a study's reference_series.csv (its headers carry units)."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k.split(" [")[0]: [float(r[k]) for r in rows] for k in rows[0]}


def trapezoid(t, v):
    return sum(0.5 * (t[k] - t[k - 1]) * (v[k] + v[k - 1]) for k in range(1, len(t)))


def forward(t, q):  # the positive part, zero crossings interpolated (indices::ejection_integral)
    s = 0.0
    for k in range(1, len(t)):
        a, b, dt = q[k - 1], q[k], t[k] - t[k - 1]
        if a >= 0 and b >= 0:
            s += 0.5 * dt * (a + b)
        elif a > 0 > b:
            s += 0.5 * dt * a * a / (a - b)
        elif a < 0 < b:
            s += 0.5 * dt * b * b / (b - a)
    return s


def window(series, begin, end):
    keep = [k for k, t in enumerate(series["t"]) if begin - 1e-9 <= t <= end + 1e-9]
    s = {k: [v[i] for i in keep] for k, v in series.items()}
    t = s["t"]
    span = t[-1] - t[0]
    return {
        "Q_max": max(s["Q"]),
        "forward_volume": forward(t, s["Q"]),
        "net_volume": trapezoid(t, s["Q"]),
        "pressure_work": trapezoid(t, s["P_in"]),
        "dissipation": trapezoid(t, s["P_visc"]),
        "F_x_mean": trapezoid(t, s["F_x"]) / span,
        "F_x_max": max(s["F_x"]),
        "M_mean": trapezoid(t, s["M"]) / span,
        "M_max": max(s["M"]),
        "P_visc_max": max(s["P_visc"]),
        "t_of_P_visc_max": t[s["P_visc"].index(max(s["P_visc"]))],
    }


def embedded(case):
    """A study case's series.csv as the reference's columns (half channel, like the reference)."""
    with open(os.path.join(case, "series.csv")) as f:
        rows = list(csv.reader(f))
    col = {h.split(" [")[0]: i for i, h in enumerate(rows[0])}
    data = [[float(x) for x in r] for r in rows[1:] if float(r[col["step"]]) >= 1]
    g = lambda k: [r[col[k]] for r in data]
    return {"t": g("t"), "Q": g("Q_in"), "P_visc": g("P_visc"), "P_in": [p * q for p, q in zip(g("p_in"), g("Q_in"))],
            "F_x": g("F_x"), "M": g("moment"),
            "with_stabilisation": [a + b + c for a, b, c in zip(g("P_visc"), g("D_pstab"), g("D_supg"))]}


GAPS = ["Q_max", "forward_volume", "net_volume", "pressure_work", "dissipation", "F_x_mean", "F_x_max", "M_mean", "M_max"]


def covered(series_list):
    """The windows every series spans (a run to t_end = 0.4 has the forward phase only)."""
    last = min(s["t"][-1] for s in series_list)
    return [w for w in WINDOWS if w[2] <= last + 1e-9]


def compare(reference, cases):
    print("embedded against the finest level:")
    for name, begin, end in covered([reference]):
        r = window(reference, begin, end)
        print(f"{name}: reference dissipation {r['dissipation']:.6g}")
        for case in cases:
            e = embedded(case)
            upper = e.pop("with_stabilisation")
            w = window(e, begin, end)
            keep = [k for k, t in enumerate(e["t"]) if begin - 1e-9 <= t <= end + 1e-9]
            up = trapezoid([e["t"][k] for k in keep], [upper[k] for k in keep])
            lo = w["dissipation"]
            inside = lo <= r["dissipation"] <= up
            print(f"  {case}: interval [{lo:.2f}, {up:.2f}] ({100 * (lo / r['dissipation'] - 1):+.1f} / "
                  f"{100 * (up / r['dissipation'] - 1):+.1f} %), contains: {str(inside).lower()}")
            print("    gaps: " + ", ".join(f"{q} {100 * (w[q] - r[q]) / abs(r[q]):+.1f} %" for q in GAPS))


def main(paths, cases):
    levels = [read(p) for p in paths]
    print("levels:", ", ".join(paths))
    for name, begin, end in covered(levels):
        print(f"{name}:")
        values = [window(s, begin, end) for s in levels]
        for q in values[0]:
            f = [v[q] for v in values]
            line = f"  {q}: " + " / ".join(f"{x:.6g}" for x in f)
            if len(f) >= 2 and q != "t_of_P_visc_max":
                line += f", last change {100 * (f[-1] - f[-2]) / abs(f[-2]):+.3f} %"
            if len(f) >= 3 and q != "t_of_P_visc_max":
                d1, d2 = f[-2] - f[-3], f[-1] - f[-2]
                if d2 != 0 and d1 / d2 > 1:
                    p = math.log(d1 / d2) / math.log(math.sqrt(2))
                    line += f", order {p:.2f}, Richardson {f[-1] + d2 / (math.sqrt(2) ** p - 1):.6g}"
                else:
                    line += ", not monotone"
            print(line)


    if cases:
        compare(levels[-1], cases)


if __name__ == "__main__":
    args = sys.argv[1:]
    cases = args[args.index("--embedded") + 1:] if "--embedded" in args else []
    paths = args[:args.index("--embedded")] if "--embedded" in args else args
    if not paths:
        sys.exit(__doc__)
    main(paths, cases)

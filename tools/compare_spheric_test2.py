#!/usr/bin/python3
"""Compare runs of scenes/spheric_test2_3d.json with the SPHERIC Test 2 experiment (Kleefsman et al. 2005).

Usage: tools/compare_spheric_test2.py [--out DIR] [--until T] LABEL=RUN_DIRECTORY [LABEL=RUN_DIRECTORY ...]

For each run it reads surface_gauges.csv (the surface where the fluid fraction is 1/2, at the four
gauges H1-H4) and probes.csv (P1-P8 on the box), and compares them over 0 <= t <= T (default: the
shorter of the run and 6 s) with the experiment's series (tests/data/spheric_test2_kleefsman2005_*.csv,
provenance in tests/data/spheric_test2_kleefsman2005.md):
  - RMS difference of each height (m, and over the column's initial height 0.55 m) and of each
    pressure (kPa), the run interpolated linearly onto the experiment's 1 kHz samples; a dry
    probe (NaN) counts as 0 Pa, as the experiment's sensors read about 0 in air;
  - the arrival of the first wave at H1-H3 (the height first above 0.02 m) and of the first impact
    at P1 (the pressure first above 2 kPa), the run's time against the experiment's;
  - the peak of P1 in the first second and its time.
No time shift is applied: how the experiment's t = 0 relates to the gate's opening is not
documented. Writes spheric_test2.png and spheric_test2.md into --out (default: the first run
directory) and prints the markdown.
Example:
  build/impulse run scenes/spheric_test2_3d.json --out out/test2
  tools/compare_spheric_test2.py --out docs/figures dp=0.0275=out/test2
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_cases  # noqa: E402  (the run readers)

COLUMN_HEIGHT = 0.55  # m
GAUGES = ["0.496_0.5", "0.992_0.5", "1.488_0.5", "2.638_0.5"]  # scene (x, z) of H1-H4
GAUGE_X = ["0.496", "0.992", "1.488", "2.638"]
WAVE_HEIGHT = 0.02  # m: a gauge's first wave has arrived when the surface is above this
IMPACT_PRESSURE = 2000.0  # Pa: P1's first impact has arrived when it is above this


def experiment():
    heights = compare_cases.table(os.path.join(compare_cases.DATA, "spheric_test2_kleefsman2005_heights.csv"))
    pressures = compare_cases.table(os.path.join(compare_cases.DATA, "spheric_test2_kleefsman2005_pressures.csv"))
    return heights, pressures


def first_above(t, values, level):
    above = np.nonzero(values > level)[0]
    return t[above[0]] if len(above) else float("nan")


def run_series(run):
    """(gauge time, [H1..H4] surface heights), (probe time, [P1..P8] pressures with dry = 0)."""
    g = compare_cases.table(os.path.join(run, "surface_gauges.csv"))
    p = compare_cases.table(os.path.join(run, "probes.csv"))
    heights = [np.nan_to_num(g[f"gauge_{name}_y_m"], nan=0.0) for name in GAUGES]
    names = [key for key in p if key != "time_s"]
    if len(names) != 8:
        sys.exit(f"compare_spheric_test2: {run}/probes.csv has {len(names)} probes, expected P1-P8")
    pressures = [np.nan_to_num(p[key], nan=0.0) for key in names]
    return (g["time_s"], heights), (p["time_s"], pressures)


def rms_on(t_ref, ref, t_run, run, until):
    keep = t_ref <= until
    return float(np.sqrt(np.mean((np.interp(t_ref[keep], t_run, run) - ref[keep]) ** 2)))


def height_errors(run, until=None):
    """RMS difference (m) of H1-H4 against the experiment over 0 <= t <= until (default: the run's end, at most 6 s)."""
    exp_h, _ = experiment()
    (tg, heights), _ = run_series(run)
    until = min(until or 6.0, tg[-1])
    return [rms_on(exp_h["time_s"], exp_h[f"h_x{x}_m"], tg, heights[k], until) for k, x in enumerate(GAUGE_X)]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", help="LABEL=RUN_DIRECTORY")
    parser.add_argument("--out", help="where to write the figure and the table (default: the first run directory)")
    parser.add_argument("--until", type=float, help="compare over 0 <= t <= UNTIL s (default: the run's end, at most 6 s)")
    args = parser.parse_args()
    runs = compare_cases.labelled_runs(args.runs)
    out = args.out or runs[0][1]
    os.makedirs(out, exist_ok=True)
    exp_h, exp_p = experiment()
    t_h, t_p = exp_h["time_s"], exp_p["time_s"]
    exp_heights = [exp_h[f"h_x{x}_m"] for x in GAUGE_X]
    exp_pressures = [exp_p[f"P{k}_Pa"] for k in range(1, 9)]

    fig, axes = plt.subplots(4, 2, figsize=(11, 11))
    for k in range(4):
        axes[k, 0].plot(t_h, exp_heights[k], color="black", lw=0.8, label="experiment")
    for row, probe in enumerate([0, 2, 4, 6]):
        axes[row, 1].plot(t_p, exp_pressures[probe] / 1000.0, color="black", lw=0.5, label="experiment")

    height_rows, pressure_rows, arrival_rows = [], [], []
    exp_arrivals = [first_above(t_h, exp_heights[k], WAVE_HEIGHT) for k in range(3)]
    exp_impact = first_above(t_p, exp_pressures[0], IMPACT_PRESSURE)
    first_second = t_p <= 1.0
    exp_peak = int(np.argmax(exp_pressures[0][first_second]))
    for label, run in runs:
        (tg, heights), (tq, pressures) = run_series(run)
        until = min(args.until or 6.0, tg[-1], tq[-1])
        rms_h = height_errors(run, until)
        rms_p = [rms_on(t_p, exp_pressures[k], tq, pressures[k], until) for k in range(8)]
        height_rows.append([label, f"{until:.2f}"] + [f"{e:.4f} ({100 * e / COLUMN_HEIGHT:.1f} %)" for e in rms_h])
        pressure_rows.append([label, f"{until:.2f}"] + [f"{e / 1000:.2f}" for e in rms_p])
        arrivals = [first_above(tg, heights[k], WAVE_HEIGHT) for k in range(3)]
        impact = first_above(tq, pressures[0], IMPACT_PRESSURE)
        early = tq <= 1.0
        peak = int(np.argmax(pressures[0][early]))
        arrival_rows.append(
            [label]
            + [f"{a:.3f} ({e:.3f})" for a, e in zip(arrivals, exp_arrivals)]
            + [f"{impact:.3f} ({exp_impact:.3f})",
               f"{pressures[0][early][peak] / 1000:.2f} at {tq[early][peak]:.3f} s "
               f"({exp_pressures[0][first_second][exp_peak] / 1000:.2f} at {t_p[first_second][exp_peak]:.3f} s)"])
        for k in range(4):
            axes[k, 0].plot(tg, heights[k], lw=1.0, label=label)
        for row, probe in enumerate([0, 2, 4, 6]):
            axes[row, 1].plot(tq, pressures[probe] / 1000.0, lw=0.8, label=label)
    for k in range(4):
        compare_cases.label_axes(axes[k, 0], "t (s)", f"H{k + 1} at x = {GAUGE_X[k]} m: surface (m)", (0, 6))
    for row, probe in enumerate([0, 2, 4, 6]):
        compare_cases.label_axes(axes[row, 1], "t (s)", f"P{probe + 1} (kPa)", (0, 6))
    figure = compare_cases.save(fig, out, "spheric_test2.png")

    text = "\n\n".join([
        "SPHERIC Test 2 against Kleefsman et al. (2005); no time shift.",
        "RMS of the water height at the gauges over 0 <= t <= until (m; over the column's 0.55 m):\n\n"
        + compare_cases.markdown(["run", "until (s)", "H1", "H2", "H3", "H4"], height_rows),
        "RMS of the box pressures over the same time (kPa; a dry probe counts 0):\n\n"
        + compare_cases.markdown(["run", "until (s)"] + [f"P{k}" for k in range(1, 9)], pressure_rows),
        f"Arrival of the first wave (height above {WAVE_HEIGHT} m) at H1-H3 and of the first impact at P1 "
        f"(above {IMPACT_PRESSURE / 1000:g} kPa), s, the experiment's in brackets; P1's peak in the first second (kPa):\n\n"
        + compare_cases.markdown(["run", "H1", "H2", "H3", "P1 impact", "P1 peak"], arrival_rows),
        f"Figure: {figure}",
    ])
    with open(os.path.join(out, "spheric_test2.md"), "w") as f:
        f.write(text + "\n")
    print(text)


if __name__ == "__main__":
    main()

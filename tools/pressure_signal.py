#!/usr/bin/python3
"""Plot the pressure probes (probes.csv) of one or more runs and measure their noise.

Usage: tools/pressure_signal.py OUT.png [--column N] [--window S] LABEL=RUN_DIRECTORY [...]

For each run, probe column N (default 1, the first probe): the mean pressure, and the noise as the
rms of the signal minus its running mean over --window seconds (default 0.02 s), over the run's
second half (after the start-up). Prints a markdown table. Example (still water, three filters):
  for f in shepard none delta; do build/impulse run scenes/still_water_2d.json --out out/sw_$f \\
      --set '/output/pressure_probes={"points": [[0.5, 0.01]], "interval": 0.001}' ...; done
"""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("output")
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--column", type=int, default=1)
    parser.add_argument("--window", type=float, default=0.02)
    args = parser.parse_args()
    fig, ax = plt.subplots(figsize=(8, 4.5))
    print("| run | probe | mean pressure (Pa) | noise: rms about the running mean (Pa) |")
    print("|---|---|---|---|")
    for spec in args.runs:
        label, _, directory = spec.rpartition("=")
        with open(directory + "/probes.csv") as f:
            reader = csv.reader(f)
            header = next(reader)
            rows = [[float(v) for v in row] for row in reader]
        t = np.array([r[0] for r in rows])
        p = np.array([r[args.column] for r in rows])
        ax.plot(t, p, lw=0.8, label=label)
        dt = np.median(np.diff(t))
        width = max(1, int(round(args.window / dt)))
        finite = np.isfinite(p)
        smooth = np.convolve(np.where(finite, p, 0.0), np.ones(width) / width, mode="same")
        # Only where the whole window is wet (a probe is NaN before the water reaches it).
        whole_window = np.convolve(finite.astype(float), np.ones(width), mode="same") >= width - 0.5
        late = (t >= t[len(t) // 2]) & finite
        inner = late & whole_window & (np.arange(len(t)) >= width) & (np.arange(len(t)) < len(t) - width)
        noise = math.sqrt(float(np.mean((p[inner] - smooth[inner]) ** 2)))
        print(f"| {label} | {header[args.column]} | {np.mean(p[late]):.1f} | {noise:.1f} |")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("pressure (Pa)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    print(f"\nwrote {args.output}")


if __name__ == "__main__":
    main()

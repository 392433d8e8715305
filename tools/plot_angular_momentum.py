#!/usr/bin/python3
"""Plot the relative angular-momentum drift |L(t) - L(0)| / L(0) of one or more runs.

Usage: tools/plot_angular_momentum.py OUT.png LABEL=RUN_DIRECTORY [LABEL=RUN_DIRECTORY ...]

Each run directory holds the diagnostics.csv that `impulse run` writes; the angular momentum
about the fluid's centre of mass is used. Example (the spinning disc, three variants):

  for c in none bonet_lok bonet_lok_all; do
    build/impulse run scenes/spinning_disc_2d.json --set /viscosity/correction=$c --out out/disc_$c --quiet
  done
  tools/plot_angular_momentum.py disc.png uncorrected=out/disc_none corrected=out/disc_bonet_lok \
      "all gradients corrected=out/disc_bonet_lok_all"
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(directory):
    with open(directory + "/diagnostics.csv") as f:
        rows = list(csv.DictReader(f))
    t = [float(r["time_s"]) for r in rows]
    L = [float(r["angular_momentum_about_centre_of_mass_kg_m2_per_s_per_m"]) for r in rows]
    return t, L


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    output = sys.argv[1]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for spec in sys.argv[2:]:
        label, _, directory = spec.rpartition("=")
        t, L = read(directory)
        drift = [abs(l - L[0]) / abs(L[0]) for l in L]
        ax.plot(t, drift, label=f"{label or directory} (end: {drift[-1]:.2e})")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("|L(t) - L(0)| / L(0)")
    ax.set_title("Angular momentum drift")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(output, dpi=110)
    print(f"wrote {output}")


if __name__ == "__main__":
    main()

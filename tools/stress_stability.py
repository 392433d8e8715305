#!/usr/bin/python3
"""Stability map: run coarse versions of the dam break and the cylinder water entry over grids of
numerical settings and record, for each run, whether it completed and how well it behaved.

Usage: tools/stress_stability.py [--impulse build/impulse] [--case dam_break|cylinder] [--pair NAME ...]
                                 [--out DIR]
       tools/stress_stability.py --margins [--scene NAME ...] [--out DIR]

Each PAIR is a grid over two settings, the others at the scene's values:
  cfl-c0        CFL number x speed of sound (as a multiple of the case's expected largest speed)
  cfl-h         CFL number x h/dp
  kernel-h      kernel x h/dp
  filter-c0     density filter (none, Shepard, delta-SPH 0.1) x speed of sound
  viscosity-correction   viscosity model x Bonet-Lok correction (laminar models only)
For every run: completed or not; if not, why and when (NaN, density out of band, other); the
change of total energy (kinetic + potential, relative); the largest density deviation; particles
removed; fluid particles inside walls or bodies at any output time; the smallest time step
relative to the first (a collapse shows as a tiny ratio). Writes DIR/stability.csv and one heat map
per case and pair, DIR/stability_<case>_<pair>.png (green: clean; orange: completed with particles
lost or leaked; red: failed; the number is the largest density deviation in %).

--margins maps every shipped scene (or the named ones) one by one, at twice its particle spacing and
to its own end time: its own settings, the CFL number doubled, and the speed of sound halved (and,
if that fails, at three quarters). Writes DIR/margins.csv and prints a markdown table.
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
G = 9.81

# The coarse cases: scene, overrides that make it coarse and short, and the largest speed expected
# (the speed of sound is set as a multiple of it).
CASES = {
    "dam_break": {
        "scene": "scenes/dam_break_2d.json",
        # Past the wall impact (0.31 s); with the Shepard filter and 20 sqrt(g H), the scene's settings
        # when the maps of docs/stability.md were made (the speed of sound is set by the maps anyway).
        "coarse": ["/particle_spacing=0.0028575", "/time/end=0.5", "/output/interval=0.01",
                   '/density_filter={"type": "shepard", "every": 30}',
                   '/fluid_properties/sound_speed={"times_sqrt_g_depth": 20.0, "depth": 0.1143}'],
        "expected_speed": 2.0 * math.sqrt(G * 0.1143),  # the surge front, 2 sqrt(g H)
        "alpha": 0.02,
    },
    "cylinder": {
        "scene": "scenes/cylinder_entry_2d.json",
        "coarse": ["/particle_spacing=0.01", "/time/end=0.2", "/output/interval=0.01"],
        "expected_speed": 2.955,  # the impact speed
        "alpha": 0.05,
    },
}

CFL = [0.1, 0.2, 0.4, 0.8]
C0_MULTIPLE = [5, 10, 20, 40]
H_OVER_DP = [1.0, 1.2, 1.4142, 1.7, 2.0]
KERNELS = ["quadratic", "cubic_spline", "wendland_c2"]
FILTERS = {"none": ['/density_filter={"type": "none"}'],
           "shepard": ['/density_filter={"type": "shepard", "every": 30}'],
           "delta_sph": ['/density_filter={"type": "none", "delta_sph": 0.1}']}
VISCOSITY = {"artificial": ['/viscosity={"model": "artificial", "alpha": ALPHA}'],
             "laminar": ['/viscosity={"model": "laminar", "kinematic_viscosity": 1e-6}'],
             "laminar_sps": ['/viscosity={"model": "laminar_sps", "kinematic_viscosity": 1e-6}']}


def axis(name, case):
    """(label, [(value label, overrides)]) of one setting."""
    speed = CASES[case]["expected_speed"]
    if name == "cfl":
        return "CFL", [(f"{c:g}", [f"/time/cfl={c}"]) for c in CFL]
    if name == "c0":
        return "c0 / expected speed", [(f"{m:g}", [f"/fluid_properties/sound_speed={m * speed:.6g}"])
                                        for m in C0_MULTIPLE]
    if name == "h":
        return "h / dp", [(f"{r:g}", [f"/smoothing_length_ratio={r}"]) for r in H_OVER_DP]
    if name == "kernel":
        return "kernel", [(k, [f'/kernel="{k}"']) for k in KERNELS]
    if name == "filter":
        return "density filter", list(FILTERS.items())
    if name == "viscosity":
        alpha = str(CASES[case]["alpha"])
        return "viscosity", [(k, [o.replace("ALPHA", alpha) for o in v]) for k, v in VISCOSITY.items()]
    if name == "correction":
        return "correction", [("none", []), ("bonet_lok", ["CORRECTION"])]
    raise ValueError(name)


PAIRS = {"cfl-c0": ("cfl", "c0"), "cfl-h": ("cfl", "h"), "kernel-h": ("kernel", "h"),
         "filter-c0": ("filter", "c0"), "viscosity-correction": ("viscosity", "correction")}


def resolve(overrides):
    """The correction needs a laminar model: it is written into the viscosity object."""
    out, correct = [], "CORRECTION" in overrides
    for o in overrides:
        if o == "CORRECTION":
            continue
        if correct and o.startswith("/viscosity={") and '"artificial"' not in o:
            o = o[:-1] + ', "correction": "bonet_lok"}'
        out.append(o)
    return out, correct and not any('"laminar' in o for o in out)


def read_diagnostics(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return rows


def run_one(binary, scene, overrides, workdir):
    overrides, invalid = resolve(overrides)
    if invalid:
        return {"status": "n/a", "reason": "correction needs a laminar model"}
    out = os.path.join(workdir, "run")
    command = [binary, "run", scene, "--out", out, "--quiet"]
    for o in overrides:
        command += ["--set", o]
    start = time.time()
    done = subprocess.run(command, capture_output=True, text=True)
    result = {"wall_s": f"{time.time() - start:.1f}"}
    message = done.stderr.strip().splitlines()[-1] if done.stderr.strip() else ""
    if done.returncode == 0:
        result.update(status="completed", reason="", fail_time="")
    elif done.returncode == 2:
        return {"status": "rejected", "reason": message}
    else:
        when = re.search(r"\(t = ([0-9.e+-]+) s\)", message)
        reason = "NaN" if "NaN" in message or "not a number" in message else \
            "density out of band" if "density_band" in message else message[:80]
        result.update(status="failed", reason=reason, fail_time=when.group(1) if when else "")
    diagnostics = os.path.join(out, "diagnostics.csv")
    if os.path.exists(diagnostics):
        rows = read_diagnostics(diagnostics)
        energy = [float(r["kinetic_energy_J_per_m"]) + float(r["potential_energy_J_per_m"]) for r in rows]
        dts = [float(r["dt_s"]) for r in rows if float(r["dt_s"]) > 0]
        result.update(
            # relative; none where the start has no energy (a driven body without gravity)
            energy_change=f"{(energy[-1] - energy[0]) / abs(energy[0]):.3e}" if energy[0] != 0 else "",
            max_density_deviation=f"{max(float(r['max_density_deviation']) for r in rows):.4f}",
            removed=rows[-1]["removed_particles"],
            leaked=str(max(int(r["fluid_particles_inside_walls"]) + int(r["fluid_particles_inside_bodies"])
                           for r in rows)),
            smallest_dt_ratio=f"{min(dts) / dts[0]:.3g}" if dts else "")
    return result


# Spacing factors other than 2: scenes whose run at twice the spacing is still long are mapped
# coarser; the coupled wedge's start clearance from the slope and the coupled box's landing gap
# are one spacing of their own dp, so those are mapped at it.
MARGIN_COARSENING = {"dam_break_dualsphysics_2d": 4.0, "floating_boxes_2d": 1.5,
                     "sliding_wedge_coupled_2d": 1.0, "scott_russell_coupled_2d": 1.0}


def scaled_sound_speed(scene, factor):
    """The --set that scales a scene's speed of sound, in the form the scene gives it."""
    c0 = scene["fluid_properties"]["sound_speed"]
    if isinstance(c0, dict):
        return f"/fluid_properties/sound_speed/times_sqrt_g_depth={c0['times_sqrt_g_depth'] * factor:.6g}"
    return f"/fluid_properties/sound_speed={c0 * factor:.6g}"


def margin_variants(scene):
    """(label, overrides) of the perturbed settings of one scene: its CFL doubled, its c0 scaled."""
    cfl = scene["time"].get("cfl", 0.2)
    return {"own": [], "cfl x2": [f"/time/cfl={min(1.0, 2 * cfl):g}"],
            "c0 x0.5": [scaled_sound_speed(scene, 0.5)], "c0 x0.75": [scaled_sound_speed(scene, 0.75)]}


def run_margins(binary, names, out):
    """Each shipped scene coarse at its own settings and perturbed; the c0 x0.75 run only if x0.5 fails."""
    fields = ["scene", "variant", "particle_spacing", "status", "reason", "fail_time", "max_density_deviation",
              "removed", "leaked", "smallest_dt_ratio", "wall_s"]
    scenes = sorted(f[:-5] for f in os.listdir(os.path.join(ROOT, "scenes")) if f.endswith(".json"))
    table_rows = []
    with open(os.path.join(out, "margins.csv"), "w", newline="") as f, tempfile.TemporaryDirectory() as workdir:
        writer = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        writer.writeheader()
        for name in names or scenes:
            path = os.path.join(ROOT, "scenes", name + ".json")
            with open(path) as g:
                scene = json.load(g)
            dp = scene["particle_spacing"] * MARGIN_COARSENING.get(name, 2.0)
            base = [f"/particle_spacing={dp:.6g}"]
            results = {}
            for variant, overrides in margin_variants(scene).items():
                if variant == "c0 x0.75" and results["c0 x0.5"]["status"] == "completed":
                    continue
                r = {"scene": name, "variant": variant, "particle_spacing": f"{dp:.6g}"}
                r.update(run_one(binary, path, base + overrides, workdir))
                writer.writerow(r)
                f.flush()
                results[variant] = r
                print(f"{name:30s} {variant:9s}: {r['status']:9s} {r.get('reason', '')} "
                      f"max dev {r.get('max_density_deviation', '-')}, {r.get('wall_s', '-')} s", flush=True)
            table_rows.append((name, dp, results))
    print("\n| scene | dp (m) | own | CFL x2 | c0 x0.5 | c0 x0.75 |\n|---|---|---|---|---|---|")
    for name, dp, results in table_rows:
        def cell(v):
            r = results.get(v)
            if r is None:
                return ""
            if r["status"] != "completed":
                return f"fails {r.get('fail_time', '')} s" if r.get("fail_time") else r["status"]
            leak = int(r.get("removed") or 0) + int(r.get("leaked") or 0)
            return f"{100 * float(r['max_density_deviation']):.1f} %" + (" (leak)" if leak else "")
        print(f"| {name} | {dp:.4g} | " + " | ".join(cell(v) for v in ["own", "cfl x2", "c0 x0.5", "c0 x0.75"]) + " |")


def heat_map(rows, case, pair, out):
    (label_x, values_x), (label_y, values_y) = axis(PAIRS[pair][0], case), axis(PAIRS[pair][1], case)
    colour = {"completed": 0, "leaky": 1, "failed": 2, "n/a": np.nan, "rejected": np.nan}
    grid = np.full((len(values_y), len(values_x)), np.nan)
    fig, ax = plt.subplots(figsize=(1.3 * len(values_x) + 2.5, 0.9 * len(values_y) + 1.8))
    for r in rows:
        i, j = [v for v, _ in values_x].index(r["x"]), [v for v, _ in values_y].index(r["y"])
        status = r["status"]
        if status == "completed" and (int(r.get("removed") or 0) > 0 or int(r.get("leaked") or 0) > 0):
            status = "leaky"
        grid[j, i] = colour[status]
        text = f"{100 * float(r['max_density_deviation']):.1f}" if r.get("max_density_deviation") else r["status"]
        if r["status"] == "failed":
            text += f"\nt={float(r['fail_time']):.3f}" if r.get("fail_time") else ""
        ax.text(i, j, text, ha="center", va="center", fontsize=7)
    cmap = matplotlib.colors.ListedColormap(["#8fd18f", "#f2c46d", "#ef8a8a"])
    ax.imshow(grid, cmap=cmap, vmin=-0.5, vmax=2.5, origin="lower", aspect="auto")
    ax.set_xticks(range(len(values_x)), [v for v, _ in values_x])
    ax.set_yticks(range(len(values_y)), [v for v, _ in values_y])
    ax.set_xlabel(label_x)
    ax.set_ylabel(label_y)
    ax.set_title(f"{case}: {pair} (max |ρ/ρ0 − 1| in %)", fontsize=9)
    fig.tight_layout()
    path = os.path.join(out, f"stability_{case}_{pair}.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--impulse", default=os.path.join(ROOT, "build", "impulse"))
    parser.add_argument("--case", choices=list(CASES), action="append")
    parser.add_argument("--pair", choices=list(PAIRS), action="append")
    parser.add_argument("--margins", action="store_true", help="map every shipped scene's own settings")
    parser.add_argument("--scene", action="append", help="with --margins: only this scene (name without .json)")
    parser.add_argument("--out", default="out/stability")
    args = parser.parse_args()
    if not os.access(args.impulse, os.X_OK):
        sys.exit(f"stress_stability: {args.impulse} is not an executable (build first, or pass --impulse)")
    os.makedirs(args.out, exist_ok=True)
    if args.margins:
        run_margins(args.impulse, args.scene, args.out)
        return
    fields = ["case", "pair", "x", "y", "status", "reason", "fail_time", "energy_change", "max_density_deviation",
              "removed", "leaked", "smallest_dt_ratio", "wall_s"]
    table = os.path.join(args.out, "stability.csv")
    with open(table, "w", newline="") as f, tempfile.TemporaryDirectory() as workdir:
        writer = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        writer.writeheader()
        for case in args.case or list(CASES):
            for pair in args.pair or list(PAIRS):
                (_, values_x), (_, values_y) = axis(PAIRS[pair][0], case), axis(PAIRS[pair][1], case)
                rows = []
                for x, ox in values_x:
                    for y, oy in values_y:
                        r = {"case": case, "pair": pair, "x": x, "y": y}
                        r.update(run_one(args.impulse, os.path.join(ROOT, CASES[case]["scene"]), CASES[case]["coarse"] + ox + oy,
                                        workdir))
                        writer.writerow(r)
                        f.flush()
                        rows.append(r)
                        print(f"{case:9s} {pair:21s} {x:>12s} {y:>12s}: {r['status']:9s} {r.get('reason', '')} "
                              f"max dev {r.get('max_density_deviation', '-')}, {r.get('wall_s', '-')} s", flush=True)
                print("wrote", heat_map(rows, case, pair, args.out), flush=True)
    print("wrote", table)


if __name__ == "__main__":
    main()

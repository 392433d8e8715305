#!/usr/bin/python3
"""Compare runs of the paper's impulsive-wave cases with their references: PNG plots + a markdown table.

Usage: tools/compare_cases.py CASE [--out DIR] LABEL=RUN_DIRECTORY [LABEL=RUN_DIRECTORY ...]

CASE is one of
  cylinder        penetration depth (bodies/cylinder.csv, penetration_m) against Greenhow & Lin's experiment
                  and the BEM of Sun & Faltinsen, time from the run's own moment of impact (penetration = 0)
  scott-russell   box bottom Y(t) (bodies/box.csv) against paper eq. (14) started at Y = 0.205 m; the profile at
                  t = 0.7 s against the solitary wave of eq. (15) with the measured crest amplitude; the crest
                  celerity from the gauges against sqrt(g (D + a)); crest height and box-face level at 0.285 s
                  beside the paper's Table 2
  wedge           wedge vertical travel and speed (bodies/wedge.csv) against eq. (16); highest and lowest surface
                  at t = 1 s against 1.075 m / 0.764 m
  vorticity       the vorticity grid (vorticity_grid.pvd) of each run at --time, side by side (e.g. corrected
                  and uncorrected), same colour scale

The runs are directories written by `impulse run` (the scenes in scenes/ ask for every file used here).
Reference data: tests/data/ (each file's header gives its source). Writes CASE.png (and CASE_*.png) and
CASE.md into --out (default: the first run directory) and prints the markdown.
Example:
  build/impulse run scenes/cylinder_entry_2d.json --out out/cyl
  tools/compare_cases.py cylinder --out docs/figures coupled=out/cyl
"""
import argparse
import csv
import io
import math
import os
import sys
import xml.etree.ElementTree as ElementTree

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data")
G = 9.81


def reference(name):
    """A reference CSV of tests/data: '#' lines are its provenance, the first other line its header."""
    with open(os.path.join(DATA, name)) as f:
        text = "".join(line for line in f if not line.startswith("#"))
    return np.genfromtxt(io.StringIO(text), delimiter=",", names=True, dtype=None, encoding=None)


def table(path):
    """A CSV written by impulse run, as a dict of numpy columns."""
    if not os.path.exists(path):
        sys.exit(f"{os.path.basename(sys.argv[0])}: {path} does not exist (a run of the case's scene writes it)")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"compare_cases: {path} has no rows")
    return {key: np.array([float(r[key]) for r in rows]) for key in rows[0]}


def profile_at(run, time):
    """The surface profile of surface_profiles.csv written closest to `time`: (its time, columns)."""
    p = table(os.path.join(run, "surface_profiles.csv"))
    times = np.unique(p["time_s"])
    nearest = times[np.argmin(abs(times - time))]
    if abs(nearest - time) > 0.01:
        sys.exit(f"compare_cases: {run} has no surface profile near t = {time} s (nearest {nearest:.4f} s)")
    rows = p["time_s"] == nearest
    return nearest, {key: values[rows] for key, values in p.items()}


def markdown(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(cell) for cell in row) + " |" for row in rows]
    return "\n".join(lines)


def label_axes(ax, xlabel, ylabel, xlim=None):
    """Axis labels, an x range, a light grid and the legend: the look of every line plot here."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if xlim:
        ax.set_xlim(*xlim)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)


def save(fig, out, name):
    path = os.path.join(out, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


# --- Half-buoyant cylinder (Greenhow & Lin 1983) -------------------------------------------------------------------
DIAMETER = 0.11


def impact_time(t, penetration):
    """Where the penetration first crosses 0, linearly interpolated."""
    k = int(np.argmax(penetration >= 0.0))
    if k == 0:
        return t[0]
    return t[k - 1] + (t[k] - t[k - 1]) * (0.0 - penetration[k - 1]) / (penetration[k] - penetration[k - 1])


def compare_cylinder(runs, out):
    experiment = reference("greenhow_lin1983_half_buoyant_penetration_exp.csv")
    bem = reference("greenhow_lin1983_half_buoyant_penetration_BEM_SunFaltinsen2006.csv")
    sun = reference("greenhow_lin1983_half_buoyant_penetration_SPH_Sun2018.csv")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(bem["t_after_impact_s"], bem["penetration_m"], "k-", lw=1, label="BEM (Sun & Faltinsen 2006)")
    ax.plot(sun["t_after_impact_s"], sun["penetration_m"], "k:", lw=1, label="δ+-SPH, D/dx = 200 (Sun et al. 2018)")
    ax.plot(experiment["t_after_impact_s"], experiment["penetration_m"], "ko", label="experiment (Greenhow & Lin)")
    header = ["t after impact (s)", "experiment (m)"]
    columns = []
    summary = []
    for label, run in runs:
        body = table(os.path.join(run, "bodies", "cylinder.csv"))
        if "penetration_m" not in body:
            sys.exit(f"compare_cases: {run}/bodies/cylinder.csv has no penetration_m (set /output/still_water_level)")
        t0 = impact_time(body["time_s"], body["penetration_m"])
        after = body["time_s"] - t0
        ax.plot(after, body["penetration_m"], label=label)
        at_points = np.interp(experiment["t_after_impact_s"], after, body["penetration_m"])
        columns.append(at_points)
        header.append(f"{label} (m)")
        worst = np.max(np.abs(at_points - experiment["penetration_m"])) / DIAMETER
        at_bem = np.interp(bem["t_after_impact_s"], after, body["penetration_m"])
        inside = bem["t_after_impact_s"] <= after[-1]
        bem_worst = np.max(np.abs(at_bem[inside] - bem["penetration_m"][inside])) / DIAMETER
        summary.append(f"- {label}: impact at t = {t0:.5f} s of the run; largest |run − experiment| = "
                       f"{worst:.3f} D; largest |run − BEM| = {bem_worst:.3f} D (over {after[-1]:.3f} s after impact)")
    ax.set_title("Half-buoyant cylinder water entry, D = 0.11 m")
    label_axes(ax, "time after impact (s)", "penetration depth (m)", (-0.005, 0.15))
    plot = save(fig, out, "cylinder.png")
    rows = []
    for k, t in enumerate(experiment["t_after_impact_s"]):
        rows.append([f"{t:.4f}", f"{experiment['penetration_m'][k]:.4f}"] + [f"{c[k]:.4f}" for c in columns])
    return plot, markdown(header, rows) + "\n\n" + "\n".join(summary)


# --- Scott Russell wave generator (Monaghan & Kos 2000) -------------------------------------------------------------
DEPTH = 0.21
BOX_FACE = 0.3


def crest(x, eta, beyond):
    """Amplitude and position of the highest point of a profile with x > beyond."""
    mask = (x > beyond) & np.isfinite(eta)
    k = np.argmax(np.where(mask, eta, -np.inf))
    return eta[k], x[k]


def solitary(x, amplitude, position):
    """Paper eq. (15) at the moment its crest is at `position`."""
    return amplitude / np.cosh(math.sqrt(3.0 * amplitude / (4.0 * DEPTH**3)) * (x - position)) ** 2


def gauge_celerity(run):
    """Crest arrival time at each gauge (beyond the generation zone) -> least-squares celerity and mean amplitude."""
    g = table(os.path.join(run, "surface_gauges.csv"))
    positions, arrivals, amplitudes = [], [], []
    for key in g:
        if not key.startswith("gauge_") or key.endswith("_highest_y_m"):
            continue
        x = float(key[len("gauge_"):-len("_y_m")])
        eta = g[key] - DEPTH
        if x < 0.8 or not np.isfinite(eta).any():
            continue
        k = int(np.nanargmax(eta))
        if 0 < k < len(eta) - 1:  # a parabola through the three samples around the maximum
            a, b, c = eta[k - 1], eta[k], eta[k + 1]
            shift = 0.5 * (a - c) / (a - 2 * b + c) if (a - 2 * b + c) != 0 else 0.0
            dt = g["time_s"][k + 1] - g["time_s"][k]
            arrivals.append(g["time_s"][k] + shift * dt)
        else:
            arrivals.append(g["time_s"][k])
        positions.append(x)
        amplitudes.append(eta[k])
    if len(positions) < 2:
        return None
    slope = np.polyfit(arrivals, positions, 1)[0]
    return slope, float(np.mean(amplitudes)), positions, arrivals, amplitudes


def compare_scott_russell(runs, out):
    eq14 = reference("monaghan_kos2000_box_kinematics_eq14.csv")
    table2 = reference("monaghan_kos2000_scott_russell_table2.csv")
    fig, (ax_y, ax_p) = plt.subplots(2, 1, figsize=(7, 8))
    ax_y.plot(eq14["t_s"], eq14["Y_B_m"], "k-", label="eq. (14) from Y = 0.205 m")
    lines = []
    rows285 = []
    for label, run in runs:
        body = table(os.path.join(run, "bodies", "box.csv"))
        ax_y.plot(body["time_s"], body["bottom_m"], label=label)
        span = eq14["t_s"] <= min(0.4, body["time_s"][-1])
        y_run = np.interp(eq14["t_s"][span], body["time_s"], body["bottom_m"])
        error = y_run - eq14["Y_B_m"][span]
        lines.append(f"- {label}: box bottom Y(t) against eq. (14) over 0–{eq14['t_s'][span][-1]:.2f} s: rms "
                     f"{math.sqrt(np.mean(error**2)):.4f} m, largest {np.max(np.abs(error)):.4f} m; "
                     f"Y(0.285 s) = {np.interp(0.285, body['time_s'], body['bottom_m']):.4f} m "
                     f"(eq. 14: {np.interp(0.285, eq14['t_s'], eq14['Y_B_m']):.4f} m, experiment 0.094 m)")
        t7, p = profile_at(run, 0.7)
        eta = p["surface_y_m"] - DEPTH
        amplitude, position = crest(p["x_m"], eta, 0.5)
        near = np.abs(p["x_m"] - position) <= 0.5
        fit = solitary(p["x_m"], amplitude, position)
        rms = math.sqrt(np.nanmean((eta[near] - fit[near]) ** 2))
        ax_p.plot(p["x_m"], eta, label=f"{label}, t = {t7:.3f} s")
        ax_p.plot(p["x_m"], fit, "--", lw=1, label=f"eq. (15), a = {amplitude:.4f} m")
        lines.append(f"- {label}: at t = {t7:.3f} s the crest is {amplitude:.4f} m high at x = {position:.3f} m; "
                     f"eq. (15) with that amplitude: rms difference {rms:.4f} m within ±0.5 m of the crest")
        celerity = gauge_celerity(run)
        if celerity:
            c, a, xs, ts, amps = celerity
            theory = math.sqrt(G * (DEPTH + a))
            lines.append(f"- {label}: crest celerity from gauges at x = {', '.join(f'{x:g}' for x in xs)} m: "
                         f"{c:.4f} m/s; sqrt(g (D + a)) with the mean amplitude a = {a:.4f} m: {theory:.4f} m/s "
                         f"({100 * (c / theory - 1):+.1f} %)")
        t285, p = profile_at(run, 0.285)
        crest_height, crest_x = crest(p["x_m"], p["surface_y_m"], BOX_FACE)
        face = np.argmin(np.abs(p["x_m"] - (BOX_FACE + 0.0075)))
        rows285.append([label, f"{t285:.3f}", f"{crest_height:.4f} (x = {crest_x:.3f} m)",
                        f"{p['highest_particle_y_m'][face]:.4f} (x = {p['x_m'][face]:.4f} m)"])
    label_axes(ax_y, "t (s)", "box bottom above the floor Y (m)", (0, 0.6))
    label_axes(ax_p, "x (m)", "surface elevation η (m)", (0.3, 2.0))
    plot = save(fig, out, "scott_russell.png")
    experiment = [r for r in table2 if r["method"].startswith("experiment")][0]
    paper = [r for r in table2 if r["method"] == "present_corrected_WCSPH" and r["c0_mps"] == 16][0]
    text = "\n".join(lines) + "\n\nAt t = 0.285 s (Table 2: experiment H = {:.3f}, h = {:.4f} m; the paper's corrected " \
        "WCSPH at c0 = 16 m/s H = {:.4f}, h = {:.4f} m; the meaning of H and h is not written in the paper):\n\n".format(
            experiment["H_m"], experiment["h_m"], paper["H_m"], paper["h_m"])
    text += markdown(["run", "t (s)", "highest surface beyond the box, above the floor (m)",
                      "water level at the box face: highest fluid particle + dp/2 (m)"], rows285)
    return plot, text


# --- Underwater sliding wedge (Heinrich 1992) ------------------------------------------------------------------------
def compare_wedge(runs, out):
    eq16 = reference("heinrich1992_wedge_kinematics_eq16.csv")
    scalars = reference("heinrich1992_free_surface_scalars.csv")
    high = float(scalars["value_m"][scalars["quantity"] == "max_free_surface_elevation_above_bottom"][0])
    low = float(scalars["value_m"][scalars["quantity"] == "min_free_surface_elevation_above_bottom"][0])
    fig, (ax_s, ax_p) = plt.subplots(2, 1, figsize=(7, 8))
    ax_s.plot(eq16["t_s"], eq16["s_vertical_m"], "k-", label="eq. (16): vertical travel")
    ax_s.plot(eq16["t_s"], eq16["w_vertical_mps"], "k--", label="eq. (16): vertical speed (m/s)")
    rows, lines = [], []
    for label, run in runs:
        body = table(os.path.join(run, "bodies", "wedge.csv"))
        travel = body["y_m"][0] - body["y_m"]
        ax_s.plot(body["time_s"], travel, label=f"{label}: travel")
        ax_s.plot(body["time_s"], -body["v_m_per_s"], ":", label=f"{label}: speed")
        for t in (0.2, 0.4, 0.6, 0.8, 1.0):
            if t <= body["time_s"][-1]:
                lines.append([label, f"{t:.1f}", f"{np.interp(t, body['time_s'], travel):.4f}",
                              f"{np.interp(t, eq16['t_s'], eq16['s_vertical_m']):.4f}",
                              f"{np.interp(t, body['time_s'], -body['v_m_per_s']):.3f}",
                              f"{np.interp(t, eq16['t_s'], eq16['w_vertical_mps']):.3f}"])
        t1, p = profile_at(run, 1.0)
        y = p["surface_y_m"]
        ax_p.plot(p["x_m"], y, label=f"{label}, t = {t1:.3f} s")
        rows.append([label, f"{t1:.3f}", f"{np.nanmax(y):.4f} (x = {p['x_m'][np.nanargmax(y)]:.2f} m)",
                     f"{np.nanmax(y) - high:+.4f}", f"{np.nanmin(y):.4f} (x = {p['x_m'][np.nanargmin(y)]:.2f} m)",
                     f"{np.nanmin(y) - low:+.4f}"])
    ax_p.axhline(high, color="k", lw=0.8, ls="--", label=f"paper: highest {high} m, lowest {low} m")
    ax_p.axhline(low, color="k", lw=0.8, ls="--")
    label_axes(ax_s, "t (s)", "m, m/s", (0, 1.2))
    label_axes(ax_p, "x (m)", "surface above the floor (m)")
    plot = save(fig, out, "wedge.png")
    text = markdown(["run", "t (s)", "vertical travel (m)", "eq. (16) (m)", "vertical speed (m/s)",
                     "eq. (16) (m/s)"], lines)
    text += "\n\n" + markdown(["run", "t (s)", "highest surface (m)", "− 1.075 m", "lowest surface (m)",
                               "− 0.764 m"], rows)
    return plot, text


# --- Vorticity snapshots ---------------------------------------------------------------------------------------------
def read_grid(run, time):
    """The vorticity grid frame of vorticity_grid.pvd closest to `time`: (time, x, y, omega masked outside the fluid)."""
    import vtk  # python3-vtk9, only needed here
    from vtk.util.numpy_support import vtk_to_numpy

    collection = ElementTree.parse(os.path.join(run, "vorticity_grid.pvd")).getroot()
    frames = [(float(d.get("timestep")), d.get("file")) for d in collection.iter("DataSet")]
    t, name = min(frames, key=lambda frame: abs(frame[0] - time))
    reader = vtk.vtkXMLImageDataReader()
    reader.SetFileName(os.path.join(run, name))
    reader.Update()
    image = reader.GetOutput()
    nx, ny, _ = image.GetDimensions()
    (x0, y0, _), (spacing, _, _) = image.GetOrigin(), image.GetSpacing()
    omega = vtk_to_numpy(image.GetPointData().GetArray("vorticity")).reshape(ny, nx)
    fraction = vtk_to_numpy(image.GetPointData().GetArray("fluid_fraction")).reshape(ny, nx)
    x = x0 + spacing * np.arange(nx)
    y = y0 + spacing * np.arange(ny)
    return t, x, y, np.ma.masked_where(fraction < 0.5, omega)


def compare_vorticity(runs, out, time):
    grids = [(label,) + read_grid(run, time) for label, run in runs]
    scale = max(float(np.percentile(np.abs(g[4].compressed()), 99)) for g in grids) or 1.0
    fig, axes = plt.subplots(len(grids), 1, figsize=(8, 2.6 * len(grids) + 0.6), squeeze=False)
    rows = []
    for ax, (label, t, x, y, omega) in zip(axes[:, 0], grids):
        image = ax.contourf(x, y, omega, levels=np.linspace(-scale, scale, 21), cmap="RdBu_r", extend="both")
        ax.set_aspect("equal")
        ax.set_title(f"{label}, t = {t:.3f} s", fontsize=9)
        ax.set_ylabel("y (m)")
        rows.append([label, f"{t:.3f}", f"{omega.min():.2f}", f"{omega.max():.2f}",
                     f"{math.sqrt(float(np.mean(omega.compressed() ** 2))):.3f}"])
    axes[-1, 0].set_xlabel("x (m)")
    fig.colorbar(image, ax=axes[:, 0].tolist(), label="vorticity (1/s)", shrink=0.8)
    path = os.path.join(out, f"vorticity_{time:g}s.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path, markdown(["run", "t (s)", "min ω (1/s)", "max ω (1/s)", "rms ω in the fluid (1/s)"], rows)


def labelled_runs(specs):
    """LABEL=RUN_DIRECTORY arguments as (label, directory); the label defaults to the directory's name."""
    runs = []
    for spec in specs:
        label, _, directory = spec.rpartition("=")
        if not os.path.isdir(directory):
            sys.exit(f"{os.path.basename(sys.argv[0])}: {directory} is not a run directory")
        runs.append((label or os.path.basename(directory.rstrip("/")), directory))
    return runs


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("case", choices=["cylinder", "scott-russell", "wedge", "vorticity"])
    parser.add_argument("runs", nargs="+", help="LABEL=RUN_DIRECTORY")
    parser.add_argument("--out", help="where the PNG and markdown go (default: the first run directory)")
    parser.add_argument("--time", type=float, default=1.0, help="vorticity: the snapshot time (s)")
    args = parser.parse_args()
    runs = labelled_runs(args.runs)
    out = args.out or runs[0][1]
    os.makedirs(out, exist_ok=True)
    if args.case == "cylinder":
        plot, text = compare_cylinder(runs, out)
    elif args.case == "scott-russell":
        plot, text = compare_scott_russell(runs, out)
    elif args.case == "wedge":
        plot, text = compare_wedge(runs, out)
    else:
        plot, text = compare_vorticity(runs, out, args.time)
    name = os.path.splitext(os.path.basename(plot))[0]
    with open(os.path.join(out, name + ".md"), "w") as f:
        f.write(text + "\n")
    print(text)
    print(f"\nwrote {plot} and {os.path.join(out, name + '.md')}")


if __name__ == "__main__":
    main()

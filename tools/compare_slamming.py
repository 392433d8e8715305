#!/usr/bin/python3
"""Compare slamming runs (water entry) with their references: PNG plots + a markdown summary.

Usage: tools/compare_slamming.py CASE [--out DIR] LABEL=RUN_DIRECTORY [LABEL=RUN_DIRECTORY ...]

CASE is one of
  cylinder   scenes/cylinder_slamming_2d.json: the slamming coefficient C_s = F / (rho V^2 D / 2)
             (bodies/cylinder.csv, force_coefficient_y) against the penetration s/D beside the curve of
             Campbell & Weynberg (1980) and the first-contact values of Wagner (2 pi) and von Karman (pi);
             the sensors' C_p (bodies/cylinder_pressure.csv), raw
  wedge      scenes/wedge_slamming_2d.json: C_p along the wedge (bodies/wedge_pressure.csv) in the similarity
             coordinate (distance from the apex along the face) / (V t), averaged over 0.03-0.05 s, beside
             the similarity solution's C_p (tests/data/slamming_wedge_similarity_cp.csv) and its peak (C_p = 6.927
             at 2.849 V t from the apex; Zhao & Faltinsen 1993), the RMS difference over the wetted length;
             the vertical force F / (rho V^3 t) beside the similarity solution's 13.83 and Wagner's 23.25
             (averaged over 0.03-0.05 s, and as the slope of a line fitted over 0.02-0.06 s)
  wedge_drop scenes/wedge_drop_2d.json: the free-falling wedge's downward velocity and vertical force per
             metre (bodies/wedge.csv) against the drop test of Zhao, Faltinsen & Aarsnes (1996), whose
             force on its 0.2 m measuring section is taken per metre; RMS differences over 0-25 ms and the
             force's peak with its time

The first two scenes drive the body at V = 1 m/s from first contact at t = 0 with gravity off.
Reference data: tests/data/slamming_*.md (each gives its source). Writes CASE_slamming.png and
CASE_slamming.md into --out (default: the first run directory) and prints the markdown.
Example:
  build/impulse run scenes/wedge_slamming_2d.json --out out/wedge
  tools/compare_slamming.py wedge --out docs/figures dp=0.005=out/wedge
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_cases  # noqa: E402  (the run readers)

SPEED = 1.0  # m/s, both scenes
DIAMETER = 0.11  # m, cylinder_slamming_2d
WEDGE_BREADTH = 0.5  # m, wedge_slamming_2d: the load reference length
DEADRISE = math.radians(30.0)
SIMILARITY_PEAK_CP = 6.927  # tests/data/slamming_wedge_similarity.md
SIMILARITY_PEAK_AT = (1.0 + 0.4243) / math.sin(DEADRISE)  # V t from the apex along the face
SIMILARITY_FORCE = 13.83  # F / (rho V^3 t), both faces
WAGNER_WEDGE_FORCE = math.pi ** 3 / (4.0 * math.tan(DEADRISE) ** 2)  # F / (rho V^3 t), both faces
SIMILARITY_PROFILE = "slamming_wedge_similarity_cp.csv"  # C_p along the face, tests/data/slamming_wedge_similarity.md
SIMILARITY_SPRAY_ROOT = 3.06  # V t from the apex along the face: the end of the wetted length, the same file


def campbell_weynberg(s_over_d):
    """tests/data/slamming_cylinder_campbell_weynberg.md."""
    return 5.15 * (1.0 / (1.0 + 19.0 * s_over_d) + 0.107 * s_over_d)


def cylinder_measures(run):
    """s/D and C_s of the frames, and over 0.1 <= s/D <= 0.5: the RMS difference from Campbell & Weynberg,
    the curve's mean and the impulse integral of C_s d(s/D)."""
    body = compare_cases.table(os.path.join(run, "bodies", "cylinder.csv"))
    if "force_coefficient_y" not in body or "penetration_m" not in body:
        sys.exit(f"compare_slamming: {run}/bodies/cylinder.csv needs a load_reference and /output/still_water_level")
    s_over_d = body["penetration_m"] / DIAMETER
    cs = body["force_coefficient_y"]
    band = (s_over_d >= 0.1) & (s_over_d <= 0.5)
    rms = math.sqrt(float(np.mean((cs[band] - campbell_weynberg(s_over_d[band])) ** 2)))
    return s_over_d, cs, rms, float(np.mean(campbell_weynberg(s_over_d[band]))), float(np.trapz(cs[band], s_over_d[band]))


def compare_cylinder(runs):
    fig, (ax, axp) = plt.subplots(1, 2, figsize=(12, 4.5))
    s = np.linspace(0.0, 0.6, 301)
    ax.plot(s, campbell_weynberg(s), "k-", lw=1, label="Campbell & Weynberg (1980)")
    ax.plot([0.0], [2.0 * math.pi], "k^", label="Wagner, 2π")
    ax.plot([0.0], [math.pi], "kv", label="von Kármán, π")
    lines = []
    for label, run in runs:
        s_over_d, cs, rms, mean, impulse = cylinder_measures(run)
        ax.plot(s_over_d, cs, lw=0.8, label=label)
        lines.append(f"- {label}: RMS |C_s − Campbell & Weynberg| over 0.1 ≤ s/D ≤ 0.5 at the frames {rms:.3f} "
                     f"(the curve's mean there {mean:.3f}); ∫ C_s d(s/D) over 0.1–0.5 {impulse:.3f} (the curve 0.415)")
        pressure = os.path.join(run, "bodies", "cylinder_pressure.csv")
        if os.path.exists(pressure):
            p = compare_cases.table(pressure)
            for key in (k for k in p if k.startswith("cp_")):
                axp.plot(p["time_s"], p[key], lw=0.7, label=f"{label} {key}")
    ax.set_title("Cylinder slamming at constant speed")
    compare_cases.label_axes(ax, "penetration s/D", "C_s = F / (ρ V² D / 2)", (0.0, 0.6))
    axp.set_title("Pressure sensors (raw signal)")
    compare_cases.label_axes(axp, "t (s)", "C_p = p / (ρ V² / 2)")
    return fig, lines


def sensor_distances(header):
    """Distance from the apex along the face of each p_<dx>_<dy>_Pa column (the body frame's origin is
    the centroid; the first sensor's offset fixes the apex)."""
    offsets = [tuple(float(v) for v in key[2:-3].split("_")) for key in header if key.startswith("p_")]
    apex_y = offsets[0][1] - offsets[0][0] * math.tan(DEADRISE)
    return np.array([math.hypot(dx, dy - apex_y) for dx, dy in offsets])


def wedge_measures(run):
    """Over 0.03 <= t <= 0.05 s: the force coefficient F / (rho V^3 t) of every frame, averaged, and the C_p
    profile of every sensor row interpolated to the similarity coordinate xi and averaged: (xi, profile,
    force, the body CSV)."""
    with open(os.path.join(run, "bodies", "wedge_pressure.csv")) as f:
        header = next(csv.reader(f))
    p = compare_cases.table(os.path.join(run, "bodies", "wedge_pressure.csv"))
    cp = np.array([p[k] for k in header if k.startswith("cp_")]).T
    distance = sensor_distances(header)
    xi = np.arange(0.0, 4.0001, 0.05)
    rows = np.where((p["time_s"] >= 0.03) & (p["time_s"] <= 0.05))[0]
    profile = np.mean([np.interp(xi, distance / (SPEED * p["time_s"][k]), cp[k], right=0.0) for k in rows], axis=0)
    body = compare_cases.table(os.path.join(run, "bodies", "wedge.csv"))
    window = (body["time_s"] >= 0.03) & (body["time_s"] <= 0.05)
    force = np.mean(body["force_coefficient_y"][window] * WEDGE_BREADTH / (2.0 * SPEED * body["time_s"][window]))
    return xi, profile, float(force), body


def wedge_force_fit(body):
    """The straight line F / (rho V^2) = C V (t - t0) fitted to the frames over 0.02-0.06 s: its slope C
    (the similarity solution's F / (rho V^3 t), less sensitive to the frames' noise than one window's
    mean) and its onset t0 (s; the delay of a resolved contact)."""
    fit = (body["time_s"] >= 0.02) & (body["time_s"] <= 0.06)
    slope, intercept = np.polyfit(body["time_s"][fit], body["force_coefficient_y"][fit] * WEDGE_BREADTH / 2.0, 1)
    return float(slope / SPEED), float(-intercept / slope)


def similarity_profile():
    """The similarity solution's C_p against the distance from the apex along the face over V t, from the
    apex to the jet's cut (tests/data/slamming_wedge_similarity_cp.csv)."""
    reference = compare_cases.reference(SIMILARITY_PROFILE)
    return reference["s_over_Vt"], reference["cp"]


def profile_rms(xi, profile):
    """RMS of (run - similarity solution) over the wetted length (apex to the spray root), at the
    reference's points."""
    s, cp = similarity_profile()
    s, cp = s[s <= SIMILARITY_SPRAY_ROOT], cp[s <= SIMILARITY_SPRAY_ROOT]
    return float(np.sqrt(np.mean((np.interp(s, xi, profile) - cp) ** 2)))


def compare_wedge(runs):
    fig, (ax, axf) = plt.subplots(1, 2, figsize=(12, 4.5))
    ax.plot([SIMILARITY_PEAK_AT], [SIMILARITY_PEAK_CP], "k*", ms=10, label="similarity solution's peak")
    s, cp = similarity_profile()
    ax.plot(s, cp, "k-", lw=1, label="similarity solution")
    lines = []
    for label, run in runs:
        xi, profile, force, body = wedge_measures(run)
        k = int(np.argmax(profile))
        rms = profile_rms(xi, profile)
        ax.plot(xi, profile, lw=0.8, label=label)
        slope, onset = wedge_force_fit(body)
        lines.append(f"- {label}: F / (ρ V³ t) {force:.2f} ({100.0 * (force / SIMILARITY_FORCE - 1.0):+.1f} %), "
                     f"a line's slope over 0.02-0.06 s {slope:.2f} ({100.0 * (slope / SIMILARITY_FORCE - 1.0):+.1f} %) "
                     f"from t0 = {1e3 * onset:.1f} ms; peak "
                     f"C_p {profile[k]:.2f} ({100.0 * (profile[k] / SIMILARITY_PEAK_CP - 1.0):+.0f} %) at {xi[k]:.2f} V t "
                     f"along the face (the similarity solution: {SIMILARITY_PEAK_CP} at {SIMILARITY_PEAK_AT:.3f}); "
                     f"RMS C_p - similarity solution over the wetted length {rms:.3f} "
                     f"({100.0 * rms / SIMILARITY_PEAK_CP:.1f} % of the peak)")
        axf.plot(body["time_s"], body["force_coefficient_y"] * WEDGE_BREADTH / 2.0 / SPEED, lw=0.8, label=label)
    t = np.linspace(0.0, 0.06, 50)
    axf.plot(t, WAGNER_WEDGE_FORCE * SPEED * t, "k:", lw=1, label=f"Wagner, {WAGNER_WEDGE_FORCE:.2f} ρ V³ t")
    axf.plot(t, SIMILARITY_FORCE * SPEED * t, "k-", lw=1, label=f"similarity solution, {SIMILARITY_FORCE} ρ V³ t")
    ax.set_title("30° wedge at constant speed: C_p along the face, 0.03–0.05 s")
    compare_cases.label_axes(ax, "distance from the apex along the face / (V t)", "C_p = p / (ρ V² / 2)", (0.0, 4.0))
    axf.set_title("Vertical force")
    compare_cases.label_axes(axf, "t (s)", "F / (ρ V²)  (m)")
    return fig, lines


DROP_SECTION = 0.2  # m, the drop test's force-measuring section (tests/data/wedge_drop_zhao1996.md)


def wedge_drop_measures(run, force_ref, speed_ref):
    """The run's time, downward speed and force per metre, with the RMS differences from the experiment at
    its sample times (0-25 ms) and the force's peak and its time."""
    body = compare_cases.table(os.path.join(run, "bodies", "wedge.csv"))
    t, speed, force = body["time_s"], -body["v_m_per_s"], body["fluid_force_y_N_per_m"]
    if t[-1] < force_ref["t_s"][-1] - 1e-6:
        sys.exit(f"compare_slamming: {run} ends at {t[-1]:.4f} s, before the experiment's {force_ref['t_s'][-1]} s")
    measured = force_ref["measured_N"] / DROP_SECTION
    force_rms = math.sqrt(float(np.mean((np.interp(force_ref["t_s"], t, force) - measured) ** 2)))
    speed_rms = math.sqrt(float(np.mean((np.interp(speed_ref["t_s"], t, speed) - speed_ref["velocity_down_m_per_s"]) ** 2)))
    k = int(np.argmax(np.where(t <= force_ref["t_s"][-1], force, -np.inf)))
    return t, speed, force, force_rms, speed_rms, float(force[k]), float(t[k]), float(np.interp(0.025, t, speed))


def compare_wedge_drop(runs):
    force_ref = compare_cases.reference("wedge_drop_zhao1996_force.csv")
    speed_ref = compare_cases.reference("wedge_drop_zhao1996_velocity.csv")
    fig, (axv, axf) = plt.subplots(1, 2, figsize=(12, 4.5))
    axv.errorbar(speed_ref["t_s"], speed_ref["velocity_down_m_per_s"], yerr=0.05, fmt="ko", ms=3,
                 label="experiment (Zhao et al. 1996, read by eye ±0.05 m/s)")
    axf.errorbar(force_ref["t_s"], force_ref["measured_N"] / DROP_SECTION, yerr=250.0 / DROP_SECTION, fmt="ko", ms=3,
                 label="experiment, measuring section per metre (±1.25 kN/m)")
    axf.plot(force_ref["t_s"], force_ref["nonlinear_2d_N"] / DROP_SECTION, "k--", lw=1, label="Zhao et al.'s nonlinear 2D")
    peak = int(np.argmax(force_ref["measured_N"]))
    lines = [f"- experiment: force peak {force_ref['measured_N'][peak] / DROP_SECTION / 1e3:.2f} kN/m at "
             f"{1e3 * force_ref['t_s'][peak]:.1f} ms; speed at 25 ms {speed_ref['velocity_down_m_per_s'][-1]:.2f} m/s"]
    for label, run in runs:
        t, speed, force, force_rms, speed_rms, fmax, tmax, v25 = wedge_drop_measures(run, force_ref, speed_ref)
        axv.plot(t, speed, lw=0.8, label=label)
        axf.plot(t, force, lw=0.8, label=label)
        lines.append(f"- {label}: RMS difference over 0-25 ms: force {force_rms / 1e3:.2f} kN/m, speed {speed_rms:.3f} m/s; "
                     f"force peak {fmax / 1e3:.2f} kN/m at {1e3 * tmax:.1f} ms; speed at 25 ms {v25:.2f} m/s")
    axv.set_title("30° wedge drop: downward speed")
    compare_cases.label_axes(axv, "t (s)", "speed (m/s)", (0.0, 0.025))
    axf.set_title("Vertical force per metre")
    compare_cases.label_axes(axf, "t (s)", "F (N/m)", (0.0, 0.025))
    return fig, lines


CASES = {"cylinder": compare_cylinder, "wedge": compare_wedge, "wedge_drop": compare_wedge_drop}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("case", choices=sorted(CASES))
    parser.add_argument("runs", nargs="+", help="LABEL=RUN_DIRECTORY")
    parser.add_argument("--out", help="where the PNG and markdown go (default: the first run directory)")
    args = parser.parse_args()
    runs = compare_cases.labelled_runs(args.runs)
    out = args.out or runs[0][1]
    os.makedirs(out, exist_ok=True)
    fig, lines = CASES[args.case](runs)
    name = f"{args.case}_slamming"
    fig.tight_layout()
    fig.savefig(os.path.join(out, name + ".png"), dpi=110)
    text = "\n".join(lines)
    with open(os.path.join(out, name + ".md"), "w") as f:
        f.write(text + "\n")
    print(text)
    print(f"\nwrote {os.path.join(out, name + '.png')} and {os.path.join(out, name + '.md')}")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
# Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
"""Validation report of the free box in beam waves (called by scripts/validate).

    validation_report.py DOCS_DIR (TAG TITLE SCENARIO.yaml HYDRO.csv RAO.csv)...

HYDRO.csv (vessel_sim hydro): a_jk, b_jk, F_j per period. RAO.csv (vessel_sim sweep over
waves.period): the time-domain steady amplitudes and phases. The linear frequency-domain
response of the same section, at the body origin o (calm waterline centre),

    [-w^2 (M + A) + i w (B + B_m) + C] X = F A_w,

with M the rigid-body mass matrix about o, C = diag(k_m, rho g B_wl, m g GM) the mooring and
hydrostatic stiffness (box with optional bilge radius, in closed form: GM = KB + BM - KG), B_m
the mooring damping, is compared with the time-domain RAOs; the Haskind relation
|F_j| = g sqrt(rho b_jj / w) (symmetric section) checks the excitation against the damping.
One section per case; writes DOCS_DIR/validation.md and
DOCS_DIR/img/validation_<TAG>_{rao,coefficients}.png.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def box_hydrostatics(b_wl, t, r):
    """Area, centroid depth z_B (< 0) and waterplane BM of a box with keel bilges of radius r.
    Each bilge removes the spandrel (1 - pi/4) r^2 whose centroid lies 0.2234 r =
    r (10 - 3 pi) / (3 (4 - pi)) from the corner along each axis."""
    a_c = (1 - math.pi / 4) * r * r
    area = b_wl * t - 2 * a_c
    first = -b_wl * t * t / 2 - 2 * a_c * (-t + r * (10 - 3 * math.pi) / (3 * (4 - math.pi)))
    return area, first / area, b_wl**3 / 12 / area


def case_report(tag, title, scenario_path, hydro_path, rao_path, docs):
    sc = yaml.safe_load(open(scenario_path))
    g = float(sc.get("gravity", 9.80665))
    rho = float(sc["outer_flow"]["density"])
    hull = sc["body"]["hull"]
    if hull["type"] != "box":
        sys.exit("validation_report: the report's hydrostatics are for a box hull")
    b_wl, t = float(hull["breadth"]), float(hull["draught"])
    area, z_b, bm = box_hydrostatics(b_wl, t, float(hull.get("bilge_radius", 0.0)))
    m = float(sc["body"]["mass"])
    yg, zg = (float(v) for v in sc["body"]["cog"])
    ig = float(sc["body"]["roll_inertia"])
    km = float(sc["mooring"]["sway_stiffness"])
    cm = float(sc["mooring"]["sway_damping"])
    if abs(m - rho * area) > 1e-5 * m or sc.get("tanks"):
        sys.exit(f"validation_report: {scenario_path}: expects a freely floating box without "
                 f"tanks (mass {m} vs rho A = {rho * area})")
    # the closed-form hydrostatics use the displacement rho A (the mass differs by < 1e-5)
    mass = np.array([[m, 0, -m * zg], [0, m, m * yg], [-m * zg, m * yg, ig + m * (yg**2 + zg**2)]])
    gm = z_b + bm - zg
    stiff = np.diag([km, rho * g * b_wl, rho * area * g * gm])
    damp = np.diag([cm, 0.0, 0.0])

    h = read_csv(hydro_path)
    r = read_csv(rao_path)
    order = np.argsort(h["period"])
    h = {k: v[order] for k, v in h.items()}
    rorder = np.argsort(r["waves.period"])
    r = {k: v[rorder] for k, v in r.items()}
    # The time-domain periods must be among the table's (which may be finer, for the curve).
    match = []
    for p in r["waves.period"]:
        i = int(np.argmin(np.abs(h["period"] - p)))
        if abs(h["period"][i] - p) > 1e-9 * p:
            sys.exit(f"validation_report: period {p} s of the sweep is not in the hydro table")
        match.append(i)
    match = np.array(match)

    names = ("sway", "heave", "roll")
    pred = np.zeros((len(h["period"]), 3), dtype=complex)
    a_nd = np.zeros((len(h["period"]), 3))
    b_nd = np.zeros((len(h["period"]), 3))
    haskind = np.zeros((len(h["period"]), 3))
    for i, w in enumerate(h["omega"]):
        a = np.array([[h[f"a{j}{k}"][i] for k in (2, 3, 4)] for j in (2, 3, 4)])
        b = np.array([[h[f"b{j}{k}"][i] for k in (2, 3, 4)] for j in (2, 3, 4)])
        f = np.array([h[f"F{j}_abs"][i] * np.exp(1j * h[f"F{j}_phase"][i]) for j in (2, 3, 4)])
        lhs = -(w**2) * (mass + a) + 1j * w * (b + damp) + stiff
        pred[i] = np.linalg.solve(lhs, f)
        scale = [rho * b_wl * t, rho * b_wl * t, rho * b_wl**4]
        for j in range(3):
            a_nd[i, j] = a[j, j] / scale[j]
            b_nd[i, j] = b[j, j] / (scale[j] * w)
            haskind[i, j] = abs(f[j]) / (g * math.sqrt(rho * max(b[j, j], 0.0) / w)) - 1

    wf = h["omega"]  # the table's (fine) frequencies
    kf = wf**2 / g
    w = wf[match]  # the time-domain cases'
    k = w**2 / g
    eta = r["wave.probe0.eta.amp"]
    td, curve = {}, {}
    for j, n in enumerate(names):
        norm = k if n == "roll" else np.ones_like(k)
        td[n] = (r[f"{n}.amp"] / eta / norm,
                 np.angle(np.exp(1j * (r[f"{n}.phase"] - r["wave.probe0.eta.phase"]))))
        td[n + ".pred"] = (np.abs(pred[match, j]) / norm, np.angle(pred[match, j]))
        normf = kf if n == "roll" else np.ones_like(kf)
        curve[n] = (np.abs(pred[:, j]) / normf, np.angle(pred[:, j]))

    os.makedirs(os.path.join(docs, "img"), exist_ok=True)
    fig, ax = plt.subplots(2, 3, figsize=(12, 6.5), sharex=True)
    labels = ("sway |Y|/A", "heave |Z|/A", "roll |R|/(kA)")
    for j, n in enumerate(names):
        amp, ph = td[n]
        pamp, pph = curve[n]
        ax[0, j].plot(wf, pamp, "-", color="C0", label="frequency domain (hydro table)")
        ax[0, j].plot(w, amp, "o", color="C1", label="time domain (sweep)")
        ax[0, j].set_title(labels[j])
        unw = np.unwrap(pph)
        unw -= 2 * np.pi * np.round(np.mean(unw) / (2 * np.pi))  # the branch nearest 0
        ax[1, j].plot(wf, np.degrees(unw), "-", color="C0")
        # the points on the curve's branch (phases are defined modulo 360°)
        ref = np.interp(w, wf[::-1], unw[::-1])
        ax[1, j].plot(w, np.degrees(ref + np.angle(np.exp(1j * (ph - ref)))), "o", color="C1")
        ax[1, j].set_xlabel("wave frequency w [rad/s]")
    ax[0, 0].legend(fontsize=8)
    ax[1, 0].set_ylabel("phase vs wave at y = 0 [deg]")
    fig.suptitle(f"{title}, free in regular beam waves (H = {float(sc['waves']['height']):g} m)")
    fig.tight_layout()
    fig.savefig(os.path.join(docs, "img", f"validation_{tag}_rao.png"), dpi=100)
    plt.close(fig)

    fig, ax = plt.subplots(1, 3, figsize=(12, 3.8))
    nd = wf**2 * b_wl / (2 * g)
    titles = ("sway a22/(rho B T), b22/(rho B T w)", "heave a33/(rho B T), b33/(rho B T w)",
              "roll a44/(rho B^4), b44/(rho B^4 w)")
    for j in range(3):
        ax[j].plot(nd, a_nd[:, j], "o-", label="a")
        ax[j].plot(nd, b_nd[:, j], "s-", label="b")
        ax[j].set_title(titles[j], fontsize=9)
        ax[j].set_xlabel("w^2 B / 2g")
    ax[0].legend()
    fig.tight_layout()
    fig.savefig(os.path.join(docs, "img", f"validation_{tag}_coefficients.png"), dpi=100)
    plt.close(fig)

    def rel(n):
        return td[n][0] / td[n + ".pred"][0] - 1

    def dph(n):
        return np.degrees(np.angle(np.exp(1j * (td[n][1] - td[n + ".pred"][1]))))

    # The outer flow's memory as the run used it (its defaults scale with the hull).
    with open(os.path.join(os.path.dirname(rao_path), "case_0", "summary.json")) as f:
        outer = json.load(f)["outer_flow"]
    lines = [
        f"## {title}",
        "",
        f"{description(sc, scenario_path, km, cm, gm, outer)}",
        "",
        f"![RAO](img/validation_{tag}_rao.png)",
        "",
        "| T [s] | ω [rad/s] | sway/A TD | FD | heave/A TD | FD | roll/kA TD | FD | "
        "max amplitude diff. | max phase diff. [°] |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for i in range(len(w)):
        worst = max(abs(rel(n)[i]) for n in names)
        worst_ph = max(abs(dph(n)[i]) for n in names)
        lines.append(
            f"| {r['waves.period'][i]:.2f} | {w[i]:.3f} | {td['sway'][0][i]:.4f} | "
            f"{td['sway.pred'][0][i]:.4f} | {td['heave'][0][i]:.4f} | "
            f"{td['heave.pred'][0][i]:.4f} | {td['roll'][0][i]:.4f} | "
            f"{td['roll.pred'][0][i]:.4f} | {100 * worst:.2f} % | {worst_ph:.2f} |")
    summary = {n: (np.max(np.abs(rel(n))), np.max(np.abs(dph(n)))) for n in names}
    lines += [
        "",
        "Largest differences over the periods: " + ", ".join(
            f"{n} {100 * summary[n][0]:.2f} % / {summary[n][1]:.2f}°" for n in names) + ".",
        "",
        "Coefficients (`vessel_sim hydro`) at the same periods:",
        "",
        f"![coefficients](img/validation_{tag}_coefficients.png)",
        "",
        "| ω²B/2g | a22/ρBT | b22/ρBTω | a33/ρBT | b33/ρBTω | a44/ρB⁴ | b44/ρB⁴ω | "
        "Haskind F2 | F3 | F4 |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for i in match:
        lines.append(
            f"| {nd[i]:.3f} | {a_nd[i, 0]:.4f} | {b_nd[i, 0]:.4f} | {a_nd[i, 1]:.4f} | "
            f"{b_nd[i, 1]:.4f} | {a_nd[i, 2]:.5f} | {b_nd[i, 2]:.5f} | "
            f"{100 * haskind[i, 0]:+.2f} % | {100 * haskind[i, 1]:+.2f} % | "
            f"{100 * haskind[i, 2]:+.2f} % |")
    lines += [
        "",
        "Haskind columns: |F_j| / (g √(ρ b_jj/ω)) − 1.",
        "",
    ]
    # Where the largest differences are, and why (read off the tables above).
    worst_i = int(np.argmax([max(abs(rel(n)[i]) for n in names) for i in range(len(w))]))
    j_h = int(np.unravel_index(np.argmax(np.abs(haskind)), haskind.shape)[1])
    i_h = int(np.unravel_index(np.argmax(np.abs(haskind)), haskind.shape)[0])
    lines += [
        f"Largest amplitude difference at T = {r['waves.period'][worst_i]:g} s; largest "
        f"Haskind deviation in {names[j_h]} at ω²B/2g = {nd[i_h]:.3f}, where "
        f"b{j_h + 2}{j_h + 2}/(ρ B^n ω) = {b_nd[i_h, j_h]:.2e}.",
        "",
    ]
    return lines, summary, float(np.max(np.abs(haskind)))


def description(sc, path, km, cm, gm, outer):
    hull = sc["body"]["hull"]
    r = float(hull.get("bilge_radius", 0.0))
    of = sc["outer_flow"]
    return (
        f"Box B = {float(hull['breadth']):g} m, T = {float(hull['draught']):g} m"
        + (f", bilge radius {r:g} m" if r > 0 else "")
        + f", mass = displacement, KG from cog z = {float(sc['body']['cog'][1]):g} m "
        f"(GM = {gm:.3f} m), roll inertia {float(sc['body']['roll_inertia']):g} kg·m²/m about "
        f"G, sway mooring {km:g} N/m and {cm:g} N·s/m, no tank; Δt = "
        f"{float(sc['simulation']['time_step']):g} s, T_mem = {float(outer['memory_length']):.4g} s"
        f" ({outer['memory_window']} window), {outer['panels']} {outer['hull_elements']} "
        f"panels of at most {float(of['max_panel_length']):g} m (clustering "
        f"{float(outer['panel_clustering']):g}), memory precision {outer['memory_precision']} "
        f"(`{os.path.relpath(path)}`).")


HEADER = [
    "# Validation: free sections in regular beam waves",
    "",
    "Generated by `scripts/validate` (do not edit by hand; tables in out/validation/).",
    "",
    "**What is compared.** The time-domain runs (`vessel_sim sweep`: body-exact hydrostatics "
    "and Froude–Krylov, radiation and diffraction through the transient Green function with "
    "`mean_position` memory, RK4, steady amplitudes by harmonic fit over the last 5 periods) "
    "against the linear frequency-domain response [−ω²(M + A) + iω(B + B_m) + C] X = F with "
    "the section's own a_jk(ω), b_jk(ω) and F_j(ω) from `vessel_sim hydro` (forced sway, "
    "heave and roll and the fixed section in waves, on the same outer-flow model) and the "
    "hydrostatic stiffness in closed form. This validates the time-domain equations of motion "
    "(rigid-body inertia about o, hydrostatics, the outer flow's acceleration-linear and "
    "memory parts, the incident-wave data, the coupling) against the classical "
    "frequency-domain theory of the same hydrodynamics. The Haskind relation "
    "|F_j| = g √(ρ b_jj/ω) (symmetric section) ties the diffraction run to the radiation runs. "
    "Not compared here: experiments (no measured data set is in the repository yet; Vugts' "
    "1968 B/T = 2 box is the natural next reference) and the tanks (their own validation: "
    "docs/tank_flow.md, docs/linear_sloshing.md).",
    "",
    "**Reading the differences.** Near a lightly damped resonance the comparison is sensitive "
    "to the run length (the free transient started by the wave ramp must have decayed: the "
    "full-scale roll resonance near 13 s has ζ ≈ 0.02, ~100 s per e-fold, hence 1500 s runs; at "
    "400 s the difference there was 10 %) and to tiny shifts of a sharp peak. A relative "
    "Haskind deviation is large where the damping and the excitation of that mode nearly "
    "vanish (full-scale roll at short waves: b44 ≈ 1e-5 ρB⁴ω).",
    "",
]


def main():
    args = sys.argv[1:]
    if len(args) < 6 or (len(args) - 1) % 5:
        sys.exit(__doc__)
    docs, cases = args[0], [args[i:i + 5] for i in range(1, len(args), 5)]
    lines = list(HEADER)
    for tag, title, scenario, hydro, rao in cases:
        section, summary, haskind = case_report(tag, title, scenario, hydro, rao, docs)
        lines += section
        for n, (amp, ph) in summary.items():
            print(f"validation {tag}: {n}: largest amplitude difference {100 * amp:.2f} %, "
                  f"phase {ph:.2f} deg")
        print(f"validation {tag}: largest |Haskind - 1| {100 * haskind:.2f} %")
    with open(os.path.join(docs, "validation.md"), "w") as f:
        f.write("\n".join(lines))
    print(f"wrote {os.path.join(docs, 'validation.md')}")


if __name__ == "__main__":
    main()

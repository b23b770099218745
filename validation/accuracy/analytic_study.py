#!/usr/bin/python3
"""Error against run time for cases with known answers (issue P7).

Runs real gouge scenes at a ladder of timesteps and compares with the
analytic solution of the continuous problem:

  oscillator  one free disk between two fixed ones, both contacts closed:
              x(t) = A cos(w t), w = sqrt(2 kn / m). Measured: the period
              (from zero crossings) and the position after 5 periods.
  collision   two equal disks head-on, linear spring (+ dashpot for e < 1):
              duration pi / w_d with w_d = sqrt(kn/m_eff - (cn / 2 m_eff)^2),
              restitution e as set.
  incline     a disk on a flat wall inclined at 30 degrees under gravity:
              with rotation blocked (a block) and mu 0.2 it slides at
              g (sin t - mu cos t); with free rotation and mu 0.3 it rolls
              without slip at (2/3) g sin t; with rotation blocked it sticks
              for tan t < mu and slides above (the onset, checked at
              tan t = mu -+ 0.02).
  healing    a block resting on a flat floor under gravity, its contact
              healing (contact_healing, mu0 0.3, b 0.01, t0 1 ms, form log):
              mu(t) = mu0 + b ln(t / t0) for t >= t0, the age counted from the
              contact's formation at t = 0. Measured: mu after 100 t0.

Writes out/accuracy_analytic/analytic.json (errors, run times, fitted orders)
and validation/accuracy/analytic_work_precision.png (error against cost,
log-log). The cost axis is the number of steps: these runs take 20-100 ms,
most of it writing a sample every step, so their wall time (kept in the
JSON) measures the output, not the integrator. The JSON summary is copied to validation/accuracy/analytic.json.

  /usr/bin/python3 validation/accuracy/analytic_study.py [--gouge build/bin/gouge]
"""
import argparse
import json
import math
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
import gouge_h5  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))

R = 1e-3  # m, disk radius
RHO = 2650.0  # kg/m^3
KN = 1e5  # N/m
MASS = RHO * math.pi * R * R * 1.0  # disk of unit thickness


def scene(particles, dt, steps, every, probes, extra_law=""):
    probe_yaml = "".join(f"\n    - {{type: probe, particle: {p}}}" for p in probes)
    return f"""plugins: [collider, cundall_strack, integrator, basic_measurements]
time: {{dt: {dt!r} s}}
particles:{particles}
engines:
  - type: verlet_collider
  - type: force_resetter
  - {{type: cundall_strack, kn: {KN} N/m, friction: 0.3{extra_law}}}
  - type: newton
run: {{steps: {steps}}}
output:
  every: {every}
  measure:{probe_yaml}
"""


def disk(x, vx=0.0, group="gouge", blocked=""):
    b = f", blocked_dofs: {blocked}" if blocked else ""
    return (f"\n  - {{type: inline, group: {group}, density: {RHO} kg/m^3, xyr: [[{x!r} m, 0 m, {R} m]], "
            f"velocity: [{vx!r} m/s, 0 m/s]{b}}}")


def run(gouge, workdir, name, text):
    path = os.path.join(workdir, name + ".yaml")
    with open(path, "w") as f:
        f.write(text)
    out = os.path.join(workdir, name + ".h5")
    subprocess.run([gouge, "run", path, "-o", out, "-q"], check=True)
    at = gouge_h5.attrs(out)
    # The run loop's wall time (stepping and output), without the process
    # start and plugin loading that dominate runs this small.
    return gouge_h5.series(out), float(at["wall_seconds"]), at


def crossings(t, x):
    """Times where x changes sign, by linear interpolation."""
    s = np.sign(x)
    i = np.nonzero(s[:-1] * s[1:] < 0)[0]
    return t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])


def oscillator(gouge, workdir, n_per_period):
    w = math.sqrt(2 * KN / MASS)
    T = 2 * math.pi / w
    d0, A = 1e-5, 2e-6  # overlap at rest, amplitude (both contacts stay closed)
    gap = 2 * R - d0
    rows = []
    for n in n_per_period:
        dt = T / n
        steps = 5 * n
        parts = disk(-gap, group="ends", blocked="xyZ") + disk(gap, group="ends", blocked="xyZ") + disk(A)
        s, wall, _ = run(gouge, workdir, f"osc_{n}", scene(parts, dt, steps, 1, [2]))
        t, x = s["time"], s["p2_x"]
        zc = crossings(t, x)
        period = 2 * np.mean(np.diff(zc))
        rows.append({
            "steps_per_period": n, "dt": dt, "dt_over_period": 1 / n, "wall_s": wall, "steps": steps,
            "period_rel_error": abs(period - T) / T,
            "position_error_after_5T": abs(x[-1] - A * math.cos(w * t[-1])) / A,
        })
    return {"case": "oscillator", "period": T, "rows": rows}


def collision(gouge, workdir, n_per_contact, e):
    m_eff = MASS / 2
    w0 = math.sqrt(KN / m_eff)
    # The linear dashpot that gives restitution e: cn = 2 beta sqrt(kn m_eff),
    # beta = -ln e / sqrt(pi^2 + ln^2 e).
    beta = 0.0 if e >= 1 else -math.log(e) / math.sqrt(math.pi ** 2 + math.log(e) ** 2)
    wd = w0 * math.sqrt(1 - beta ** 2)
    tc = math.pi / wd
    v0 = 0.01
    law = "" if e >= 1 else f", restitution: {e}"
    rows = []
    for n in n_per_contact:
        dt = tc / n
        gap0 = 0.1 * R
        steps = int((gap0 / v0 + 2 * tc) / dt)
        parts = disk(0.0, v0) + disk(2 * R + gap0)
        s, wall, _ = run(gouge, workdir, f"col_e{e}_{n}", scene(parts, dt, steps, 1, [0, 1], law))
        t = s["time"]
        overlap = 2 * R - (s["p1_x"] - s["p0_x"])
        zc = crossings(t, overlap)
        duration = zc[1] - zc[0] if len(zc) >= 2 else float("nan")
        e_num = (s["p1_vx"][-1] - s["p0_vx"][-1]) / v0
        rows.append({
            "steps_per_contact": n, "dt": dt, "wall_s": wall, "steps": steps,
            "duration_rel_error": abs(duration - tc) / tc,
            "restitution_error": abs(e_num - e),
        })
    return {"case": f"collision_e{e}", "contact_duration": tc, "rows": rows}


def incline_run(gouge, workdir, name, theta, mu, blocked, dt, steps):
    g = 9.81
    n = (-math.sin(theta), math.cos(theta))
    m = MASS
    d0 = m * g * math.cos(theta) / KN  # equilibrium overlap
    c = (n[0] * (R - d0), n[1] * (R - d0))
    text = f"""plugins: [collider, cundall_strack, integrator, body_force, basic_measurements]
domain:
  flat_walls: [{{name: slope, point: [0 m, 0 m], normal: [{n[0]!r}, {n[1]!r}]}}]
time: {{dt: {dt!r} s}}
particles:
  - {{type: inline, density: {RHO} kg/m^3, xyr: [[{c[0]!r} m, {c[1]!r} m, {R} m]], blocked_dofs: "{blocked}"}}
engines:
  - type: force_resetter
  - type: verlet_collider
  - {{type: cundall_strack, kn: {KN} N/m, friction: {mu}}}
  - {{type: body_force, acceleration: [0 m/s^2, -{g} m/s^2]}}
  - type: newton
run: {{steps: {steps}}}
output:
  every: 1
  measure: [{{type: probe, particle: 0}}]
"""
    s, wall, _ = run(gouge, workdir, name, text)
    down = (-math.cos(theta), -math.sin(theta))
    v = s["p0_vx"] * down[0] + s["p0_vy"] * down[1]
    half = len(v) // 2
    a = np.polyfit(s["time"][half:], v[half:], 1)[0]
    return a, wall


def incline(gouge, workdir, n_per_tc):
    g, theta = 9.81, math.radians(30)
    tc = math.pi * math.sqrt(MASS / KN)  # the contact's response time
    cases = {"incline_block_mu0.2": (0.2, "Z", g * (math.sin(theta) - 0.2 * math.cos(theta))),
             "incline_rolling_mu0.3": (0.3, "", 2.0 / 3.0 * g * math.sin(theta))}
    out = []
    for case, (mu, blocked, a_exact) in cases.items():
        rows = []
        for n in n_per_tc:
            dt = tc / n
            steps = 40 * n
            a, wall = incline_run(gouge, workdir, f"{case}_{n}", theta, mu, blocked, dt, steps)
            rows.append({"steps_per_t_c": n, "dt": dt, "wall_s": wall, "steps": steps,
                         "acceleration_rel_error": abs(a - a_exact) / a_exact})
        out.append({"case": case, "acceleration": a_exact, "rows": rows})
    onset = {}
    for label, dmu in (("tan_below_mu", 0.02), ("tan_above_mu", -0.02)):
        mu = math.tan(theta) + dmu
        a, _ = incline_run(gouge, workdir, f"onset_{label}", theta, mu, "Z", tc / 64, 40 * 64)
        onset[label] = {"mu": mu, "acceleration": a,
                        "expected": 0.0 if dmu > 0 else g * (math.sin(theta) - mu * math.cos(theta))}
    return out, onset


def healing(gouge, workdir, n_per_tc):
    """A stuck contact's friction against the healing law's mu0 + b ln(t/t0)."""
    g, mu0, b, t0 = 9.81, 0.3, 0.01, 1e-3
    tc = math.pi * math.sqrt(MASS / KN)
    t_end = 100 * t0
    d0 = MASS * g / KN  # equilibrium overlap on the floor
    rows = []
    for n in n_per_tc:
        dt = tc / n
        steps = int(round(t_end / dt))
        text = f"""plugins: [collider, cundall_strack, contact_memory, integrator, body_force, layer_measurements]
domain:
  flat_walls: [{{name: floor, point: [0 m, 0 m], normal: [0, 1]}}]
time: {{dt: {dt!r} s}}
particles:
  - {{type: inline, density: {RHO} kg/m^3, xyr: [[0 m, {R - d0!r} m, {R} m]], blocked_dofs: "Z"}}
engines:
  - type: force_resetter
  - type: verlet_collider
  - {{type: cundall_strack, kn: {KN} N/m, friction: {mu0}}}
  - {{type: contact_healing, mu0: {mu0}, b: {b}, t0: {t0!r} s}}
  - {{type: body_force, acceleration: [0 m/s^2, -{g} m/s^2]}}
  - type: newton
run: {{steps: {steps}}}
output:
  every: {max(1, steps // 200)}
  measure: [{{type: contact_average, columns: [age, mu]}}]
"""
        s, wall, _ = run(gouge, workdir, f"healing_{n}", text)
        t = s["time"][-1]
        exact = mu0 + b * math.log(max(t / t0, 1.0))
        rows.append({"steps_per_t_c": n, "dt": dt, "wall_s": wall, "steps": steps,
                     "mu_error_at_100_t0": abs(s["mean_mu"][-1] - exact),
                     "age_error_at_100_t0": abs(s["mean_age"][-1] - t) / t})
    return {"case": "healing_contact", "mu_at_100_t0": mu0 + b * math.log(100.0), "rows": rows}


def order(rows, xkey, ykey):
    """Least-squares slope of log(error) on log(dt) over the finer half."""
    x = np.array([r[xkey] for r in rows])
    y = np.array([r[ykey] for r in rows])
    keep = y > 1e-12  # below: round-off, no order to fit
    x, y = x[keep], y[keep]
    if len(x) < 3:
        return float("nan")
    half = np.argsort(x)[: max(3, len(x) // 2 + 1)]
    return float(np.polyfit(np.log(x[half]), np.log(y[half]), 1)[0])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gouge", default=os.path.join(ROOT, "build", "bin", "gouge"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "accuracy_analytic"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    ladder = [16, 32, 64, 128, 256, 512]
    cases = [oscillator(a.gouge, a.out, ladder),
             collision(a.gouge, a.out, ladder, 1.0),
             collision(a.gouge, a.out, ladder, 0.5)]
    inc, onset = incline(a.gouge, a.out, [16, 32, 64, 128, 256])
    cases += inc
    cases.append(healing(a.gouge, a.out, [16, 32, 64, 128, 256]))
    metrics = {"healing_contact": ["mu_error_at_100_t0", "age_error_at_100_t0"],
               "oscillator": ["period_rel_error", "position_error_after_5T"],
               "collision_e1.0": ["duration_rel_error", "restitution_error"],
               "collision_e0.5": ["duration_rel_error", "restitution_error"],
               "incline_block_mu0.2": ["acceleration_rel_error"],
               "incline_rolling_mu0.3": ["acceleration_rel_error"]}
    for c in cases:
        c["order_in_dt"] = {m: order(c["rows"], "dt", m) for m in metrics[c["case"]]}
    summary = {"cases": cases, "stick_slip_onset": onset, "command": "/usr/bin/python3 validation/accuracy/analytic_study.py"}
    for path in (os.path.join(a.out, "analytic.json"), os.path.join(HERE, "analytic.json")):
        with open(path, "w") as f:
            json.dump(summary, f, indent=1)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5))
    axes = axes.ravel()
    for ax, c in zip(axes, cases):
        for m in metrics[c["case"]]:
            cost = [r["steps"] for r in c["rows"]]
            err = [max(r[m], 1e-17) for r in c["rows"]]
            ax.loglog(cost, err, "o-", label=f"{m} (order {c['order_in_dt'][m]:.2f} in dt)")
        ax.set_title(c["case"])
        ax.set_xlabel("steps (the cost; wall times in analytic.json)")
        ax.set_ylabel("error")
        ax.legend(fontsize=7)
        ax.grid(True, which="both", alpha=0.3)
    fig.suptitle("gouge: work-precision, analytic cases (timestep ladders: steps per period, contact or t_c)")
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "analytic_work_precision.png"), dpi=110)
    for c in cases:
        print(c["case"], {k: round(v, 2) for k, v in c["order_in_dt"].items()})
        for r in c["rows"]:
            print("  ", {k: (f"{v:.3g}" if isinstance(v, float) else v) for k, v in r.items()})
    print("onset", onset)


if __name__ == "__main__":
    main()

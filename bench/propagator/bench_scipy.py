#!/usr/bin/env python3
"""ocpaudit's propagation against scipy's solve_ivp (issue 21, item 2), in one run.

The same 40-node planar sail flyby phase (bench_propagator's, written to CSV by it),
the same control reconstruction (barycentric Lagrange through the node controls:
scipy.interpolate.BarycentricInterpolator), the same model (sail2d-polar, beta 0.17),
from the first node to the last with the node times as outputs:
  - ours: odeint-rkf78 and odeint-dopri5 at rtol 1e-11, atol 1e-12 (bench_propagator,
    thread CPU time per propagation);
  - scipy: solve_ivp DOP853 and RK45 at the same tolerances, and DOP853 at the loosest
    tolerance of 1e-11 * 2^-k whose largest node error is at most ours (the same final
    error), each the best CPU time of several runs.
Prints the times, the largest node errors and the ratios. Needs Debian's python3-scipy
(and numpy); says so and exits 0 (skipped) without them.

Usage: bench_scipy.py BENCH_PROPAGATOR
"""
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time

try:
    import numpy as np
    from scipy.integrate import solve_ivp
    from scipy.interpolate import BarycentricInterpolator
except ImportError as e:
    print(f"skipped: {e} (Debian: apt-get install python3-scipy)")
    sys.exit(0)

BETA, MU = 0.17, 1.0
RTOL, ATOL = 1e-11, 1e-12


def ours(bench, csv):
    env = dict(os.environ, OCPAUDIT_BENCH_PHASE_CSV=str(csv))
    out = subprocess.run([bench, "--benchmark_filter=^propagate/odeint-(rkf78|dopri5)/lagrange$",
                          "--benchmark_format=json", "--benchmark_repetitions=3",
                          "--benchmark_report_aggregates_only=true"],
                         env=env, check=True, capture_output=True, text=True).stdout
    rows = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") != "min" and not b["name"].endswith("_median"):
            continue
        name = b["run_name"].split("/")[1]
        # NOTE: bench_propagator measures thread CPU time itself; its "ratio"
        # counter is per_run / base, so per_run = ratio * base_us.
        us = b["ratio"] * b["base_us"]
        if name not in rows or us < rows[name]["us"]:
            rows[name] = {"us": us, "max_error": b["max_error"], "rhs": b["rhs_calls"]}
    return rows


def sail_rhs(control):
    def f(t, y):
        r, _, u, v = y
        a = control(t)
        c, s = np.cos(a), np.sin(a)
        k = BETA * MU / (r * r)
        return [u, v / r, v * v / r - MU / (r * r) + k * c ** 3, -u * v / r + k * c * c * s]
    return f


def scipy_run(t, x, control, method, rtol, atol, repeats):
    calls = [0]
    base = sail_rhs(lambda s: float(control(s)))

    def f(s, y):
        calls[0] += 1
        return base(s, y)

    best, sol = float("inf"), None
    for _ in range(repeats):
        calls[0] = 0
        start = time.process_time()
        sol = solve_ivp(f, (t[0], t[-1]), x[0], method=method, t_eval=t, rtol=rtol, atol=atol)
        best = min(best, time.process_time() - start)
    if not sol.success:
        sys.exit(f"scipy {method} failed: {sol.message}")
    return {"us": best * 1e6, "max_error": float(np.max(np.abs(sol.y.T - x))), "rhs": calls[0]}


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    with tempfile.TemporaryDirectory() as d:
        csv = pathlib.Path(d) / "phase.csv"
        mine = ours(sys.argv[1], csv)
        data = np.loadtxt(csv, delimiter=",", skiprows=1)
    t, x, alpha = data[:, 0], data[:, 1:5], data[:, 5]
    control = BarycentricInterpolator(t, alpha)
    repeats = 5
    rows = [("ocpaudit odeint-rkf78", mine["odeint-rkf78"]), ("ocpaudit odeint-dopri5", mine["odeint-dopri5"])]
    dop = scipy_run(t, x, control, "DOP853", RTOL, ATOL, repeats)
    rows.append(("scipy DOP853, same tolerances", dop))
    rows.append(("scipy RK45, same tolerances", scipy_run(t, x, control, "RK45", RTOL, ATOL, repeats)))
    target = mine["odeint-rkf78"]["max_error"]
    matched, tol = None, RTOL
    for _ in range(12):
        run = scipy_run(t, x, control, "DOP853", tol, tol * ATOL / RTOL, repeats)
        if run["max_error"] <= target:
            matched = run
            break
        tol /= 2.0
    if matched:
        rows.append((f"scipy DOP853, rtol {tol:.3g} (error <= rkf78's)", matched))
    print(f"40-node flyby phase, Lagrange controls, rtol {RTOL:g}, atol {ATOL:g}; CPU time per propagation")
    print(f"{'propagation':<48} {'us':>10} {'rhs calls':>10} {'max node error':>15}")
    for name, r in rows:
        print(f"{name:<48} {r['us']:>10.1f} {r['rhs']:>10.0f} {r['max_error']:>15.3e}")
    ref = mine["odeint-rkf78"]["us"]
    print(f"scipy DOP853 (same tolerances) / ocpaudit odeint-rkf78: {dop['us'] / ref:.0f}x (goal 300x)")
    if matched:
        print(f"scipy DOP853 (same final error) / ocpaudit odeint-rkf78: {matched['us'] / ref:.0f}x")
    else:
        print("scipy DOP853 reached no tolerance down to 2^-11 of 1e-11 with an error at most rkf78's")


if __name__ == "__main__":
    main()

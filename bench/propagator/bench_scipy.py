#!/usr/bin/env python3
"""ocpaudit's propagation against scipy's solve_ivp (issue 21, item 2), in one run.

The same 40-node planar sail flyby phase (bench_propagator's, written to CSV by it),
the same control reconstruction (barycentric Lagrange through the node controls:
scipy.interpolate.BarycentricInterpolator), the same model (sail2d-polar, beta 0.17),
from the first node to the last with the node times as outputs:
  - ours: odeint-rkf78 and odeint-dopri5 at rtol 1e-11, atol 1e-12 (bench_propagator's
    thread CPU time per propagation, the best of its repetitions), stopping at every node;
  - scipy, each the best CPU time of several runs:
      DOP853 and RK45 over the whole span in one call, node times through t_eval (its
      dense output steps over the nodes), at the same tolerances;
      DOP853 node to node (one call per node interval from the end state of the one
      before, as ours propagates), at the same tolerances;
      and the cheapest of these DOP853 ways, at the loosest tolerance of 1e-11 * 2^-k,
      whose error is at most rkf78's: the same final error.
Errors are against one reference solution of the same problem (same control polynomial):
scipy DOP853 node to node at rtol 3e-14 (scipy's floor), the largest deviation over
every node and state. The node states themselves are not the reference: the phase's
nodes carry the control reconstruction's own 9e-10, which every propagation shares.
Prints the times, errors and ratios. Needs Debian's python3-scipy (and numpy); says so
and exits 0 (skipped) without them.

Usage: bench_scipy.py BENCH_PROPAGATOR
"""
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time
import warnings

try:
    import numpy as np
    from scipy.integrate import solve_ivp
    from scipy.interpolate import BarycentricInterpolator
except ImportError as e:
    print(f"skipped: {e} (Debian: apt-get install python3-scipy)")
    sys.exit(0)

BETA, MU = 0.17, 1.0
RTOL, ATOL = 1e-11, 1e-12
# NOTE: the reference's tolerance: scipy raises any rtol below 100 eps (2.2e-14) to
# it; atol is rtol / 100 as in the runs it judges.
REF_RTOL, REF_ATOL = 3e-14, 3e-16
OURS = ("odeint-rkf78", "odeint-dopri5")
REPEATS = 5


def ours(bench, csv):
    """Best thread CPU time per propagation (us) over the repetitions, and the states."""
    env = dict(os.environ, OCPAUDIT_BENCH_PHASE_CSV=str(csv))
    out = subprocess.run([bench, "--benchmark_filter=^propagate/odeint-(rkf78|dopri5)/lagrange$",
                          "--benchmark_format=json", f"--benchmark_repetitions={REPEATS}"],
                         env=env, check=True, capture_output=True, text=True).stdout
    rows = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        name = b["run_name"].split("/")[1]
        row = rows.setdefault(name, {"us": float("inf"), "rhs": b["rhs_calls"]})
        row["us"] = min(row["us"], b["us"])
    for name, row in rows.items():
        path = pathlib.Path(f"{csv}.propagate_{name}_lagrange.csv")
        row["states"] = np.loadtxt(path, delimiter=",", skiprows=1)
    return rows


def sail_rhs(control):
    def f(t, y):
        r, _, u, v = y
        a = control(t)
        c, s = np.cos(a), np.sin(a)
        k = BETA * MU / (r * r)
        return [u, v / r, v * v / r - MU / (r * r) + k * c ** 3, -u * v / r + k * c * c * s]
    return f


def propagate(f, t, x0, method, rtol, atol, node_to_node):
    """The states at the node times and the number of rhs calls."""
    if not node_to_node:
        sol = solve_ivp(f, (t[0], t[-1]), x0, method=method, t_eval=t, rtol=rtol, atol=atol)
        if not sol.success:
            sys.exit(f"scipy {method} failed: {sol.message}")
        return sol.y.T, sol.nfev
    states, calls, y = [np.asarray(x0, dtype=float)], 0, np.asarray(x0, dtype=float)
    for a, b in zip(t[:-1], t[1:]):
        sol = solve_ivp(f, (a, b), y, method=method, rtol=rtol, atol=atol)
        if not sol.success:
            sys.exit(f"scipy {method} failed on [{a}, {b}]: {sol.message}")
        y = sol.y[:, -1]
        states.append(y)
        calls += sol.nfev
    return np.array(states), calls


def scipy_run(f, t, x0, reference, method, rtol, atol, node_to_node):
    best, states, calls = float("inf"), None, 0
    for _ in range(REPEATS):
        start = time.process_time()
        states, calls = propagate(f, t, x0, method, rtol, atol, node_to_node)
        best = min(best, time.process_time() - start)
    return {"us": best * 1e6, "rhs": calls, "error": float(np.max(np.abs(states - reference)))}


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    with tempfile.TemporaryDirectory() as d:
        csv = pathlib.Path(d) / "phase.csv"
        mine = ours(sys.argv[1], csv)
        data = np.loadtxt(csv, delimiter=",", skiprows=1)
    t, x, alpha = data[:, 0], data[:, 1:5], data[:, 5]
    control = BarycentricInterpolator(t, alpha)
    f = sail_rhs(lambda s: float(control(s)))
    warnings.filterwarnings("ignore", message="At least one element of `rtol` is too small")
    reference, _ = propagate(f, t, x[0], "DOP853", REF_RTOL, REF_ATOL, True)
    looser, _ = propagate(f, t, x[0], "DOP853", 10 * REF_RTOL, 10 * REF_ATOL, True)
    for row in mine.values():
        row["error"] = float(np.max(np.abs(row["states"] - reference)))

    rows = [(f"ocpaudit {name}, node to node", mine[name]) for name in OURS]
    span = scipy_run(f, t, x[0], reference, "DOP853", RTOL, ATOL, False)
    n2n = scipy_run(f, t, x[0], reference, "DOP853", RTOL, ATOL, True)
    rows.append(("scipy DOP853, one call, same tolerances", span))
    rows.append(("scipy RK45, one call, same tolerances", scipy_run(f, t, x[0], reference, "RK45", RTOL, ATOL, False)))
    rows.append(("scipy DOP853, node to node, same tolerances", n2n))
    target = mine["odeint-rkf78"]["error"]
    matched = []
    for node_to_node, same_tolerance in ((False, span), (True, n2n)):
        tol = RTOL
        for _ in range(12):
            run = same_tolerance if tol == RTOL else scipy_run(f, t, x[0], reference, "DOP853", tol,
                                                                tol * ATOL / RTOL, node_to_node)
            if run["error"] <= target:
                way = "node to node" if node_to_node else "one call"
                matched.append((f"scipy DOP853, {way}, rtol {tol:.3g} (error <= rkf78's)", run))
                break
            tol /= 2.0
    rows.extend(matched)

    print(f"40-node flyby phase, Lagrange controls, rtol {RTOL:g}, atol {ATOL:g}; CPU time per propagation "
          f"(best of {REPEATS})")
    print(f"errors: largest over nodes and states against scipy DOP853 node to node at rtol {REF_RTOL:g} "
          f"(which moves by {np.max(np.abs(looser - reference)):.2g} at 10x that tolerance)")
    print(f"{'propagation':<58} {'us':>10} {'rhs calls':>10} {'error':>10}")
    for name, r in rows:
        print(f"{name:<58} {r['us']:>10.1f} {r['rhs']:>10.0f} {r['error']:>10.2e}")
    ref = mine["odeint-rkf78"]["us"]
    print(f"same tolerances, one call / ocpaudit odeint-rkf78: {span['us'] / ref:.0f}x (goal 300x)")
    print(f"same tolerances, node to node / ocpaudit odeint-rkf78: {n2n['us'] / ref:.0f}x")
    if matched:
        name, cheapest = min(matched, key=lambda m: m[1]["us"])
        print(f"same final error ({name}) / ocpaudit odeint-rkf78: {cheapest['us'] / ref:.0f}x (goal 300x)")
    else:
        print("same final error: no DOP853 tolerance down to 2^-11 of 1e-11 reached rkf78's error")
    one_call = [m for m in matched if "one call" in m[0]]
    if not one_call:
        print(f"(one call over the span reached no error as small as rkf78's {target:.2g}: its dense output "
              f"steps over the nodes)")


if __name__ == "__main__":
    main()

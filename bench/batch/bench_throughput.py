#!/usr/bin/env python3
"""Batch throughput (issue 21, item 3), every figure measured in this one run.

Audits copies of the committed 16-node flyby reference with default settings:
  1. `ocpaudit check DIR -j J` (the batch, its reader process kept from file to file),
  2. the same with `--reader-process per-file` (a sandboxed child per file),
  3. a shell loop of single-file `ocpaudit check FILE` processes,
and prints files per second and the ratios. Every verdict must be pass and the
batch's JSON Lines must equal the per-file batch's, or the run fails (exit 1).

Usage: bench_throughput.py OCPAUDIT [--files N] [--loop-files M] [--jobs J] [--repeats R]
"""
import argparse
import json
import os
import pathlib
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
REFERENCE = ROOT / "cases" / "earth_mars_flyby" / "flyby_16.h5"


def timed(cmd, **kw):
    start = time.perf_counter()
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, **kw)
    return time.perf_counter() - start, r


def cpu_of_children():
    t = os.times()
    return t.children_user + t.children_system


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("ocpaudit")
    ap.add_argument("--files", type=int, default=2000)
    ap.add_argument("--loop-files", type=int, default=100)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    exe = str(pathlib.Path(a.ocpaudit).resolve())
    with tempfile.TemporaryDirectory(prefix="ocpaudit-throughput.") as d:
        d = pathlib.Path(d)
        many, few = d / "many", d / "few"
        many.mkdir()
        few.mkdir()
        for i in range(a.files):
            shutil.copyfile(REFERENCE, many / f"f{i:06d}.h5")
        for i in range(a.loop_files):
            shutil.copyfile(REFERENCE, few / f"f{i:06d}.h5")

        rows = []

        def batch(name, directory, n, extra):
            seconds, cpus = [], []
            for _ in range(a.repeats):
                c0 = cpu_of_children()
                s, r = timed([exe, "check", str(directory), "-j", str(a.jobs), "--jsonl", str(d / f"{name}.jsonl")] + extra)
                if r.returncode != 0:
                    sys.exit(f"{name}: exit {r.returncode}: {r.stderr}")
                seconds.append(s)
                cpus.append(cpu_of_children() - c0)
            verdicts = [json.loads(l)["verdict"] for l in (d / f"{name}.jsonl").read_text().splitlines()]
            if len(verdicts) != n or set(verdicts) != {"pass"}:
                sys.exit(f"{name}: {len(verdicts)} reports, verdicts {set(verdicts)}; expected {n} passes")
            best = min(seconds)
            rows.append((name, n, best, statistics.median(seconds), n / best, 1e3 * min(cpus) / n))
            return n / best

        reused = batch("batch (kept reader)", many, a.files, [])
        per_file = batch("batch (child per file)", few, a.loop_files, ["--reader-process", "per-file"])
        batch("batch (kept reader), loop files", few, a.loop_files, [])
        kept_lines = (d / "batch (kept reader), loop files.jsonl").read_text()
        fresh_lines = (d / "batch (child per file).jsonl").read_text()
        if kept_lines != fresh_lines:
            sys.exit("the kept reader's reports differ from the per-file reader's")

        files = sorted(few.iterdir())
        loop = "for f in \"$@\"; do \"$0\" check \"$f\" > /dev/null || exit 1; done"
        seconds = []
        cpus = []
        for _ in range(a.repeats):
            c0 = cpu_of_children()
            s, r = timed(["bash", "-c", loop, exe] + [str(f) for f in files])
            if r.returncode != 0:
                sys.exit(f"shell loop: exit {r.returncode}: {r.stderr}")
            seconds.append(s)
            cpus.append(cpu_of_children() - c0)
        best = min(seconds)
        shell = len(files) / best
        rows.append(("shell loop of single-file processes", len(files), best, statistics.median(seconds), shell,
                     1e3 * min(cpus) / len(files)))

    print(f"ocpaudit batch throughput: {REFERENCE.relative_to(ROOT)}, default settings, -j {a.jobs}, "
          f"{os.cpu_count()} cores, best of {a.repeats}")
    print(f"{'run':<40} {'files':>6} {'best s':>8} {'median s':>9} {'files/s':>9} {'CPU ms/file':>12}")
    for name, n, b, m, rate, cpu in rows:
        print(f"{name:<40} {n:>6} {b:>8.3f} {m:>9.3f} {rate:>9.1f} {cpu:>12.2f}")
    print(f"kept reader / shell loop: {reused / shell:.1f}x (goal 10x); kept reader / child per file: "
          f"{reused / per_file:.1f}x; kept reader: {reused:.0f} files/s (goal 1000)")
    print("reports: all pass; the kept reader's JSON Lines equal the child-per-file batch's")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The canonical LP's solvers side by side: dragfleet's structured solver, dragfleet's clarabel path,
and HiGHS and Clarabel from PyPI, on the same LPs in the same run.

Cases: the paper's §V-A LP (2 satellites × 1500 orbits), scenario 1 (4 × 1400), scenario 2
(4 × 5000), and fleets of 20 and 100 satellites × 1500 orbits (ISS orbit, ±100 km, targets
ℓ = 0..3 and Δθ_f spread over a revolution: the planner benchmarks' `fleet(n)`).

For each case the scenario is written as TOML, `dragfleet plan --mps` writes its canonical LP as
free MPS, and each solver runs in its own process (so its peak resident memory is its own, read
from wait4). dragfleet's times are the solver's own (`solve_time_ms` of `plan --json`: the solve,
setup and factorizations included, LP building and the SI checks not); HiGHS's and Clarabel's are
their run times after reading the MPS. The table gives medians over `--repeat` runs, the ratio of
each to dragfleet's structured solver, peak memory, and each optimum's relative difference from the
structured solver's (the MPS objective constant added back).

Usage:
    pip install highspy==1.16.0 clarabel==0.11.1 numpy scipy
    cargo build --release
    python3 scripts/bench_peers.py [--repeat 3] [--only NAME,NAME] [--time-limit 600] [--skip-peers]
"""
import argparse
import json
import math
import os
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
BIN = pathlib.Path(os.environ.get("DRAGFLEET_BIN", ROOT / "target" / "release" / "dragfleet"))

SPACECRAFT = """
[spacecraft]
mass_kg = 1.5
drag_coefficient = 2.2
area_high_m2 = 0.075
u_min = 0.2
u_max = 1.0
"""


def fleet_toml(n: int) -> str:
    """The planner benchmarks' `fleet(n)` (flight-dynamics/benches/common/mod.rs) as a scenario."""
    sats = ['[[satellites]]\nname = "sat-1"\n']
    for j in range(n - 1):
        rev = (j * 0.37) % 1.0 - 0.5
        sats.append(
            f'[[satellites]]\nname = "sat-{j + 2}"\ndtheta_f_deg = {rev * 360.0!r}\nl = {j % 4}\n'
        )
    return (
        f'name = "fleet-{n}sat-1500"\ndescription = "{n} satellites, ISS orbit, 1500 orbits"\n'
        "[orbit]\naltitude_km = 440.0\ninclination_deg = 51.5\n"
        + SPACECRAFT
        + "[planner]\nkeep_apart = false\nhorizon_orbits = 1500\nda_min_km = -100.0\nda_max_km = 100.0\nw_theta = 1.0\n\n"
        + "\n".join(sats)
    )


def canonical(src: pathlib.Path, tmp: pathlib.Path) -> pathlib.Path:
    """A copy of a shipped scenario that plans the canonical LP: scenario files keep pairs apart
    by default (separation bounds, issue 15), which is not the LP the peers are given."""
    text = src.read_text()
    if "[planner]" not in text:
        sys.exit(f"{src}: no [planner] section")
    p = tmp / src.name
    p.write_text(text.replace("[planner]", "[planner]\nkeep_apart = false", 1))
    return p


def cases(tmp: pathlib.Path) -> list[tuple[str, pathlib.Path]]:
    scen = ROOT / "scenarios"
    out = [
        ("paper §V-A (2 × 1500)", canonical(scen / "paper-lp-2sat.toml", tmp)),
        ("scenario 1 (4 × 1400)", canonical(scen / "iss-line-4sat.toml", tmp)),
        ("scenario 2 (4 × 5000)", canonical(scen / "sso-square-4sat.toml", tmp)),
    ]
    for n in (20, 100):
        p = tmp / f"fleet-{n}.toml"
        p.write_text(fleet_toml(n))
        out.append((f"{n} satellites × 1500", p))
    return out


def run_measured(cmd: list[str], timeout_s: float) -> tuple[str, float, float]:
    """stdout, wall seconds and the child's own peak resident memory [MB] (from wait4)."""
    t0 = time.perf_counter()
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        p = subprocess.Popen(cmd, stdout=out, stderr=err, text=True)
        deadline = t0 + timeout_s
        while True:
            pid, status, usage = os.wait4(p.pid, os.WNOHANG)
            if pid == p.pid:
                break
            if time.perf_counter() > deadline:
                p.kill()
                os.wait4(p.pid, 0)
                raise subprocess.TimeoutExpired(cmd, timeout_s)
            time.sleep(0.002)
        p.returncode = os.waitstatus_to_exitcode(status)
        wall = time.perf_counter() - t0
        out.seek(0)
        err.seek(0)
        text, etext = out.read(), err.read()
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({p.returncode}): {etext.strip()[-2000:]}")
    return text, wall, usage.ru_maxrss / 1024.0


def mps_constant(mps: pathlib.Path) -> float:
    with mps.open() as f:
        for line in f:
            m = re.match(r"\* objective constant \(add to the MPS optimum\): (\S+)", line)
            if m:
                return float(m.group(1))
    sys.exit(f"{mps}: no objective constant comment")


# ---- the peers, each run in a child process (`--solve-one`) ----


def solve_highs(mps: str, time_limit: float) -> dict:
    import highspy

    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("solver", "simplex")
    h.setOptionValue("time_limit", time_limit)
    if h.readModel(mps) != highspy.HighsStatus.kOk:
        raise RuntimeError("HiGHS could not read the MPS")
    t0 = time.perf_counter()
    h.run()
    dt = time.perf_counter() - t0
    status = h.modelStatusToString(h.getModelStatus())
    return {
        "solver": f"HiGHS {h.version()} simplex",
        "status": status,
        "time_s": dt,
        "objective_mps": h.getInfo().objective_function_value,
    }


def solve_clarabel(mps: str, time_limit: float) -> dict:
    """Clarabel (PyPI) on the MPS as read by HiGHS: equality rows in the zero cone, ≤ rows and the
    finite variable bounds in the nonnegative cone, in SI as written (no scaling)."""
    import clarabel
    import highspy
    import numpy as np
    import scipy.sparse as sp

    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.readModel(mps)
    lp = h.getLp()
    a = lp.a_matrix_
    n, m = lp.num_col_, lp.num_row_
    A = sp.csc_matrix((np.array(a.value_), np.array(a.index_), np.array(a.start_)), shape=(m, n))
    c = np.array(lp.col_cost_)
    rl, ru = np.array(lp.row_lower_), np.array(lp.row_upper_)
    cl, cu = np.array(lp.col_lower_), np.array(lp.col_upper_)
    inf = highspy.kHighsInf
    eq = np.flatnonzero(rl == ru)
    up = np.flatnonzero((ru < inf) & (rl != ru))
    lo = np.flatnonzero((rl > -inf) & (rl != ru))
    I = sp.identity(n, format="csc")
    vu = np.flatnonzero(cu < inf)
    vl = np.flatnonzero(cl > -inf)
    blocks = [A[eq], A[up], -A[lo], I[vu], -I[vl]]
    b = np.concatenate([rl[eq], ru[up], -rl[lo], cu[vu], -cl[vl]])
    G = sp.vstack(blocks, format="csc")
    cones = [clarabel.ZeroConeT(len(eq)), clarabel.NonnegativeConeT(G.shape[0] - len(eq))]
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    settings.time_limit = time_limit
    P = sp.csc_matrix((n, n))
    t0 = time.perf_counter()
    solver = clarabel.DefaultSolver(P, c, G, b, cones, settings)
    sol = solver.solve()
    dt = time.perf_counter() - t0
    return {
        "solver": f"Clarabel {clarabel.__version__}",
        "status": str(sol.status),
        "time_s": dt,
        "objective_mps": float(c @ np.array(sol.x)),
        "iterations": sol.iterations,
    }


def solve_one(kind: str, mps: str, time_limit: float) -> None:
    r = (solve_highs if kind == "highs" else solve_clarabel)(mps, time_limit)
    print(json.dumps(r))


# ---- the table ----


def fmt_s(s: float) -> str:
    if math.isnan(s):
        return "—"
    return f"{s * 1e3:.1f} ms" if s < 1.0 else f"{s:.2f} s"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=3, help="runs per solver and case (median)")
    ap.add_argument("--only", help="cases whose name contains one of these (comma-separated)")
    ap.add_argument("--time-limit", type=float, default=600.0, help="per solve [s]")
    ap.add_argument("--skip-peers", action="store_true", help="dragfleet's two paths only")
    ap.add_argument("--solve-one", nargs=2, metavar=("KIND", "MPS"), help=argparse.SUPPRESS)
    ap.add_argument("--json", help="also write the results here")
    args = ap.parse_args()
    if args.solve_one:
        solve_one(args.solve_one[0], args.solve_one[1], args.time_limit)
        return
    if not BIN.exists():
        sys.exit(f"{BIN} not found: cargo build --release first (or set DRAGFLEET_BIN)")
    results = []
    with tempfile.TemporaryDirectory() as d:
        tmp = pathlib.Path(d)
        for name, toml in cases(tmp):
            if args.only and not any(o in name for o in args.only.split(",")):
                continue
            mps = tmp / (toml.stem + ".mps")
            row = {"case": name}
            # The LP as MPS for the peers, in a run of its own: building the sparse LP to write it
            # is not part of a plan, and would count in dragfleet's peak memory.
            subprocess.run([str(BIN), "plan", str(toml), "--json", "--mps", str(mps)], check=True, capture_output=True)
            for solver in ("structured", "clarabel"):
                times, walls, rss, objs, info = [], [], [], [], {}
                for _ in range(args.repeat):
                    cmd = [str(BIN), "plan", str(toml), "--json", "--solver", solver]
                    out, wall, peak = run_measured(cmd, args.time_limit + 60)
                    rep = json.loads(out)
                    times.append(rep["solve_time_ms"] / 1e3)
                    walls.append(wall)
                    rss.append(peak)
                    objs.append(rep["objective"])
                    info = {"iterations": rep.get("iterations"), "solver": rep.get("solver", solver)}
                row[solver] = {
                    "time_s": statistics.median(times),
                    "wall_s": statistics.median(walls),
                    "peak_mb": max(rss),
                    "objective": objs[-1],
                    **info,
                }
                print(f"{name}: dragfleet {solver}: {fmt_s(row[solver]['time_s'])}", file=sys.stderr)
            if not args.skip_peers:
                constant = mps_constant(mps)
                for kind in ("highs", "clarabel_py"):
                    times, rss, last = [], [], None
                    for _ in range(args.repeat):
                        cmd = [sys.executable, __file__, "--time-limit", str(args.time_limit),
                               "--solve-one", "highs" if kind == "highs" else "clarabel", str(mps)]
                        try:
                            out, _, peak = run_measured(cmd, args.time_limit + 120)
                        except subprocess.TimeoutExpired:
                            last = {"status": f"killed after {args.time_limit + 120:.0f} s", "time_s": float("nan")}
                            break
                        # HiGHS prints its banner on stdout whatever output_flag says: the result is the last line.
                        last = json.loads(out.strip().splitlines()[-1])
                        times.append(last["time_s"])
                        rss.append(peak)
                        if last["time_s"] > args.time_limit / 2:
                            break  # one long run is enough to say how long
                    row[kind] = {
                        **last,
                        "time_s": statistics.median(times) if times else float("nan"),
                        "peak_mb": max(rss) if rss else float("nan"),
                        "objective": last.get("objective_mps", float("nan")) + constant,
                    }
                    print(f"{name}: {last.get('solver', kind)}: {fmt_s(row[kind]['time_s'])} ({last['status']})",
                          file=sys.stderr)
            results.append(row)
    ref_key = "structured"
    print()
    print("| case | dragfleet structured | dragfleet clarabel | HiGHS simplex (PyPI) | Clarabel (PyPI) | peak MB (structured / clarabel / HiGHS / Clarabel) | max rel. objective difference |")
    print("|---|---|---|---|---|---|---|")
    for row in results:
        ref = row[ref_key]
        cells, peaks, diffs = [], [], []
        for key in ("structured", "clarabel", "highs", "clarabel_py"):
            r = row.get(key)
            if r is None:
                cells.append("—")
                peaks.append("—")
                continue
            t = r["time_s"]
            cell = fmt_s(t)
            if key != ref_key and not math.isnan(t):
                cell += f" ({t / ref['time_s']:.0f}×)"
            status = r.get("status", "")
            if status and status not in ("solved", "Optimal", "Solved") and key in ("highs", "clarabel_py"):
                cell += f" {status}"
            cells.append(cell)
            peaks.append(f"{r['peak_mb']:.0f}" if not math.isnan(r["peak_mb"]) else "—")
            # Only optima are held to agree: a run stopped by its time limit has no optimum to compare.
            optimal = status in ("", "solved", "Optimal", "Solved")
            if key != ref_key and optimal and math.isfinite(r.get("objective", float("nan"))):
                diffs.append(abs(r["objective"] - ref["objective"]) / max(1.0, abs(ref["objective"])))
        diff = f"{max(diffs):.1e}" if diffs else "—"
        print(f"| {row['case']} | " + " | ".join(cells) + f" | {' / '.join(peaks)} | {diff} |")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(results, indent=2) + "\n")


if __name__ == "__main__":
    main()

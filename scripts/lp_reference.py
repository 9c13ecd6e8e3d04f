#!/usr/bin/env python3
"""Independent optima for the planner's LP instances, computed with HiGHS (PyPI: highspy).

For every `server/tests/data/lp/*.toml` the MPS file is written by `dragfleet plan --mps` (the
canonical LP), then solved here by HiGHS's dual simplex with tight tolerances. The optima, plus the
objective constant that the MPS comment carries, go to `server/tests/data/lp/reference.json`, which
`server/tests/lp_reference.rs` holds clarabel's optimum against (1e-6 relative).

Usage: pip install highspy==1.16.0 && cargo build --release && python3 scripts/lp_reference.py
"""
import json
import pathlib
import re
import subprocess
import sys

import highspy

ROOT = pathlib.Path(__file__).resolve().parent.parent
DATA = ROOT / "server" / "tests" / "data" / "lp"
BIN = ROOT / "target" / "release" / "dragfleet"


def solve(mps: pathlib.Path) -> dict:
    constant = None
    with mps.open() as f:
        for line in f:
            m = re.match(r"\* objective constant \(add to the MPS optimum\): (\S+)", line)
            if m:
                constant = float(m.group(1))
                break
    if constant is None:
        sys.exit(f"{mps}: no objective constant comment")
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("solver", "simplex")
    h.setOptionValue("primal_feasibility_tolerance", 1e-10)
    h.setOptionValue("dual_feasibility_tolerance", 1e-10)
    status = h.readModel(str(mps))
    if status != highspy.HighsStatus.kOk:
        sys.exit(f"{mps}: HiGHS could not read it ({status})")
    h.run()
    model_status = h.getModelStatus()
    if model_status != highspy.HighsModelStatus.kOptimal:
        sys.exit(f"{mps}: HiGHS ended with {h.modelStatusToString(model_status)}")
    info = h.getInfo()
    return {
        "solver": f"HiGHS {h.version()} dual simplex",
        "status": h.modelStatusToString(model_status),
        "objective_mps": info.objective_function_value,
        "objective_constant": constant,
        "objective": info.objective_function_value + constant,
        "simplex_iterations": info.simplex_iteration_count,
    }


def main() -> None:
    out = {}
    for toml in sorted(DATA.glob("*.toml")):
        mps = toml.with_suffix(".mps")
        subprocess.run([str(BIN), "plan", str(toml), "--mps", str(mps)], check=True, capture_output=True)
        out[toml.stem] = solve(mps)
        print(f"{toml.stem}: {out[toml.stem]['objective']:.12e}")
    (DATA / "reference.json").write_text(json.dumps(out, indent=2) + "\n")


if __name__ == "__main__":
    main()

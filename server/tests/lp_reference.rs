#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The planner's optimum against an independent LP solver (HiGHS dual simplex, via PyPI's highspy),
//! on the canonical LPs of `tests/data/lp/*.toml`. `scripts/lp_reference.py` wrote the MPS files
//! with `dragfleet plan --mps` and the HiGHS optima to `reference.json`.

use std::path::Path;
use std::process::Command;

use serde_json::Value;

#[test]
fn val_both_solvers_optima_equal_an_independent_highs_solve_to_1e_6_relative() {
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/lp");
    let reference: Value =
        serde_json::from_str(&std::fs::read_to_string(data.join("reference.json")).unwrap()).unwrap();
    let cases = reference.as_object().unwrap();
    assert!(cases.len() >= 4);
    let dir = tempfile::tempdir().unwrap();
    for ((name, r), solver) in cases
        .iter()
        .flat_map(|case| ["structured", "clarabel"].map(|s| (case, s)))
    {
        let mps = dir.path().join(format!("{name}.mps"));
        let out = Command::new(env!("CARGO_BIN_EXE_dragfleet"))
            .args(["plan", "--json", "--solver", solver, "--mps"])
            .arg(&mps)
            .arg(data.join(format!("{name}.toml")))
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        // The LP written now is the one HiGHS solved.
        let committed = std::fs::read_to_string(data.join(format!("{name}.mps"))).unwrap();
        assert!(
            std::fs::read_to_string(&mps).unwrap() == committed,
            "{name}: the canonical LP changed; rerun scripts/lp_reference.py"
        );
        let v: Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["solver"], solver, "{name}: answered by another solver");
        let ours = v["objective"].as_f64().unwrap();
        let theirs = r["objective"].as_f64().unwrap();
        let rel = (ours - theirs).abs() / theirs.abs();
        assert!(
            rel < 1e-6,
            "{name}: {solver} {ours} vs HiGHS {theirs} (rel {rel:e})"
        );
    }
}

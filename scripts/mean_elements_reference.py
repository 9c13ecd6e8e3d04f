#!/usr/bin/env python3
"""Independent reference for MEAN orbital elements (first-order Brouwer-Lyddane J2 theory).

Library: brahe 1.8.0 (PyPI), function `brahe.state_koe_osc_to_mean(osc, MeanElementMethod.BROUWER_LYDDANE,
AngleFormat.RADIANS)` (Rust source: brahe `src/orbits/mean_elements.rs`, `transform_koe`). numpy 2.4.6,
Python 3.11.7.

Method (as implemented by brahe): the first-order J2 mapping between mean and osculating elements of
Schaub & Junkins, "Analytical Mechanics of Space Systems", Appendix F (eqs. F.1-F.22), i.e. Brouwer
(1959) with Lyddane's (1963) non-singular formulation for small e and i: the osculating elements are
mapped with gamma2 = -(J2/2)(R/a)^2 (negative sign = osculating -> mean), evaluated at the
osculating elements. It removes the first-order J2 SHORT-PERIOD terms (a, e, i, RAAN, argp, M) AND
the first-order J2 LONG-PERIOD terms (the delta_e1 / delta_i / (M+argp+RAAN) terms with the
1/(1 - 5 cos^2 i) critical-inclination divisor, proportional to cos 2*argp). Truncation error is
O(J2^2) (of order a*gamma2^2, i.e. ~metres in a for LEO). Only J2 enters: J3..J6, present in the
reference trajectories, are not modelled by the mapping.
The mean anomaly and argument of perigee are output separately; in the Lyddane formulation the sum
M + argp + RAAN is computed directly, so `arglat_deg` = mean argp + mean MEAN anomaly (the mean
argument of latitude in the "mean anomaly" sense) is the well-conditioned quantity for these
near-circular orbits. `arglat_true_deg` = mean argp + true anomaly obtained from the mean M and mean e
(Kepler's equation, brahe `anomaly_mean_to_true`) is given as well.

Constants. The mapping uses brahe's compiled-in constants J2_EARTH = 1.0826261738522227e-3 and
R_EARTH = 6378136.3 m; they cannot be changed from Python (setting brahe.J2_EARTH has no effect). mu
does not enter the mapping at all (no mean motion in it). Our constants are J2 = 1.08262668e-3,
R = 6378137.0 m, mu = 3.986004418e14. Because J2, R and a enter the mapping ONLY through
gamma2 = (J2/2)(R/a)^2, and a' = a (1 + gamma2 * F(e, i, argp, f)), the mapping with our constants is
obtained EXACTLY from brahe's by scaling: with s = sqrt(J2_ours/J2_brahe) * R_ours/R_brahe, call
brahe with a/s and multiply the returned mean a by s (all other outputs unchanged). The JSON's
primary mean elements use our constants this way; `mean_brahe_constants` holds brahe's unscaled
output, and the difference (a few mm in a) is reported.

Osculating elements from the Cartesian states: own two-body conversion with mu = 3.986004418e14
(this file, `cartesian_to_kepler`), cross-checked against brahe `state_eci_to_koe` (which uses
brahe's GM_EARTH = 3.986004415e14, so its a differs by ~ -a*dmu/mu ~ 5 mm).

Inputs: flight-dynamics/tests/data/propagator/{iss,sso}_j2j6_1day.csv (written by
scripts/propagator_reference.py, zonal J2..J6, mu/R/J2 as above), rows t = 0, 43200, 86400 s.
Output: flight-dynamics/tests/data/propagator/mean_elements_reference.json.

Checks printed (not used for the numbers): brahe's mean->osc inverse applied to the mean elements
(round trip, residual O(J2^2)), and the scatter of the Brouwer mean a, e, i over all 1441 rows of
each trajectory (a constant in first-order J2 theory; the scatter measures O(J2^2) truncation plus
the unmodelled J3..J6 periodic terms, and is a realistic tolerance for comparisons).

Usage:
  pip install brahe==1.8.0 numpy==2.4.6
  python3 scripts/mean_elements_reference.py            # writes the JSON
  python3 scripts/mean_elements_reference.py --no-write # prints only
"""
import argparse
import json
import math
import pathlib

import numpy as np

import brahe as bh

ROOT = pathlib.Path(__file__).resolve().parent.parent
DATA = ROOT / "flight-dynamics" / "tests" / "data" / "propagator"
OUT = DATA / "mean_elements_reference.json"

MU = 3.986004418e14
R_EQ = 6378137.0
J2 = 1.08262668e-3

# brahe's compiled-in constants used by the mapping (brahe.constants mirrors them).
J2_BRAHE = 1.0826261738522227e-3
R_BRAHE = 6378136.3
assert bh.constants.J2_EARTH == J2_BRAHE and bh.constants.R_EARTH == R_BRAHE
SCALE = math.sqrt(J2 / J2_BRAHE) * R_EQ / R_BRAHE

CASES = ("iss", "sso")
EPOCHS = (0.0, 43200.0, 86400.0)
TWO_PI = 2.0 * math.pi

METHOD = bh.MeanElementMethod.BROUWER_LYDDANE
RAD = bh.AngleFormat.RADIANS


def cartesian_to_kepler(y, mu=MU):
    """[a, e, i, RAAN, argp, M] (radians) from an inertial state, two-body with mu."""
    r = np.asarray(y[:3], dtype=float)
    v = np.asarray(y[3:], dtype=float)
    rn = np.linalg.norm(r)
    h = np.cross(r, v)
    hn = np.linalg.norm(h)
    node = np.cross([0.0, 0.0, 1.0], h)
    nn = np.linalg.norm(node)
    ev = np.cross(v, h) / mu - r / rn
    e = np.linalg.norm(ev)
    a = 1.0 / (2.0 / rn - float(v @ v) / mu)
    i = math.acos(h[2] / hn)
    raan = math.atan2(node[1], node[0]) % TWO_PI
    argp = math.atan2(float(np.cross(node, ev) @ h) / hn, float(node @ ev)) % TWO_PI
    nu = math.atan2(float(np.cross(ev, r) @ h) / hn, float(ev @ r)) % TWO_PI
    ecc_anom = 2.0 * math.atan2(math.sqrt(1.0 - e) * math.sin(nu / 2),
                                math.sqrt(1.0 + e) * math.cos(nu / 2))
    m = (ecc_anom - e * math.sin(ecc_anom)) % TWO_PI
    return np.array([a, e, i, raan, argp, m])


def osc_to_mean(osc, scale=SCALE):
    """brahe Brouwer-Lyddane osc->mean; scale != 1 emulates other J2/R exactly (see docstring)."""
    x = np.array(osc, dtype=float)
    x[0] /= scale
    mean = np.array(bh.state_koe_osc_to_mean(x, METHOD, RAD), dtype=float)
    mean[0] *= scale
    return mean


def mean_to_osc(mean, scale=SCALE):
    x = np.array(mean, dtype=float)
    x[0] /= scale
    osc = np.array(bh.state_koe_mean_to_osc(x, METHOD, RAD), dtype=float)
    osc[0] *= scale
    return osc


def wrap_deg(x):
    return math.degrees(x % TWO_PI)


def dang(a, b):
    """Signed angle difference a - b in (-pi, pi]."""
    return (a - b + math.pi) % TWO_PI - math.pi


def describe(mean):
    a, e, i, raan, argp, m = mean
    nu = float(bh.anomaly_mean_to_true(m, e, angle_format=RAD))
    return {
        "a_m": float(a),
        "e": float(e),
        "i_deg": math.degrees(i),
        "raan_deg": wrap_deg(raan),
        "arglat_deg": wrap_deg(argp + m),
        "arglat_definition": "mean argument of perigee + mean MEAN anomaly (Brouwer-Lyddane mean "
                             "elements); arglat_true_deg = mean argp + true anomaly from mean M, e",
        "arglat_true_deg": wrap_deg(argp + nu),
        "argp_deg": wrap_deg(argp),
        "mean_anomaly_deg": wrap_deg(m),
    }


def load(name):
    path = DATA / f"{name}_j2j6_1day.csv"
    arr = np.loadtxt(path, delimiter=",", skiprows=1)
    assert arr.shape == (1441, 7), arr.shape
    return path, arr


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-write", action="store_true", help="print only, write no JSON")
    args = ap.parse_args()

    print(f"brahe {bh.__version__}, numpy {np.__version__}; J2/R scale factor s = {SCALE!r}")
    out = {
        "description": "Brouwer-Lyddane first-order J2 mean elements (short- and long-period "
                       "terms removed) of the reference trajectories, independent of the "
                       "crate's orbit-averaged mean elements",
        "generator": "scripts/mean_elements_reference.py",
        "library": f"brahe {bh.__version__} (PyPI): state_koe_osc_to_mean(..., "
                   "MeanElementMethod.BROUWER_LYDDANE) = Schaub & Junkins App. F mapping",
        "constants": {"mu_m3_s2": MU, "r_eq_m": R_EQ, "j2": J2,
                      "brahe_internal_j2": J2_BRAHE, "brahe_internal_r_eq_m": R_BRAHE,
                      "note": "primary mean elements use our J2 and R (exact rescaling of a by "
                              f"s = sqrt(J2/J2_brahe)*R/R_brahe = {SCALE!r}); "
                              "'mean_brahe_constants' is brahe's unscaled output; mu only enters "
                              "the Cartesian -> osculating conversion (two-body, our mu)"},
        "cases": {},
    }
    for name in CASES:
        path, arr = load(name)
        rows = []
        for t in EPOCHS:
            k = int(np.flatnonzero(arr[:, 0] == t)[0])
            y = arr[k, 1:]
            osc = cartesian_to_kepler(y)
            osc_bh = np.array(bh.state_eci_to_koe(y, RAD), dtype=float)
            mean = osc_to_mean(osc)
            mean_raw = osc_to_mean(osc, scale=1.0)
            back = mean_to_osc(mean)
            rec = {
                "t_s": float(t),
                "state_osc": [float(v) for v in y],
                "state_osc_units": "x, y, z [m], vx, vy, vz [m/s], inertial",
                "osc": describe(osc),
                **{k2: v2 for k2, v2 in describe(mean).items()},
                "mean_brahe_constants": describe(mean_raw),
            }
            rows.append(rec)
            print(f"{name} t={t:7.0f}: osc a {osc[0]:.4f} m, e {osc[1]:.8f}, i "
                  f"{math.degrees(osc[2]):.8f}, RAAN {math.degrees(osc[3]):.8f}, argp+M "
                  f"{wrap_deg(osc[4] + osc[5]):.8f}")
            print(f"{name} t={t:7.0f}: mean a {mean[0]:.4f} m (a_mean - a_osc "
                  f"{mean[0] - osc[0]:+.4f} m), e {mean[1]:.8f}, i {math.degrees(mean[2]):.8f}, "
                  f"RAAN {wrap_deg(mean[3]):.8f}, argp+M {rec['arglat_deg']:.8f}, "
                  f"argp+nu {rec['arglat_true_deg']:.8f}, argp {rec['argp_deg']:.6f}")
            print(f"    brahe constants vs ours: da {mean_raw[0] - mean[0]:+.2e} m, de "
                  f"{mean_raw[1] - mean[1]:+.1e}, di {math.degrees(mean_raw[2] - mean[2]):+.1e} "
                  f"deg, dRAAN {math.degrees(dang(mean_raw[3], mean[3])):+.1e} deg, d(argp+M) "
                  f"{math.degrees(dang(mean_raw[4] + mean_raw[5], mean[4] + mean[5])):+.1e} deg")
            print(f"    own osc vs brahe state_eci_to_koe (GM {bh.constants.GM_EARTH!r}): da "
                  f"{osc_bh[0] - osc[0]:+.2e} m, de {osc_bh[1] - osc[1]:+.1e}, d(argp+M) "
                  f"{math.degrees(dang(osc_bh[4] + osc_bh[5], osc[4] + osc[5])):+.1e} deg")
            print(f"    round trip mean->osc (brahe) - osc: da {back[0] - osc[0]:+.3f} m, de "
                  f"{back[1] - osc[1]:+.1e}, di {math.degrees(back[2] - osc[2]):+.1e} deg, "
                  f"d(argp+M) {math.degrees(dang(back[4] + back[5], osc[4] + osc[5])):+.1e} deg")
        # scatter of the Brouwer mean elements along the whole day
        means = np.array([osc_to_mean(cartesian_to_kepler(y)) for y in arr[:, 1:]])
        oscs = np.array([cartesian_to_kepler(y) for y in arr[:, 1:]])
        ptp = lambda v: float(np.max(v) - np.min(v))
        print(f"{name}: over 1441 rows: osc a p-p {ptp(oscs[:, 0]):.1f} m; mean a p-p "
              f"{ptp(means[:, 0]):.3f} m, std {np.std(means[:, 0]):.3f} m; mean e p-p "
              f"{ptp(means[:, 1]):.2e} (osc {ptp(oscs[:, 1]):.2e}); mean i p-p "
              f"{math.degrees(ptp(means[:, 2])):.2e} deg (osc {math.degrees(ptp(oscs[:, 2])):.2e})")
        out["cases"][name] = {
            "source_csv": str(path.relative_to(ROOT)),
            "epochs": rows,
            "scatter_over_day": {
                "mean_a_peak_to_peak_m": ptp(means[:, 0]),
                "mean_a_std_m": float(np.std(means[:, 0])),
                "mean_e_peak_to_peak": ptp(means[:, 1]),
                "mean_i_peak_to_peak_deg": math.degrees(ptp(means[:, 2])),
                "osc_a_peak_to_peak_m": ptp(oscs[:, 0]),
                "note": "Brouwer mean elements at every 60 s row; ideally constant, the spread "
                        "is O(J2^2) truncation plus unmodelled J3..J6 periodic terms",
            },
        }
    if not args.no_write:
        OUT.write_text(json.dumps(out, indent=2) + "\n")
        print(f"wrote {OUT.relative_to(ROOT)} ({OUT.stat().st_size} bytes)")


if __name__ == "__main__":
    main()

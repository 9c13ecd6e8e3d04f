#!/usr/bin/env python3
"""Independent reference for MEAN orbital elements (first-order Brouwer-Lyddane J2 mapping).

Libraries (PyPI): bsk 2.12.1 (Basilisk, AVS Lab / H. Schaub), brahe 1.8.0; numpy 2.4.6, Python 3.11.7.

Method. Both libraries implement the same published theory: the first-order J2 mapping between mean
and osculating classical elements of Schaub & Junkins, "Analytical Mechanics of Space Systems",
Appendix F (eqs. F.1-F.22) = Brouwer (1959) with Lyddane's (1963) non-singular formulation for small
e and i. gamma2 = -(J2/2)(R/a)^2 (the minus sign selects osculating -> mean), all terms evaluated at
the osculating elements. It removes the first-order J2 SHORT-PERIOD terms of all six elements AND
the first-order J2 LONG-PERIOD terms (the cos 2w / sin 2w terms with the 1/(1 - 5 cos^2 i)
critical-inclination divisor). Truncation error O(J2^2) (metres to tens of metres in a for LEO,
see the round-trip and scatter checks). Only J2 enters; the J3..J6 of the reference trajectories
are not modelled by the mapping.

PRIMARY (the JSON's top-level mean elements): Basilisk `Basilisk.utilities.orbitalMotion.
clMeanOscMap(req, J2, oe, oep, -1)`, which takes R and J2 as arguments, so OUR constants are used
directly: R = 6378137.0 m, J2 = 1.08262668e-3. mu does not enter the mapping.

CROSS-CHECK: brahe `state_koe_osc_to_mean(osc, MeanElementMethod.BROUWER_LYDDANE, AngleFormat.RADIANS)`
(Rust `src/orbits/mean_elements.rs`, same Appendix F). Its J2/R are compiled in
(J2_EARTH = 1.0826261738522227e-3, R_EARTH = 6378136.3 m, not settable; setting brahe.J2_EARTH has no
effect). Since J2, R, a enter only via gamma2 = (J2/2)(R/a)^2 and a' = a(1 + gamma2 F), our constants
are emulated exactly by calling brahe with a/s and multiplying the returned a by
s = sqrt(J2/J2_brahe) * R/R_brahe. Two defects of brahe 1.8.0 were found (see the printed
comparison):
  1. The equation-of-centre term (f - M) is not wrapped: for an input mean anomaly M in (pi, 2*pi)
     brahe's internal true anomaly comes out in (-pi, 0], f - M is off by -2*pi, and RAAN and
     M + w + RAAN get a spurious 6*pi*gamma2'*cos i-type error (0.07..0.3 deg here; i too, 1e-4 deg).
     Work-around used here: pass M wrapped into (-pi, pi].
  2. The long-period terms of F.11, F.12, F.13 lack their sin(2w) factor (constants instead of
     Brouwer's sin 2w terms; Basilisk has them). Effect: w and M individually off by up to ~4e-3 deg
     in opposite senses (their sum, and a, i, RAAN, are affected only at O(e^2 J2), ~1e-7 deg, e at
     ~5e-8).
With the work-around brahe and Basilisk agree to ~3e-9 m in a, 5e-8 in e, 1e-10 deg in i, 5e-7 deg
in RAAN and 1e-6 deg in w + M over all 1441 rows of both trajectories (the script asserts this).

Argument of latitude: `arglat_deg` = mean w + mean MEAN anomaly (mean argument of latitude in the
mean-anomaly sense; the Lyddane formulation computes M + w + RAAN directly, so this is the
well-conditioned quantity for near-circular orbits, and it is the one both libraries agree on);
`arglat_true_deg` = mean w + true anomaly from the mean M and mean e (Kepler's equation).

Osculating elements from the Cartesian states: own two-body conversion with mu = 3.986004418e14
(atan2-based, `cartesian_to_kepler`), cross-checked against Basilisk `rv2elem(mu, r, v)` (same mu)
and brahe `state_eci_to_koe` (brahe's GM_EARTH = 3.986004415e14, hence ~5 mm in a).

Inputs: flight-dynamics/tests/data/propagator/{iss,sso}_j2j6_1day.csv (scripts/propagator_reference.py:
zonal J2..J6, mu = 3.986004418e14, R = 6378137, J2 = 1.08262668e-3), rows t = 0, 43200, 86400 s.
Output: flight-dynamics/tests/data/propagator/mean_elements_reference.json.

Printed checks: Basilisk round trip mean -> osc (sign +1) against the osculating input (O(J2^2)),
and the scatter of the mean a, e, i over all 1441 rows (constant in first-order J2 theory; the
spread is O(J2^2) truncation plus unmodelled J3..J6 periodic terms: a realistic tolerance).

Usage:
  pip install bsk==2.12.1 brahe==1.8.0 numpy==2.4.6
  python3 scripts/mean_elements_reference.py            # writes the JSON
  python3 scripts/mean_elements_reference.py --no-write # prints only
"""
import argparse
import json
import math
import pathlib
import sys
from importlib.metadata import version

import numpy as np

import brahe as bh
from Basilisk.utilities import orbitalMotion as om

ROOT = pathlib.Path(__file__).resolve().parent.parent
DATA = ROOT / "flight-dynamics" / "tests" / "data" / "propagator"
OUT = DATA / "mean_elements_reference.json"

MU = 3.986004418e14
R_EQ = 6378137.0
J2 = 1.08262668e-3

# brahe's compiled-in constants used by its mapping (brahe.constants mirrors them).
J2_BRAHE = 1.0826261738522227e-3
R_BRAHE = 6378136.3
assert bh.constants.J2_EARTH == J2_BRAHE and bh.constants.R_EARTH == R_BRAHE
SCALE = math.sqrt(J2 / J2_BRAHE) * R_EQ / R_BRAHE

CASES = ("iss", "sso")
EPOCHS = (0.0, 43200.0, 86400.0)
TWO_PI = 2.0 * math.pi
RAD = bh.AngleFormat.RADIANS
BL = bh.MeanElementMethod.BROUWER_LYDDANE

ARGLAT_DEF = ("mean argument of perigee + mean MEAN anomaly (Brouwer-Lyddane mean elements); "
              "arglat_true_deg = mean argp + true anomaly from the mean M and mean e")


def wrap_pi(x):
    """Angle into (-pi, pi]."""
    return -((-x + math.pi) % TWO_PI - math.pi)


def dang(a, b):
    return wrap_pi(a - b)


def true_to_mean(nu, e):
    ecc = 2.0 * math.atan2(math.sqrt(1.0 - e) * math.sin(nu / 2), math.sqrt(1.0 + e) * math.cos(nu / 2))
    return ecc - e * math.sin(ecc)


def cartesian_to_kepler(y, mu=MU):
    """[a, e, i, RAAN, argp, nu] (radians, angles in [0, 2 pi)), two-body with mu."""
    r = np.asarray(y[:3], dtype=float)
    v = np.asarray(y[3:], dtype=float)
    rn = np.linalg.norm(r)
    h = np.cross(r, v)
    hn = np.linalg.norm(h)
    node = np.cross([0.0, 0.0, 1.0], h)
    ev = np.cross(v, h) / mu - r / rn
    e = np.linalg.norm(ev)
    a = 1.0 / (2.0 / rn - float(v @ v) / mu)
    i = math.acos(h[2] / hn)
    raan = math.atan2(node[1], node[0]) % TWO_PI
    argp = math.atan2(float(np.cross(node, ev) @ h) / hn, float(node @ ev)) % TWO_PI
    nu = math.atan2(float(np.cross(ev, r) @ h) / hn, float(ev @ r)) % TWO_PI
    return np.array([a, e, i, raan, argp, nu])


# ---------------------------------------------------------------- Basilisk (primary)
def bsk_map(kep_f, sign):
    """Basilisk clMeanOscMap with OUR R, J2. kep_f = [a, e, i, RAAN, argp, f]; returns same."""
    oe = om.ClassicElements()
    oe.a, oe.e, oe.i, oe.Omega, oe.omega, oe.f = (float(v) for v in kep_f)
    oep = om.ClassicElements()
    om.clMeanOscMap(R_EQ, J2, oe, oep, sign)
    return np.array([oep.a, oep.e, oep.i, oep.Omega % TWO_PI, oep.omega % TWO_PI, oep.f % TWO_PI])


def with_mean_anomaly(kep_f):
    """[a, e, i, RAAN, argp, f] -> [a, e, i, RAAN, argp, M] (M in [0, 2 pi))."""
    out = np.array(kep_f, dtype=float)
    out[5] = true_to_mean(kep_f[5], kep_f[1]) % TWO_PI
    return out


# ---------------------------------------------------------------- brahe (cross-check)
def brahe_osc_to_mean(osc_m, scale=SCALE, wrap=True):
    """brahe Brouwer-Lyddane on [a, e, i, RAAN, argp, M]; scale emulates our J2/R exactly, wrap
    puts M in (-pi, pi] (work-around for brahe's unwrapped f - M)."""
    x = np.array(osc_m, dtype=float)
    x[0] /= scale
    if wrap:
        x[5] = wrap_pi(x[5])
    mean = np.array(bh.state_koe_osc_to_mean(x, BL, RAD), dtype=float)
    mean[0] *= scale
    return mean


def describe(kep_m):
    """Element dictionary from [a, e, i, RAAN, argp, M]."""
    a, e, i, raan, argp, m = (float(v) for v in kep_m)
    nu = float(bh.anomaly_mean_to_true(m, e, angle_format=RAD))
    return {
        "a_m": a,
        "e": e,
        "i_deg": math.degrees(i),
        "raan_deg": math.degrees(raan % TWO_PI),
        "arglat_deg": math.degrees((argp + m) % TWO_PI),
        "arglat_definition": ARGLAT_DEF,
        "arglat_true_deg": math.degrees((argp + nu) % TWO_PI),
        "argp_deg": math.degrees(argp % TWO_PI),
        "mean_anomaly_deg": math.degrees(m % TWO_PI),
    }


def diffs(x, ref):
    """x - ref for [a, e, i, RAAN, argp, M] vectors: a [m], e, angles [deg], plus argp + M."""
    return {
        "da_m": float(x[0] - ref[0]),
        "de": float(x[1] - ref[1]),
        "di_deg": math.degrees(x[2] - ref[2]),
        "draan_deg": math.degrees(dang(x[3], ref[3])),
        "darglat_deg": math.degrees(dang(x[4] + x[5], ref[4] + ref[5])),
        "dargp_deg": math.degrees(dang(x[4], ref[4])),
        "dM_deg": math.degrees(dang(x[5], ref[5])),
    }


def fmt(d):
    return ", ".join(f"{k} {v:+.2e}" for k, v in d.items())


def load(name):
    path = DATA / f"{name}_j2j6_1day.csv"
    arr = np.loadtxt(path, delimiter=",", skiprows=1)
    assert arr.shape == (1441, 7), arr.shape
    return path, arr


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-write", action="store_true", help="print only, write no JSON")
    args = ap.parse_args()

    v_bsk, v_bh = version("bsk"), bh.__version__
    print(f"bsk {v_bsk}, brahe {v_bh}, numpy {np.__version__}; brahe J2/R scale s = {SCALE!r}")
    out = {
        "description": "First-order Brouwer-Lyddane J2 mean elements (short- AND long-period J2 "
                       "terms removed; Schaub & Junkins App. F) of the reference trajectories, "
                       "independent of the crate's orbit-averaged mean elements",
        "generator": "scripts/mean_elements_reference.py",
        "library": f"bsk {v_bsk} (Basilisk) orbitalMotion.clMeanOscMap(R, J2, oe, oep, -1); "
                   f"cross-check brahe {v_bh} state_koe_osc_to_mean(BROUWER_LYDDANE) with M "
                   "wrapped to (-pi, pi] and a rescaled to our J2/R",
        "constants": {"mu_m3_s2": MU, "r_eq_m": R_EQ, "j2": J2,
                      "brahe_internal_j2": J2_BRAHE, "brahe_internal_r_eq_m": R_BRAHE,
                      "note": "Basilisk takes R and J2 as arguments (ours used); mu enters only the "
                              "Cartesian -> osculating conversion (two-body, our mu)"},
        "theory_accuracy_note": "first-order in J2: O(J2^2) truncation gives tens of metres in a "
                                "(see round_trip and scatter_over_day); J3..J6 not modelled",
        "cases": {},
    }
    worst = {}
    for name in CASES:
        path, arr = load(name)
        # ------------------------------------------------------------ whole-day checks
        osc_f = np.array([cartesian_to_kepler(y) for y in arr[:, 1:]])
        mean_f = np.array([bsk_map(o, -1) for o in osc_f])
        osc_m = np.array([with_mean_anomaly(o) for o in osc_f])
        mean_m = np.array([with_mean_anomaly(o) for o in mean_f])
        w = np.zeros(7)
        for o, mb in zip(osc_m, mean_m):
            w = np.maximum(w, np.abs(list(diffs(brahe_osc_to_mean(o), mb).values())))
        worst[name] = w
        print(f"{name}: max |brahe(M wrapped, rescaled) - Basilisk| over 1441 rows: a {w[0]:.1e} m,"
              f" e {w[1]:.1e}, i {w[2]:.1e}, RAAN {w[3]:.1e}, argp+M {w[4]:.1e}, argp {w[5]:.1e},"
              f" M {w[6]:.1e} deg")
        assert w[0] < 1e-6 and w[1] < 1e-6 and w[2] < 1e-6 and w[3] < 1e-5 and w[4] < 1e-5, w
        ptp = lambda v: float(np.max(v) - np.min(v))
        scatter = {
            "mean_a_average_m": float(np.mean(mean_f[:, 0])),
            "mean_a_std_m": float(np.std(mean_f[:, 0])),
            "mean_a_peak_to_peak_m": ptp(mean_f[:, 0]),
            "mean_e_average": float(np.mean(mean_f[:, 1])),
            "mean_e_peak_to_peak": ptp(mean_f[:, 1]),
            "mean_i_average_deg": math.degrees(float(np.mean(mean_f[:, 2]))),
            "mean_i_peak_to_peak_deg": math.degrees(ptp(mean_f[:, 2])),
            "osc_a_peak_to_peak_m": ptp(osc_f[:, 0]),
            "osc_e_peak_to_peak": ptp(osc_f[:, 1]),
            "osc_i_peak_to_peak_deg": math.degrees(ptp(osc_f[:, 2])),
            "note": "Basilisk mean elements at all 1441 rows (60 s); first-order theory makes a, e, "
                    "i constant, the spread is O(J2^2) truncation + unmodelled J3..J6 terms",
        }
        print(f"{name}: over the day: osc a p-p {scatter['osc_a_peak_to_peak_m']:.1f} m -> mean a "
              f"p-p {scatter['mean_a_peak_to_peak_m']:.2f} m (std {scatter['mean_a_std_m']:.2f}, avg "
              f"{scatter['mean_a_average_m']:.3f}); osc e p-p {scatter['osc_e_peak_to_peak']:.2e} -> "
              f"mean {scatter['mean_e_peak_to_peak']:.2e}; osc i p-p "
              f"{scatter['osc_i_peak_to_peak_deg']:.2e} -> mean {scatter['mean_i_peak_to_peak_deg']:.2e}"
              " deg")
        # ------------------------------------------------------------ the three epochs
        rows = []
        for t in EPOCHS:
            k = int(np.flatnonzero(arr[:, 0] == t)[0])
            y = arr[k, 1:]
            o_f, o_m, mb_f, mb = osc_f[k], osc_m[k], mean_f[k], mean_m[k]
            # osculating cross-checks
            rv = om.rv2elem(MU, y[:3], y[3:])
            rv_m = with_mean_anomaly([rv.a, rv.e, rv.i, rv.Omega, rv.omega, rv.f])
            d_rv = diffs(rv_m, o_m)
            assert abs(d_rv["da_m"]) < 1e-6 and abs(d_rv["darglat_deg"]) < 1e-5, d_rv
            d_bh_osc = diffs(np.array(bh.state_eci_to_koe(y, RAD), dtype=float), o_m)
            # brahe cross-check
            m_bh = brahe_osc_to_mean(o_m)
            m_bh_naive = brahe_osc_to_mean(o_m, scale=1.0, wrap=False)
            # round trip (Basilisk)
            back = with_mean_anomaly(bsk_map(mb_f, +1))
            rec = {
                "t_s": float(t),
                "state_osc": [float(v) for v in y],
                "state_osc_units": "x, y, z [m], vx, vy, vz [m/s], inertial",
                "osc": describe(o_m),
                **describe(mb),
                "mean_minus_osc": diffs(mb, o_m),
                "brahe_cross_check": {
                    "mean": describe(m_bh),
                    "minus_basilisk": diffs(m_bh, mb),
                    "note": "brahe with M wrapped to (-pi, pi] and a rescaled to our J2, R; "
                            "argp and M differ individually (brahe lacks sin 2w in the "
                            "long-period terms), their sum agrees",
                },
                "brahe_naive_minus_basilisk": {
                    **diffs(m_bh_naive, mb),
                    "note": "brahe called plainly (M in [0, 2 pi), its own J2/R): wrong RAAN and "
                            "arglat when M > pi",
                },
                "round_trip_mean_to_osc_minus_osc": diffs(back, o_m),
            }
            rows.append(rec)
            print(f"{name} t={t:7.0f} osc : a {o_m[0]:.4f} m, e {o_m[1]:.8f}, i "
                  f"{math.degrees(o_m[2]):.8f}, RAAN {math.degrees(o_m[3]):.8f}, argp+M "
                  f"{rec['osc']['arglat_deg']:.8f} deg")
            print(f"{name} t={t:7.0f} mean: a {rec['a_m']:.4f} m (mean - osc "
                  f"{rec['mean_minus_osc']['da_m']:+.4f} m), e {rec['e']:.8f}, i {rec['i_deg']:.8f},"
                  f" RAAN {rec['raan_deg']:.8f}, argp+M {rec['arglat_deg']:.8f}, argp+nu "
                  f"{rec['arglat_true_deg']:.8f}, argp {rec['argp_deg']:.5f}")
            print(f"    brahe (wrapped, rescaled) - Basilisk: {fmt(rec['brahe_cross_check']['minus_basilisk'])}")
            print(f"    brahe (naive)             - Basilisk: {fmt(diffs(m_bh_naive, mb))}")
            print(f"    own osc: Basilisk rv2elem - own: {fmt(d_rv)}")
            print(f"    own osc: brahe state_eci_to_koe - own: da {d_bh_osc['da_m']:+.2e} m, "
                  f"de {d_bh_osc['de']:+.1e}, darglat {d_bh_osc['darglat_deg']:+.1e} deg")
            print(f"    round trip mean->osc - osc: {fmt(rec['round_trip_mean_to_osc_minus_osc'])}")
        out["cases"][name] = {
            "source_csv": str(path.relative_to(ROOT)),
            "epochs": rows,
            "scatter_over_day": scatter,
            "brahe_vs_basilisk_max_abs_over_day": dict(zip(
                ["a_m", "e", "i_deg", "raan_deg", "arglat_deg", "argp_deg", "M_deg"],
                [float(v) for v in worst[name]])),
        }
    if not args.no_write:
        OUT.write_text(json.dumps(out, indent=2) + "\n")
        print(f"wrote {OUT.relative_to(ROOT)} ({OUT.stat().st_size} bytes)")


if __name__ == "__main__":
    sys.exit(main())

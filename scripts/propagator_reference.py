#!/usr/bin/env python3
"""Independent reference trajectories for the orbit propagator (zonal J2..J6 Earth, one day).

Library: brahe 1.8.0 (PyPI), full library propagator: `brahe.NumericalOrbitPropagator`, Cowell
(Cartesian) integration with brahe's RKN1210 (Runge-Kutta-Nystrom 12(10)), abs_tol = rel_tol =
1e-12 (`NumericalPropagationConfig.high_precision()`), max step 900 s (brahe default). The output
grid is reached by `propagate_to(t0 + k*60 s)`, so every row is an integrator node (no dense-output
interpolation). numpy 2.4.6, scipy 1.17.1, Python 3.11.7.

Cross-check (always run): an independent implementation in this file, written from the formula
below without brahe: scipy 1.17.1 `solve_ivp(method="DOP853", rtol=1e-13, atol=1e-9 m / 1e-12 m/s)`
with the zonal accelerations taken from the Legendre-polynomial gradient. The script fails if the
two trajectories differ by more than 1 cm in position anywhere; the CSVs hold brahe's states.

Force model (exactly this, nothing else):
  * inertial frame whose z axis is the Earth's spin axis; the field is axially symmetric, so no
    Earth orientation matters. (brahe is set to `FrameTransformationModel.EARTH_ROTATION_ONLY`,
    i.e. the body-fixed frame is a pure rotation about z, with a zero static EOP provider; for an
    order-0 field that rotation has no effect, which the cross-check confirms.)
  * point mass mu = 3.986004418e14 m^3/s^2, reference radius R = 6378137.0 m;
  * zonal harmonics only, unnormalized, U = mu/r * [1 - sum_{n=2..6} J_n (R/r)^n P_n(sin lat)],
    J2 = 1.08262668e-3, J3 = -2.5324105185677225e-6, J4 = -1.6198975999169731e-6,
    J5 = -2.2775359073083618e-7, J6 = 5.406665762838132e-7.
    brahe's built-in constants differ (GM_EARTH = 3.986004415e14, R_EARTH = 6378136.3,
    J2_EARTH = 1.0826261738522227e-3), so its closed-form `earth_zonal` option is NOT used. Instead
    the script writes a 6x6 ICGEM .gfc file (to a temporary directory) holding GM and R above,
    C00 = 1, fully normalized C_n0 = -J_n / sqrt(2n+1) for n = 2..6 and every other coefficient
    0, and hands it to brahe as `GravityConfiguration.spherical_harmonic(6, 0, from_file(...))`.
    The central term mu/r^2 is the model's C00 term with the file's GM.
  * no drag, third bodies, SRP, relativity, tides.

Cases: initial osculating Keplerian elements at t = 0 converted to Cartesian with the same mu
(own conversion, via the perifocal frame):
  iss: a = R + 440 km, e = 0.005, i = 51.5, RAAN = 30, argp = 40, true anomaly = 10 (deg)
  sso: a = R + 550 km, e = 0.005, i = 98.0, RAAN = 200, argp = 90, true anomaly = 0 (deg)
Each is propagated 86400 s; a state every 60 s (1441 rows, the first being the initial state).

Output: flight-dynamics/tests/data/propagator/{iss,sso}_j2j6_1day.csv, header
`t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s`, values as repr() (shortest round-trip double).

The script also prints its sanity checks: conservation of the energy (including the zonal
potential) and of h_z, the mean RAAN drift against -1.5 n J2 (R/p)^2 cos i, and the largest
brahe-vs-scipy difference.

Runs fully offline (no data download: the EOP provider is static zero, the gravity file is
written locally). Usage:
  pip install brahe==1.8.0 numpy==2.4.6 scipy==1.17.1
  python3 scripts/propagator_reference.py            # writes the CSVs
  python3 scripts/propagator_reference.py --no-write # checks only
"""
import argparse
import math
import pathlib
import sys
import tempfile

import numpy as np
from scipy.integrate import solve_ivp

import brahe as bh

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "flight-dynamics" / "tests" / "data" / "propagator"

MU = 3.986004418e14
R_EQ = 6378137.0
J = {
    2: 1.08262668e-3,
    3: -2.5324105185677225e-6,
    4: -1.6198975999169731e-6,
    5: -2.2775359073083618e-7,
    6: 5.406665762838132e-7,
}
N_MAX = 6
DURATION = 86400.0
STEP = 60.0

CASES = {
    "iss": dict(a=R_EQ + 440e3, e=0.005, i=51.5, raan=30.0, argp=40.0, nu=10.0),
    "sso": dict(a=R_EQ + 550e3, e=0.005, i=98.0, raan=200.0, argp=90.0, nu=0.0),
}

HEADER = "t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s"


# ---------------------------------------------------------------- independent implementation
def kepler_to_cartesian(mu, a, e, i, raan, argp, nu):
    """Osculating elements (angles in degrees, true anomaly) -> inertial position, velocity."""
    i, raan, argp, nu = (math.radians(v) for v in (i, raan, argp, nu))
    p = a * (1.0 - e * e)
    r = p / (1.0 + e * math.cos(nu))
    r_pf = np.array([r * math.cos(nu), r * math.sin(nu), 0.0])
    v_pf = math.sqrt(mu / p) * np.array([-math.sin(nu), e + math.cos(nu), 0.0])
    cO, sO = math.cos(raan), math.sin(raan)
    cw, sw = math.cos(argp), math.sin(argp)
    ci, si = math.cos(i), math.sin(i)
    rot = np.array([
        [cO * cw - sO * sw * ci, -cO * sw - sO * cw * ci, sO * si],
        [sO * cw + cO * sw * ci, -sO * sw + cO * cw * ci, -cO * si],
        [sw * si, cw * si, ci],
    ])
    return np.concatenate([rot @ r_pf, rot @ v_pf])


def legendre(s):
    """P_n(s) and dP_n/ds for n = 0..N_MAX (Bonnet recursion)."""
    p = [1.0, s]
    dp = [0.0, 1.0]
    for n in range(2, N_MAX + 1):
        p.append(((2 * n - 1) * s * p[n - 1] - (n - 1) * p[n - 2]) / n)
        dp.append(n * p[n - 1] + s * dp[n - 1])
    return p, dp


def zonal_potential(r):
    """U (positive convention, a = grad U) including the point mass."""
    rn = math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2])
    p, _ = legendre(r[2] / rn)
    s = 1.0
    for n in range(2, N_MAX + 1):
        s -= J[n] * (R_EQ / rn) ** n * p[n]
    return MU / rn * s


def zonal_accel(r):
    """grad U, U = mu/r - sum mu J_n R^n r^-(n+1) P_n(z/r)."""
    x, y, z = r
    rn2 = x * x + y * y + z * z
    rn = math.sqrt(rn2)
    s = z / rn
    p, dp = legendre(s)
    # U = sum_n k_n r^-(n+1) P_n(s) with k_0 = mu, k_n = -mu J_n R^n
    # grad = [-(n+1) k_n r^-(n+2) P_n - s k_n r^-(n+1) dP_n / r] r_hat + k_n r^-(n+2) dP_n e_z
    radial = -MU / rn2
    axial = 0.0
    for n in range(2, N_MAX + 1):
        k = -MU * J[n] * R_EQ**n * rn ** (-(n + 2))
        radial += -(n + 1) * k * p[n] - s * k * dp[n]
        axial += k * dp[n]
    return np.array([radial * x / rn, radial * y / rn, radial * z / rn + axial])


def propagate_scipy(x0, times):
    def rhs(_t, y):
        return np.concatenate([y[3:], zonal_accel(y[:3])])

    sol = solve_ivp(rhs, (times[0], times[-1]), x0, method="DOP853", t_eval=times,
                    rtol=1e-13, atol=[1e-9] * 3 + [1e-12] * 3)
    if not sol.success:
        sys.exit(f"scipy DOP853 failed: {sol.message}")
    return sol.y.T


# ---------------------------------------------------------------- brahe
def write_gfc(path):
    lines = [
        "begin_of_head",
        "modelname zonal_j2_j6",
        "product_type gravity_field",
        f"earth_gravity_constant {MU!r}",
        f"radius {R_EQ!r}",
        f"max_degree {N_MAX}",
        "norm fully_normalized",
        "tide_system tide_free",
        "errors no",
        "",
        "key L M C S",
        "end_of_head",
    ]
    for n in range(N_MAX + 1):
        for m in range(n + 1):
            if n == 0:
                c = 1.0
            elif n >= 2 and m == 0:
                c = -J[n] / math.sqrt(2 * n + 1)
            else:
                c = 0.0
            lines.append(f"gfc {n} {m} {c!r} 0.0")
    path.write_text("\n".join(lines) + "\n")


def check_gfc_model(gfc):
    """brahe's evaluation of the file against zonal_accel at a few points (must agree ~1e-15)."""
    model = bh.GravityModel.from_file(str(gfc))
    assert model.gm == MU and model.radius == R_EQ, (model.gm, model.radius)
    worst = 0.0
    rng = np.random.default_rng(1)
    for _ in range(200):
        r = rng.normal(size=3)
        r *= rng.uniform(R_EQ + 200e3, R_EQ + 2000e3) / np.linalg.norm(r)
        a_bh = bh.accel_gravity_spherical_harmonics(r, np.eye(3), model, N_MAX, 0)
        a_own = zonal_accel(r)
        worst = max(worst, np.linalg.norm(a_bh - a_own) / np.linalg.norm(a_own))
    return worst


def propagate_brahe(x0, times, gfc):
    bh.set_global_eop_provider_from_static_provider(bh.StaticEOPProvider.from_zero())
    epoch = bh.Epoch.from_datetime(2024, 1, 1, 0, 0, 0.0, 0.0, bh.TimeSystem.UTC)  # arbitrary
    gravity = bh.GravityConfiguration.spherical_harmonic(
        N_MAX, 0, model_type=bh.GravityModelType.from_file(str(gfc)))
    forces = bh.ForceModelConfig(
        gravity=gravity, frame_transform=bh.FrameTransformationModel.EARTH_ROTATION_ONLY)
    config = bh.NumericalPropagationConfig.high_precision()  # RKN1210, 1e-12 / 1e-12
    prop = bh.NumericalOrbitPropagator(epoch, x0, config, forces)
    out = [np.array(x0, dtype=float)]
    for t in times[1:]:
        prop.propagate_to(epoch + float(t))
        assert abs((prop.current_epoch() - epoch) - t) < 1e-9
        out.append(np.array(prop.current_state(), dtype=float))
    return np.array(out)


# ---------------------------------------------------------------- checks
def energy(y):
    return 0.5 * float(y[3:] @ y[3:]) - zonal_potential(y[:3])


def raan_deg(y):
    h = np.cross(y[:3], y[3:])
    return math.degrees(math.atan2(h[0], -h[1]))


def checks(name, el, times, traj):
    e = np.array([energy(y) for y in traj])
    hz = traj[:, 0] * traj[:, 4] - traj[:, 1] * traj[:, 3]
    de = np.max(np.abs(e - e[0])) / abs(e[0])
    dhz = np.max(np.abs(hz - hz[0])) / abs(hz[0])
    raan = np.unwrap(np.radians([raan_deg(y) for y in traj]))
    rate = np.polyfit(times, raan, 1)[0]
    a, ecc = el["a"], el["e"]
    p = a * (1 - ecc * ecc)
    n = math.sqrt(MU / a**3)
    rate_j2 = -1.5 * n * J[2] * (R_EQ / p) ** 2 * math.cos(math.radians(el["i"]))
    print(f"{name}: rel. energy drift {de:.2e}, rel. h_z drift {dhz:.2e}")
    print(f"{name}: RAAN rate fit {math.degrees(rate) * 86400:.6f} deg/day, "
          f"-1.5 n J2 (R/p)^2 cos i = {math.degrees(rate_j2) * 86400:.6f} deg/day, "
          f"ratio {rate / rate_j2:.5f}")
    return de, dhz, rate / rate_j2


def write_csv(path, times, traj):
    with path.open("w") as f:
        f.write(HEADER + "\n")
        for t, y in zip(times, traj):
            f.write(",".join(repr(float(v)) for v in (t, *y)) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-write", action="store_true", help="run the checks, write no CSV")
    args = ap.parse_args()

    times = np.arange(0.0, DURATION + STEP / 2, STEP)
    assert len(times) == 1441 and times[-1] == DURATION
    ok = True
    with tempfile.TemporaryDirectory() as tmp:
        gfc = pathlib.Path(tmp) / "zonal_j2_j6.gfc"
        write_gfc(gfc)
        print(f"brahe {bh.__version__}: gfc model vs own zonal_accel, max rel. diff "
              f"{check_gfc_model(gfc):.2e}")
        for name, el in CASES.items():
            x0 = kepler_to_cartesian(MU, **el)
            traj = propagate_brahe(x0, times, gfc)
            ref = propagate_scipy(x0, times)
            dpos = np.max(np.linalg.norm(traj[:, :3] - ref[:, :3], axis=1))
            dvel = np.max(np.linalg.norm(traj[:, 3:] - ref[:, 3:], axis=1))
            print(f"{name}: x0 = {[repr(float(v)) for v in x0]}")
            print(f"{name}: brahe RKN1210 vs scipy DOP853: max |dr| {dpos * 1e3:.3f} mm, "
                  f"max |dv| {dvel * 1e6:.3f} um/s")
            de, dhz, ratio = checks(name, el, times, traj)
            checks(name + " (scipy)", el, times, ref)
            ok &= dpos < 1e-2 and de < 1e-10 and dhz < 1e-10 and abs(ratio - 1) < 0.02
            if not args.no_write:
                OUT.mkdir(parents=True, exist_ok=True)
                path = OUT / f"{name}_j2j6_1day.csv"
                write_csv(path, times, traj)
                print(f"{name}: wrote {path.relative_to(ROOT)} ({path.stat().st_size} bytes)")
    if not ok:
        sys.exit("a sanity check failed")


if __name__ == "__main__":
    main()

"""Flutter: Goland validation, Theodorsen's function, the flutter claims of the paper.

Reference values: docs/references.md (section 1, Goland wing; section 3,
Theodorsen); trends: docs/references.md section 7, items 2 and 6-9.
"""

from __future__ import annotations

import contextlib
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import wingstore
from tests.conftest import TWO_PI, goland_dict
from wingstore.aero import theodorsen

#: Store of the flutter trend tests (Figs. 11-14): the paper gives no c.g. offset or
#: inertia; c.g. 0.3 c aft of the elastic axis and K = 0.1 c are chosen here (a store
#: behind the axis lowers the flutter speed: Runyan & Sewall, NACA TN-1594).
STORE = {"offset": 0.3, "gyration": 0.1}


@pytest.fixture(scope="module")
def goland_flutter() -> wingstore.Flutter:
    return wingstore.flutter(goland_dict())


def test_goland_flutter_speed_and_frequency(goland_flutter):
    """Goland & Luke (1948) exact strip-theory solution: 137.2 m/s (1 %), 11.25 Hz (3 %)."""
    assert goland_flutter.flutter_speed_m_s == pytest.approx(137.2, rel=0.01)
    assert goland_flutter.flutter_frequency_hz == pytest.approx(11.25, rel=0.03)


def test_item7_goland_flutter_is_first_torsion(goland_flutter):
    """docs/references.md section 7, item 7: bending-torsion flutter of the 1st torsion mode."""
    assert goland_flutter.flutter_mode == "1st torsion"
    first = goland_flutter.crossings[0]
    assert (first.kind, first.direction) == ("flutter", "onset")


def test_flutter_point_has_zero_damping(goland_flutter):
    """The root followed from the 1st torsion mode has |g| < 1e-8 at the flutter speed."""
    data = wingstore.vg(goland_dict(), [goland_flutter.flutter_speed_m_s])
    j = data.labels.index("1st torsion")
    assert abs(data.damping[0, j]) < 1e-8
    assert data.frequency_hz[0, j] == pytest.approx(goland_flutter.flutter_frequency_hz,
                                                    rel=1e-9)


def test_dynamic_divergence_equals_static_for_unswept_wing(goland_flutter):
    """At zero sweep the quasi-steady limit of the unsteady loads is Eq. (19) with a0 = 2 pi,
    so the root at p = 0 comes at the static divergence speed (docs/references.md: 252.3 m/s)."""
    assert goland_flutter.divergence_speed_m_s == pytest.approx(252.3, rel=5e-3)
    same_aero = goland_dict(aero={"lift_slope": TWO_PI, "aerodynamic_centre": 0.25})
    assert goland_flutter.divergence_speed_m_s == pytest.approx(
        wingstore.divergence(same_aero).speed_m_s, rel=1e-9)
    # the flutter result also reports Eq. 18's divergence with the case's own lift slope
    assert goland_flutter.static_divergence_speed_m_s == wingstore.divergence(
        goland_dict()).speed_m_s
    assert any(c.kind == "divergence" for c in goland_flutter.crossings)


def test_flutter_converges_with_terms(goland_flutter):
    """n = 4, 7, 10: the flutter speed settles (successive changes shrink, < 0.1 % at 7)."""
    v4, v10 = (wingstore.flutter(goland_dict(solver={"terms": n})).flutter_speed_m_s
               for n in (4, 10))
    v7 = goland_flutter.flutter_speed_m_s
    assert abs(v10 - v7) < abs(v7 - v4) + 1e-9 * v7
    assert abs(v10 - v7) < 1e-3 * v7


def test_theodorsen_exact_against_tables():
    """Tabulated C(k) (Bisplinghoff, Ashley & Halfman, Table 5-1) and the limits 1 and 1/2."""
    k = np.array([0.1, 0.5, 1.0])
    np.testing.assert_allclose(theodorsen(k).real, [0.8319, 0.5979, 0.5394], atol=1e-4)
    np.testing.assert_allclose(theodorsen(k).imag, [-0.1723, -0.1507, -0.1003], atol=1e-4)
    assert theodorsen(0.0) == 1.0
    assert abs(theodorsen(1e4) - 0.5) < 1e-4


def test_rational_theodorsen_fits_exact():
    """docs/references.md section 3: the fit of Eq. (23) agrees to about 1e-5 for k in [0.1, 2]
    (with G's sign for exp(i w t)); it is poor as k -> 0 (G(0) = -0.022)."""
    k = np.linspace(0.1, 2.0, 200)
    assert np.abs(theodorsen(k, "rational") - theodorsen(k)).max() < 1e-5
    assert theodorsen(0.0, "rational").imag == pytest.approx(-0.001995 / 0.089318, rel=1e-9)


def test_rational_theodorsen_gives_nearly_the_same_flutter(goland_flutter):
    rational = wingstore.flutter(goland_dict(aero={"theodorsen": "rational"}))
    assert rational.flutter_speed_m_s == pytest.approx(goland_flutter.flutter_speed_m_s,
                                                       rel=1e-3)


def test_strip_theory_variants_agree_at_zero_sweep(goland_flutter):
    """docs/references.md section 5: the swept strip-theory variants coincide without sweep."""
    for variant in ("circulatory", "full"):
        v = wingstore.flutter(goland_dict(aero={"strip_theory": variant})).flutter_speed_m_s
        assert v == pytest.approx(goland_flutter.flutter_speed_m_s, rel=1e-10)


def test_structural_damping_raises_flutter_speed(goland_flutter):
    damped = wingstore.flutter(goland_dict(aero={"structural_damping": 0.02}))
    assert damped.flutter_speed_m_s > goland_flutter.flutter_speed_m_s


def test_item2_shear_flexibility_lowers_flutter_speed(goland_flutter):
    """docs/references.md sec. 7, item 2: R = 100 lowers the flutter speed against R -> 0."""
    speeds = [wingstore.flutter(goland_dict(wing={"shear_ratio": r})).flutter_speed_m_s
              for r in (10.0, 100.0, 300.0)]
    assert np.all(np.diff([goland_flutter.flutter_speed_m_s, *speeds]) < 0)


def tip_weight(offset: float, shear_ratio: float = 0.0) -> wingstore.Flutter:
    """Stand-in for Goland & Luke's tip-weight wing (docs/references.md section 2: its data are
    not public): the Goland wing with a tip store of 0.2 wing masses, K = 0.1 c."""
    return wingstore.flutter(goland_dict(wing={"shear_ratio": shear_ratio}, tip_store={
        "mass_ratio": 0.2, "offset": offset, "gyration": 0.1}))


@pytest.mark.parametrize("shear_ratio", [0.0, 100.0])
def test_item6_tip_weight_cg_aft_lowers_flutter_speed_frequency_changes_less(shear_ratio):
    """Fig. 10: moving the tip weight's c.g. aft lowers the flutter speed sharply, forward
    raises it strongly; the flutter frequency changes much less."""
    results = [tip_weight(e, shear_ratio) for e in (-0.1, 0.0, 0.1, 0.3, 0.5)]
    v = np.array([r.flutter_speed_m_s for r in results])
    f = np.array([r.flutter_frequency_hz for r in results])
    assert np.all(np.diff(v) < 0)
    assert v[0] / v[1] > 1.1 and v[-1] / v[1] < 0.8
    assert np.ptp(f) / f.mean() < 0.5 * np.ptp(v) / v.mean()


def swept(sweep: float, mass_ratio: float) -> wingstore.Flutter:
    stores = [{"mass_ratio": mass_ratio, "position": 0.5, **STORE}] if mass_ratio else []
    return wingstore.flutter(goland_dict(wing={"sweep": sweep}, stores=stores))


def test_item8_mid_span_store_lowers_flutter_speed_at_all_sweeps():
    """Fig. 11: a 0.7 store at mid-span lowers V_F at every sweep, with the clean wing's
    trend in sweep (lowest near zero sweep, rising both ways)."""
    sweeps = [-30.0, -15.0, 0.0, 15.0, 30.0]
    clean = np.array([swept(s, 0.0).flutter_speed_m_s for s in sweeps])
    store = np.array([swept(s, 0.7).flutter_speed_m_s for s in sweeps])
    assert np.all(store < clean)
    for v in (clean, store):
        assert v[0] > v[2] and v[-1] > v[2]


def test_item8_flutter_frequency_falls_towards_forward_sweep():
    """Fig. 12: approaching the sweep where flutter meets divergence (forward sweep), the
    flutter frequency falls."""
    f = [swept(s, 0.0).flutter_frequency_hz for s in (0.0, -15.0, -30.0, -40.0)]
    assert np.all(np.diff(f) < 0)


def positioned(eta: float, mass_ratio: float) -> wingstore.Flutter:
    return wingstore.flutter(goland_dict(stores=[{"mass_ratio": mass_ratio, "position": eta,
                                                  **STORE}]))


@pytest.mark.parametrize("mass_ratio", [0.1, 0.7])
def test_item9_store_position_lowers_then_raises_flutter_speed(mass_ratio, goland_flutter):
    """Fig. 13: from the root to mid-span the flutter speed drops, towards the tip it rises
    again; even a small store lowers it clearly.  Fig. 14: the frequency falls outboard."""
    etas = [0.0, 0.2, 0.4, 0.5, 0.7, 0.9, 1.0]
    results = [positioned(e, mass_ratio) for e in etas]
    v = np.array([r.flutter_speed_m_s for r in results])
    f = np.array([r.flutter_frequency_hz for r in results])
    low = int(np.argmin(v))
    assert 0.3 <= etas[low] <= 0.7
    assert np.all(np.diff(v[: low + 1]) < 0) and np.all(np.diff(v[low:]) > 0)
    assert v[low] < 0.95 * goland_flutter.flutter_speed_m_s
    assert np.all(np.diff(f) < 0)


def test_cli_flutter_json():
    out = subprocess.run([sys.executable, "-m", "wingstore", "flutter", "examples/goland.yaml",
                          "--json", "--max-speed", "300"], capture_output=True, text=True,
                         check=True)
    data = json.loads(out.stdout)
    for key in ("flutter_speed_m_s", "flutter_frequency_hz", "reduced_frequency",
                "flutter_mode", "crossings", "divergence_speed_m_s"):
        assert key in data
    assert data["max_speed_m_s"] == 300.0
    assert data["flutter_speed_m_s"] == pytest.approx(137.2, rel=0.01)
    assert {c["direction"] for c in data["crossings"]} <= {"onset", "recovery"}


def test_cli_flutter_none_below_max_speed():
    out = subprocess.run([sys.executable, "-m", "wingstore", "flutter", "examples/goland.yaml",
                          "--json", "--max-speed", "100"], capture_output=True, text=True,
                         check=True)
    data = json.loads(out.stdout)
    assert data["flutter_speed_m_s"] is None and data["divergence_speed_m_s"] is None


def test_cli_vg_netcdf_and_plot(tmp_path):
    nc, png = tmp_path / "vg.nc", tmp_path / "vg.png"
    subprocess.run([sys.executable, "-m", "wingstore", "vg", "examples/goland.yaml",
                    "--speeds", "20:200:10", "--out", str(nc), "--plot", str(png)],
                   capture_output=True, text=True, check=True)
    with xr.open_dataset(nc) as ds:
        assert ds["speed"].attrs["units"] == "m s-1"
        assert ds["frequency"].attrs["units"] == "Hz"
        assert ds.sizes["speed"] == 10 and "long_name" in ds["damping"].attrs
        j = list(ds["mode_label"].values).index("1st torsion")
        g = ds["damping"].isel(mode=j).values
        # the torsion root goes unstable between 130 and 140 m/s (flutter at 137 m/s)
        assert g[ds["speed"].values < 130].max() < 0 < g[-1]
    assert png.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize("speeds", ["200:20:10", "0:100:5", "a:b:c", "10:100"])
def test_cli_vg_rejects_bad_speeds(speeds, tmp_path):
    nc = tmp_path / "vg.nc"
    out = subprocess.run([sys.executable, "-m", "wingstore", "vg", "examples/goland.yaml",
                          "--speeds", speeds, "--out", str(nc)], capture_output=True, text=True)
    assert out.returncode == 2 and out.stdout == "" and not nc.exists()
    assert out.stderr.count("\n") == 1 and "--speeds" in out.stderr


def test_max_speed_is_checked():
    with pytest.raises(wingstore.CaseError, match="max_speed"):
        wingstore.flutter(goland_dict(), max_speed=math.inf)


def test_hump_between_two_stable_samples_is_detected():
    """The step control's parabola test: g = 0.1 - (V - 1.5)^2 sampled at V = 0, 1, 2 is
    negative at every sample but positive at its vertex V = 1.5; shifted down it is not."""
    from wingstore.compiled import hidden

    for shift, want in ((0.0, True), (-0.2, False)):
        g = [0.1 + shift - (v - 1.5) ** 2 for v in (0.0, 1.0, 2.0)]
        assert hidden(0.0, 1.0, 2.0, *g) is want


@pytest.mark.parametrize(("sections", "low", "high"), [
    ({"solver": {"terms": 2}}, 500.0, 10000.0),
    ({"solver": {"terms": 1}, "wing": {"shear_ratio": 100.0}}, 500.0, 800.0),
])
def test_flutter_speed_does_not_depend_on_the_search_range(sections, low, high):
    """The lowest onset below both limits is the same whatever the limit: found by
    hypothesis (tests/test_properties.py), where a crossing inside the march's first
    step was missed because g(V = 0) is exactly 0 and has no sign to compare."""
    a, b = (wingstore.flutter(goland_dict(**sections), max_speed=m) for m in (low, high))
    assert a.flutter_speed_m_s is not None and a.flutter_speed_m_s < low
    assert b.flutter_speed_m_s == pytest.approx(a.flutter_speed_m_s, rel=1e-9)


def test_flutter_with_one_term_and_no_tight_root_does_not_raise():
    """n = 1 leaves two roots, neither steering the step past divergence (hypothesis)."""
    result = wingstore.flutter(goland_dict(solver={"terms": 1}), max_speed=5000.0)
    assert isinstance(result.converged, bool)


def test_vg_at_a_single_speed_keeps_every_root():
    """A V-g query at just the flutter speed must find the zero-damping root, as a query
    that also passes through 300 m/s does; no two reported roots may coincide."""
    case = goland_dict(wing={"plate_thickness_ratio": 0.5, "poisson_ratio": 0.0},
                       solver={"terms": 3},
                       tip_store={"mass_ratio": 1.0, "offset": -1.5, "gyration": 0.0})
    onset = wingstore.flutter(case)
    for speeds in ([onset.flutter_speed_m_s], [300.0, onset.flutter_speed_m_s]):
        data = wingstore.vg(case, speeds)
        at = np.argmin(np.abs(data.frequency_hz[-1] - onset.flutter_frequency_hz))
        assert abs(data.frequency_hz[-1, at] - onset.flutter_frequency_hz) < 1e-6
        assert abs(data.damping[-1, at]) < 1e-6


def _pk_sigma(model, p: complex, speed: float) -> np.ndarray:
    """Singular values of the p-k matrix T(p) (Eq. T8.1) assembled from the case's Q(w, V)
    (``aero.matrix``), not from the solver's kernel; w = |Im p|, floored as the solver
    does."""
    w = max(abs(p.imag), wingstore.flutter_solver.K_MIN * speed * model.cos / model.b)
    q = model.aero.matrix(np.array([w]), speed)[0]
    t = p * p * np.eye(model.r) + model.stiff - (q.real + p / w * q.imag)
    return np.linalg.svd(t, compute_uv=False)


def test_a_crossing_is_refined_from_its_own_march_points(monkeypatch):
    """A bracket's ends are consecutive march points of one steering root, so their vectors
    match as the step control requires (MAC >= 0.9).  The lower end once held views of the
    march's arrays, which later steps overwrote in place: the refinement of the Goland
    flutter crossing (125 - 137.5 m/s) started from the vector of the march's last point,
    MAC 0.72 against the upper end's."""
    solver = wingstore.flutter_solver
    seen = []

    def refine(stack, brackets):
        seen.extend(brackets)
        return real(stack, brackets)

    real = solver._refine
    monkeypatch.setattr(solver, "_refine", refine)
    wingstore.flutter(goland_dict())
    assert len(seen) >= 2
    for bracket in seen:
        (_, lower, _, _), (_, upper, _, _) = bracket.ends
        assert abs(np.vdot(lower, upper)) ** 2 >= 0.9, (bracket.root, bracket.lo, bracket.hi)


def test_a_vanished_pair_is_followed_on_the_real_axis():
    """The -45 deg wing of claim 8c (BCG strip theory): between 200 and 205 m/s the heavily
    damped 1st bending pair vanishes (the p-k equation is not analytic in p: two of its roots
    meet and disappear; a local minimization from the 200 m/s root finds no root at 205 m/s)
    and its tracker's Newton fails.  It is now followed on the real axis, where the pair's
    real roots are, as at 210 m/s; before, it was left at a non-root and flagged not
    converged.  The Goland wing at n = 10 terms was flagged for the same reason (its
    tracker then landed on the flutter root): now converged, with n = 11's flutter speed
    (docs/theory.md section 8)."""
    from scipy.optimize import minimize

    raw = goland_dict(wing={"sweep": -45.0}, aero={"strip_theory": "bcg"})
    speeds = np.linspace(5.0, 300.0, 60)  # claim_8c_vg's
    data = wingstore.vg(raw, speeds)
    assert data.converged.all()
    model = wingstore.flutter_solver._Model(wingstore.load_case(raw))
    at = {v: int(np.flatnonzero(speeds == v)[0]) for v in (200.0, 205.0, 210.0)}
    roots = data.decay_rate + 1j * TWO_PI * data.frequency_hz
    before = roots[at[200.0], 0]
    for v, root in ((200.0, before), (205.0, roots[at[205.0], 0]), (210.0, roots[at[210.0], 0])):
        sigma = _pk_sigma(model, root, v)
        assert sigma[-1] < 1e-12 * sigma[0]
    assert before.imag > 30.0
    # on the axis exactly: the complex solve's roundoff in Im p (about 1e-16 |p|, machine
    # dependent) is not reported as a frequency
    assert (data.frequency_hz[[at[205.0], at[210.0]], 0] == 0.0).all()

    def scaled(z):  # sigma_min(T) / |p|^2 at 205 m/s, as docs/theory.md measures it
        return _pk_sigma(model, complex(*z), 205.0)[-1] / abs(complex(*z)) ** 2

    gone = minimize(scaled, [before.real, before.imag], method="Nelder-Mead",
                    options={"xatol": 1e-8, "fatol": 1e-14, "maxiter": 2000})
    assert gone.x[1] > 10.0 and gone.fun > 0.01

    ten, eleven = (wingstore.flutter(goland_dict(solver={"terms": n})) for n in (10, 11))
    assert ten.converged
    assert ten.flutter_speed_m_s == pytest.approx(eleven.flutter_speed_m_s, rel=1e-12)


@contextlib.contextmanager
def using(build: str):
    """The compiled Newton iteration's ``build`` in use inside the block."""
    from wingstore import compiled

    before = compiled.use()
    compiled.use(build)
    try:
        yield
    finally:
        compiled.use(before)


@pytest.fixture(params=["avx2", "any"])
def build(request):
    """Each build of the compiled Newton iteration this machine runs, in turn."""
    from wingstore import compiled

    if request.param not in compiled.BUILDS:
        pytest.skip(f"this machine does not run the {request.param} build")
    with using(request.param):
        yield request.param


@pytest.mark.parametrize("r", [6, 7, 10])
@pytest.mark.parametrize("family", ["strip", "dlm"])
def test_one_compiled_newton_step_is_the_bordered_solve(family, r, build):
    """One Newton iteration of _pk.c's solve against the bordered system of docs/theory.md
    section 8 assembled in numpy from the kernel's psi_j and solved by LAPACK: random
    models (strip theory's one piece of 5 terms, exact and rational C(k); the lattice's
    pieces of 8), roots above, below and on the real axis (there w = Im p does not move);
    then, as the solver does, roots below the axis conjugated and vectors made unit.  Each
    build, and r + 1 below, at and above a multiple of the columns' padding."""
    from wingstore import compiled, dlm
    from wingstore.aero import UnsteadyAero
    from wingstore.flutter_solver import K_MIN, _stack_args

    rng = np.random.default_rng(7)
    models, m = 2, 40
    kern = (UnsteadyAero.kernel([type("A", (), {"kind": k}) for k in ("exact", "rational")])
            if family == "strip" else dlm.DLMAero.kernel([None] * models))
    pieces = 1 if family == "strip" else len(dlm.K_GRID)
    a = rng.standard_normal((models * pieces, kern.terms, r, r))
    w2 = rng.uniform(1.0, 50.0, (models, r))
    g_s, b, cos = np.array([0.0, 0.03]), np.array([0.9, 0.5]), np.array([1.0, 0.8])
    model = rng.integers(0, models, m)
    v = rng.uniform(5.0, 100.0, m)
    p = rng.standard_normal(m) + 1j * rng.uniform(1.0, 90.0, m) * rng.choice([-1, 1], m)
    p[:5] = p[:5].real  # static roots
    guess = rng.standard_normal((m, r)) + 1j * rng.standard_normal((m, r))
    new_p, new_x = p.copy(), guess.copy()
    dp, dx, done = np.zeros(m, complex), np.zeros((m, r), complex), np.zeros(m, np.uint8)
    stack = _stack_args(kern, a.reshape(models, pieces, kern.terms, r, r), w2, g_s, b, cos,
                        np.sqrt(w2))
    compiled.solve(stack, model, v, new_p, new_x, dp, dx, done, 1e-10, 1)

    x = guess / (np.abs(guess) ** 2).sum(axis=1)[:, None]  # x0 = x / |x|^2, x0^H x = 1
    x0h = x.conj()
    kappa = b[model] / (v * cos[model])
    floor = K_MIN / kappa
    w = np.maximum(np.abs(p.imag), floor)
    coef, piece = kern(model, p, w, v, kappa * w)
    mats = a[model * pieces + piece]
    g = g_s[model][:, None]
    q = (p / w)[:, None]
    prod = np.einsum("mcj,mjab,mb->mca", coef, mats, x)
    diag = (1.0 + g * q) * w2[model]
    jac = np.zeros((m, r + 1, r + 1), dtype=complex)
    jac[:, :r, :r] = -np.einsum("mj,mjab->mab", coef[:, 0], mats)
    jac[:, :r, :r] += np.einsum("ma,ab->mab", (p * p)[:, None] + diag, np.eye(r))
    jac[:, :r, r] = (2.0 * p[:, None] + g / w[:, None] * w2[model]) * x - prod[:, 1]
    jac[:, r, :r] = x0h
    rhs = np.zeros((m, r + 1, 3), dtype=complex)
    rhs[:, :r, 0] = prod[:, 0] - ((p * p)[:, None] + diag) * x
    rhs[:, r, 0] = 1.0 - np.einsum("ma,ma->m", x0h, x)
    moving = np.where(np.abs(p.imag) > floor, np.sign(p.imag), 0.0)[:, None]
    rhs[:, :r, 1] = (-(g * q / w[:, None]) * w2[model] * x - prod[:, 2]) * moving
    rhs[:, :r, 2] = prod[:, 3]
    z = np.linalg.solve(jac, rhs)
    lift = 1.0 + z[:, r, 1].imag
    step = z[:, :, 0] - (z[:, r, 0].imag / lift)[:, None] * z[:, :, 1]
    slope = z[:, :, 2] - (z[:, r, 2].imag / lift)[:, None] * z[:, :, 1]
    want_p, want_x = p + step[:, r], x + step[:, :r]
    want_dp, want_dx = slope[:, r], slope[:, :r]
    lower = want_p.imag < 0
    assert 5 < lower.sum() < m - 5
    for z in (want_p, want_x, want_dp, want_dx):
        z[lower] = z[lower].conj()
    size = np.linalg.norm(want_x, axis=1)[:, None]
    for got, want in ((new_p, want_p), (new_x, want_x / size), (dp, want_dp),
                      (dx, want_dx / size)):
        scale = np.abs(want).reshape(m, -1).max(axis=1)
        assert (np.abs(got - want).reshape(m, -1).max(axis=1) <= 1e-11 * scale).all()
    assert done.sum() < m  # one iteration: most roots are far from converged


def test_the_builds_of_the_compiled_iteration_give_one_answer():
    """The AVX2 build (fused multiply-adds, four doubles a vector) and the one for any
    machine round differently, nothing else: the Goland wing with stores, its flutter
    and divergence speeds and every crossing within 1e-10 relative, the same crossings,
    labels and flags."""
    from wingstore import compiled

    if "avx2" not in compiled.BUILDS:
        pytest.skip("this machine runs one build")
    case = wingstore.load_case(str(Path(__file__).parents[1] / "examples" / "goland_stores.yaml"))
    got = {}
    for build in ("avx2", "any"):
        with using(build):
            got[build] = wingstore.flutter(case)
    fast, plain = got["avx2"], got["any"]
    assert fast.converged and plain.converged and len(fast.crossings) >= 2
    assert [(c.mode, c.direction, c.kind) for c in fast.crossings] == [
        (c.mode, c.direction, c.kind) for c in plain.crossings]
    for a, b in zip(fast.crossings, plain.crossings, strict=True):
        assert a.speed_m_s == pytest.approx(b.speed_m_s, rel=1e-10)
        assert a.frequency_hz == pytest.approx(b.frequency_hz, rel=1e-10)
    assert fast.divergence_speed_m_s == pytest.approx(plain.divergence_speed_m_s, rel=1e-10)


def test_the_strip_kernel_is_theodorsen_and_its_derivatives():
    """Strip theory's compiled psi_j (Eq. T8.3 on Eq. T8.2): at p = i w they are phi_j with
    C(k) = aero.theodorsen (scipy's Hankel functions), exact and rational; their
    derivatives in p (at fixed w), w and V are those of psi by central differences."""
    from wingstore.aero import UnsteadyAero

    kern = UnsteadyAero.kernel([type("A", (), {"kind": k}) for k in ("exact", "rational")])
    b_cos = 0.9144

    def psi(lane: int, p: complex, w: float, v: float) -> np.ndarray:
        return kern(np.array([lane]), np.array([p]), np.array([w]), np.array([v]),
                    np.array([w * b_cos / v]))[0][0]

    for lane, kind in enumerate(("exact", "rational")):
        for w, v in ((60.0, 150.0), (41.0, 9.0), (3.0, 250.0)):
            c = complex(theodorsen(w * b_cos / v, kind))
            s = 1j * w
            phi = np.array([s * s, s * v, v * v, c * s * v, c * v * v])
            np.testing.assert_allclose(psi(lane, s, w, v)[0], phi, rtol=1e-14, atol=1e-12)
            p = -2.0 + 1j * w
            coef = psi(lane, p, w, v)
            for row, step in ((1, (1e-6, 0.0, 0.0)), (2, (0.0, 1e-6 * w, 0.0)),
                              (3, (0.0, 0.0, 1e-6 * v))):
                h = max(step)
                up = psi(lane, p + step[0], w + step[1], v + step[2])[0]
                down = psi(lane, p - step[0], w - step[1], v - step[2])[0]
                np.testing.assert_allclose(coef[row], (up - down) / (2 * h), rtol=1e-6,
                                           atol=1e-7 * np.abs(coef[row]).max())


def test_the_compiled_solver_refuses_arrays_of_the_wrong_size():
    """A wrong size would read or write outside an array: a ValueError naming it."""
    from wingstore import compiled
    from wingstore.aero import UnsteadyAero
    from wingstore.flutter_solver import _stack_args

    kern = UnsteadyAero.kernel([type("A", (), {"kind": "exact"})])
    r, m = 3, 2
    stack = _stack_args(kern, np.zeros((1, 1, 5, r, r)), np.ones((1, r)), np.zeros(1),
                        np.ones(1), np.ones(1), np.ones((1, r)))

    def args(**change):
        arrays = {"model": np.zeros(m, np.int64), "v": np.ones(m), "p": np.ones(m, complex) * 1j,
                  "x": np.ones((m, r), complex), "dp": np.zeros(m, complex),
                  "dx": np.zeros((m, r), complex), "done": np.zeros(m, np.uint8)} | change
        return (stack, *arrays.values(), 1e-10, 30)

    assert compiled.solve(*args()) > 0
    with pytest.raises(ValueError, match="x has 64 bytes, not 96"):
        compiled.solve(*args(x=np.ones((m, r - 1), complex)))
    with pytest.raises(ValueError, match="model 1: not one of the 1"):
        compiled.solve(*args(model=np.ones(m, np.int64)))
    with pytest.raises(ValueError, match="not C-contiguous"):
        compiled.solve(*args(v=np.ones((m, 2))[:, 0]))
    with pytest.raises(ValueError, match="w2 has 16 bytes, not 24"):
        compiled.solve((*stack[:6], np.ones((1, r - 1)), *stack[7:]), *args()[1:])

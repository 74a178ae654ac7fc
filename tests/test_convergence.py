"""Convergence of the extended Galerkin solution under refinement (n = 2..20).

Rayleigh-Ritz on nested trial spaces: frequencies converge monotonically
from above; so does the divergence pressure of the unswept wing (a
Rayleigh quotient of torsion alone).
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

import wingstore
from tests.conftest import goland_dict

ROOT = Path(__file__).resolve().parents[1]
TERMS = range(2, 13)


@pytest.mark.parametrize("shear_ratio", [0.0, 100.0])
def test_frequencies_converge_monotonically_from_above(shear_ratio):
    series = np.array([
        wingstore.modes(goland_dict(wing={"shear_ratio": shear_ratio},
                                    solver={"terms": n}), count=3).frequencies_hz
        for n in TERMS])
    steps = np.diff(series, axis=0)
    assert np.all(steps <= 1e-9 * series[1:])
    assert np.all(np.abs(steps[-1]) <= 1e-8 * series[-1])  # converged by n = 12


def test_divergence_converges_monotonically_from_above():
    series = np.array([wingstore.divergence(goland_dict(solver={"terms": n})).pressure_pa
                       for n in TERMS])
    assert np.all(np.diff(series) <= 1e-9 * series[1:])
    assert abs(series[-1] - series[-2]) <= 1e-10 * series[-1]


@pytest.mark.parametrize(("warping_stiffness", "terms"), [("plate", (14, 20)), ("box", (24, 30))])
def test_well_conditioned_up_to_thirty_terms(warping_stiffness, terms):
    """No loss of accuracy between two converged bases: the basis stays well conditioned.

    The closed-box warping stiffness leaves a root boundary layer of width
    sqrt(E Gamma / GJ) = 0.17 m (3 % of the span), resolved only from n = 24 on
    (at n = 7 the 1st torsion frequency is 0.3 % high); the solid plate's is smooth.
    """
    case = {"wing": {"shear_ratio": 100.0, "warping": True, "sweep": -30.0,
                     "warping_stiffness": warping_stiffness}}
    f_lo, f_hi = (wingstore.modes(goland_dict(**case, solver={"terms": n}),
                                  count=4).frequencies_hz for n in terms)
    np.testing.assert_allclose(f_hi, f_lo, rtol=1e-8)
    q_lo, q_hi = (wingstore.divergence(goland_dict(**case, solver={"terms": n})).pressure_pa
                  for n in terms)
    assert q_hi == pytest.approx(q_lo, rel=1e-8)


def test_store_frequencies_converge_from_above_to_twenty_terms():
    """A concentrated store makes the exact modes piecewise smooth, so convergence is
    algebraic, not spectral; it must still be monotone from above up to n = 20."""
    case = {"wing": {"sweep": -30.0}, "stores": [{"mass_ratio": 0.7, "position": 0.5,
                                                  "offset": 0.1, "gyration": 0.1}]}
    series = np.array([wingstore.modes(goland_dict(**case, solver={"terms": n}),
                                       count=4).frequencies_hz for n in range(4, 21, 2)])
    steps = np.diff(series, axis=0)
    assert np.all(steps <= 1e-9 * series[1:])
    assert np.all(np.abs(steps[-1]) < np.abs(steps[0]) * 0.1)


def test_store_modes_converge_when_the_basis_is_doubled():
    """Issue 10, item 7: every point of the modes studies behind the figures (concentrated
    stores at any station, with and without a tip store) has its four lowest frequencies
    within 0.1 % of the doubled basis: the kink functions at the stores (docs/theory.md
    sec. 4) make n = 7 enough (without them n = 7 and 14 differ by up to 3.6 %)."""
    from wingstore.study.config import load

    config = load([ROOT / "config" / "config.yaml"], check_points=False)
    worst = 0.0
    for study in config.studies.values():
        if study.analysis != "modes":
            continue
        for case in study.cases():
            f = wingstore.modes(case, count=4).frequencies_hz
            doubled = case.replace("solver.terms", 2 * case.solver.terms)
            worst = max(worst, float(np.max(np.abs(
                f / wingstore.modes(doubled, count=4).frequencies_hz - 1))))
    assert worst < 1e-3


def test_shear_ratio_enters_only_times_thickness_squared():
    """docs/theory.md Eq. T3.0: R = 100 at t/c = 0.2 is R = 400 at t/c = 0.1 (warping on,
    a store): the same flutter speed to roundoff."""
    stores = [{"mass_ratio": 0.5, "position": 0.5, "offset": 0.3, "gyration": 0.1}]
    speeds = [wingstore.flutter(goland_dict(wing={"shear_ratio": r, "warping": True,
                                                  "plate_thickness_ratio": t},
                                            stores=stores)).flutter_speed_m_s
              for r, t in ((100.0, 0.2), (400.0, 0.1))]
    assert speeds[0] == pytest.approx(speeds[1], rel=1e-10)


def test_cases_of_one_basis_share_its_trial_functions_and_nothing_else():
    """The trial functions depend on n, the root conditions, the store stations and the
    warping layer only (structure._Basis): cases differing in anything else (store mass
    and c.g., sweep, stiffness of the same layer, density) share one basis, read-only,
    and get the matrices a basis of their own gives, to the bit."""
    from wingstore import structure

    store = {"mass_ratio": 0.5, "position": 0.4, "offset": 0.2, "gyration": 0.1}
    base = wingstore.load_case(goland_dict(wing={"shear_ratio": 100.0}, stores=[store]))
    same = base.replace("stores[0].mass_ratio", 0.2).replace("wing.sweep", -30.0)
    same = same.replace("stores[0].offset", -0.1).replace("flow.density", 0.5)
    other = [base.replace("stores[0].position", 0.6), base.replace("wing.shear_ratio", 0.0),
             base.replace("wing.warping", True), base.replace("solver.terms", 6)]
    first, shared = structure.Galerkin(base), structure.Galerkin(same)
    assert shared.basis is first.basis
    assert all(structure.Galerkin(c).basis is not first.basis for c in other)
    with pytest.raises(ValueError, match="read-only"):
        shared.at(np.array([0.5]))["h"][0, 0] = 1.0
    # threads asking one basis for more station sets than it keeps (MAPS_KEPT) at once
    stations = [np.linspace(0.0, 1.0, 3 + i) for i in range(4 * structure.MAPS_KEPT)]
    with ThreadPoolExecutor(8) as pool:
        maps = list(pool.map(lambda eta: shared.at(eta)["theta"].copy(), stations))
    for eta, got in zip(stations, maps, strict=True):
        want = first.basis._compute_maps(eta, same.wing.semispan)["theta"]
        np.testing.assert_array_equal(got, want)
    structure._basis.cache_clear()
    alone = structure.Galerkin(same)
    assert alone.basis is not first.basis
    for name in ("stiffness", "mass", "store_weight"):
        np.testing.assert_array_equal(getattr(alone, name), getattr(shared, name))

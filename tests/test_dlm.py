"""Doublet-lattice aerodynamics (aero.unsteady: dlm; docs/theory.md section 7b).

Coarse lattices only.  Every number asserted comes from elsewhere: closed forms
(Helmbold, 2 pi, 2 pi / beta), Theodorsen's strip loads, a full-span lattice solved
without symmetry, the solver before the doublet lattice was integrated (commit e64eeec)
and the mesh convergence study (bench/dlm_convergence.py, docs/validation.md section 12).
"""

from __future__ import annotations

import copy
import json
import math
from pathlib import Path

import numpy as np
import pytest

import wingstore
from tests.conftest import goland_dict
from wingstore import dlm
from wingstore.aero import UnsteadyAero, aerodynamics
from wingstore.cli import main
from wingstore.flutter_solver import flutter_batch, vg_batch
from wingstore.structure import Galerkin
from wingstore.vibration import modes


def dlm_dict(chordwise: int = 4, spanwise: int = 12, **sections) -> dict:
    """The Goland case on the doublet lattice; keyword arguments as goland_dict's."""
    aero = {"unsteady": "dlm", "panels_chordwise": chordwise, "panels_spanwise": spanwise}
    return goland_dict(**{**sections, "aero": {**aero, **sections.get("aero", {})}})


def graded(semispan: float, first: float, growth: float, fine_at: float = 0.0) -> tuple:
    """Spanwise stations (fractions of the semispan): strips of width ``first`` (m) at
    ``fine_at`` (m), growing geometrically by ``growth`` towards both ends."""
    right, left, width = [fine_at], [fine_at], first
    while right[-1] < semispan or left[-1] > 0.0:
        right.append(min(right[-1] + width, semispan))
        left.append(max(left[-1] - width, 0.0))
        width *= growth
    return tuple((np.unique(np.concatenate([left, right])) / semispan).tolist())


def strip_loads(case: wingstore.Case, mesh: dlm.Mesh, strip: int, kappa: float,
                speed: float) -> dict[str, complex]:
    """Lift and nose-up moment about the elastic axis per unit length of the axis on
    spanwise strip ``strip`` of the lattice for uniform unit heave and unit twist (h = 1,
    theta = 1), at panelaero's k = kappa = w / V (Eq. T7b.2: heave w/V = -i k, twist
    w/V = cos L + i k x1)."""
    planform = dlm.Planform.of(case)
    grid = dlm.aerogrid(dlm.lattice(planform, mesh))
    x1_j, _ = dlm._beam_coordinates(grid["offset_j"], planform, case.wing.elastic_axis)
    x1_l, _ = dlm._beam_coordinates(grid["offset_l"], planform, case.wing.elastic_axis)
    q_jj = dlm.symmetric_qjj(planform, mesh, kappa)
    rows = slice(strip * mesh.chordwise, (strip + 1) * mesh.chordwise)
    length = (mesh.stations[strip + 1] - mesh.stations[strip]) * case.wing.semispan
    q = 0.5 * case.flow.density * speed**2
    out = {}
    for name, w in (("h", -1j * kappa * np.ones(grid["n"])),
                    ("theta", math.cos(math.radians(case.wing.sweep)) + 1j * kappa * x1_j)):
        force = q * (q_jj @ w)[rows] * grid["A"][rows] / length
        out["L" + name] = force.sum()
        out["M" + name] = -(x1_l[rows] * force).sum()
    return out


def lift_slope(case: wingstore.Case, mesh: dlm.Mesh) -> float:
    """Steady lift slope of the whole wing, per radian of a uniform angle of attack."""
    planform = dlm.Planform.of(case)
    grid = dlm.aerogrid(dlm.lattice(planform, mesh))
    q0 = dlm.symmetric_qjj(planform, mesh, 0.0)
    assert np.abs(q0.imag).max() == 0.0
    return float((q0.real @ np.ones(grid["n"])) @ grid["A"]
                 / (case.wing.semispan * case.wing.chord))


# ------------------------------------------------------------------ steady limits
def test_goland_lift_slope_below_helmbold_and_converging_from_above():
    """Rectangular Goland planform, A = 2 l / c = 6.67.  Helmbold's lifting-line-type
    estimate 2 pi A / (2 + sqrt(A^2 + 4)) = 4.675/rad; the lattice converges like 1/N
    towards about 4.36 (6.8 % below it: 4.4321 at 6 x 18, 4.3857 at 16 x 48,
    docs/validation.md section 12), so the band is 0.92-0.97 of Helmbold, and a coarser
    lattice lies above a finer one."""
    case = wingstore.goland_case()
    aspect = case.wing.aspect_ratio
    helmbold = 2 * math.pi * aspect / (2 + math.sqrt(aspect**2 + 4))
    slope = lift_slope(case, dlm.Mesh.uniform(6, 18))
    assert 0.92 * helmbold < slope < 0.97 * helmbold
    assert lift_slope(case, dlm.Mesh.uniform(4, 12)) > slope


@pytest.mark.parametrize("mach", [0.0, 0.5])
def test_long_wing_root_strip_tends_to_two_pi_over_beta(mach):
    """Steady lift slope of the root strip of a wing of semispan 50 c (8 chordwise,
    strips graded from c/8): the 2-D thin-airfoil 2 pi, and Prandtl-Glauert's
    2 pi / sqrt(1 - Ma^2) at Mach 0.5, within 1.5 %; the centre of pressure at c / 4."""
    case = wingstore.load_case(goland_dict(wing={"chord": 1.0, "semispan": 50.0}))
    mesh = dlm.Mesh(8, graded(50.0, 0.125, 1.2), mach)
    loads = strip_loads(case, mesh, 0, 0.0, 100.0)
    q = 0.5 * case.flow.density * 100.0**2
    beta = math.sqrt(1.0 - mach**2)
    assert loads["Ltheta"].real / q == pytest.approx(2 * math.pi / beta, rel=0.015)
    lever = loads["Mtheta"].real / loads["Ltheta"].real
    assert lever == pytest.approx(case.wing.elastic_axis - 0.25, abs=1e-3)


# ------------------------------------------------------------------ unsteady limits
@pytest.mark.parametrize("sweep, fine_at", [(0.0, 0.0), (30.0, 25.0)])
def test_long_wing_strip_against_theodorsen(sweep, fine_at):
    """k b = 0.5 on V_n (b = c / 2): the unswept root strip, and the mid-span strip of a
    wing swept 30 deg, of semispan 50 c (8 chordwise) against Theodorsen
    (aero.UnsteadyAero; by the independence principle uniform motion of a long swept
    wing sees V_n).  Lift within 2 %, moment about the elastic axis within 1.5 % of
    abs(L) c: 0.9 / 0.4 % and 0.7 / 0.8 % unswept (docs/theory.md section 7b; the moment
    converges like 1/N chordwise)."""
    case = wingstore.load_case(goland_dict(wing={"chord": 1.0, "semispan": 50.0,
                                                 "sweep": sweep}))
    stations = graded(50.0, 0.125, 1.2, fine_at)
    mesh = dlm.Mesh(8, stations)
    strip = int(np.searchsorted(np.asarray(stations) * 50.0, fine_at + 1e-9)) - 1
    speed, cos = 100.0, math.cos(math.radians(sweep))
    kappa = 0.5 * cos / 0.5  # w / V for k b = w b / V_n = 0.5, b = 0.5 m
    got = strip_loads(case, mesh, strip, kappa, speed)
    gal = Galerkin(case)
    c = UnsteadyAero(gal, np.eye(gal.size)).coefficients(np.array([kappa * speed]), speed)[0]
    want = {"Lh": c[0, 0], "Ltheta": c[0, 3], "Mh": c[1, 0], "Mtheta": c[1, 3]}
    for motion in ("h", "theta"):
        lift = want["L" + motion]
        assert abs(got["L" + motion] - lift) <= 0.02 * abs(lift), motion
        assert abs(got["M" + motion] - want["M" + motion]) <= 0.015 * abs(lift), motion


# ------------------------------------------------------------------ symmetry
def _field(points: np.ndarray, kappa: float) -> np.ndarray:
    """A smooth downwash w/V, symmetric in Y, unsteady."""
    y = np.abs(points[:, 1]) / 6.096
    return 1.0 + 0.3 * y**2 + 1j * kappa * (points[:, 0] - 0.7) * y


def _full_span_load(kappa: float) -> complex:
    """Total load on the right half of one full-span Goland lattice (4 x 24 boxes from
    tip to tip, left to right) solved with no symmetry at all, for _field."""
    grid = dlm.aerogrid(dlm.lattice(dlm.Planform(12.192, 1.8288, 0.0),
                                    dlm.Mesh.uniform(4, 24)) - [0.0, 6.096, 0.0])
    cp = -np.linalg.inv(dlm._aic(grid, 0.0, [kappa])[0]) @ _field(grid["offset_j"], kappa)
    return (cp * grid["A"])[grid["offset_l"][:, 1] > 0].sum()


@pytest.mark.parametrize("kb", [0.0, 0.1, 0.5])
def test_explicit_mirror_equals_full_span_lattice_panelaero_symmetry_does_not(kb):
    """Q_sym = -(A_RR + A_RL)^-1 (Eq. T7b.4) reproduces the full-span lattice to 1e-12;
    panelaero 2025.8's xz_symmetry=True agrees at k = 0 only (13 % off at k b = 0.1,
    29 % at 0.5 on this 4 x 12 half wing: docs/theory.md section 7b)."""
    planform, mesh = dlm.Planform(6.096, 1.8288, 0.0), dlm.Mesh.uniform(4, 12)
    kappa = kb / 0.9144
    want = _full_span_load(kappa)
    grid = dlm.aerogrid(dlm.lattice(planform, mesh))
    load = ((dlm.symmetric_qjj(planform, mesh, kappa) @ _field(grid["offset_j"], kappa))
            * grid["A"]).sum()
    assert abs(load - want) <= 1e-12 * abs(want)
    _, module = dlm._panelaero()
    with np.errstate(all="ignore"):
        theirs = module.calc_Qjjs(grid, [0.0], [kappa], xz_symmetry=True)[0, 0]
    error = abs(((theirs @ _field(grid["offset_j"], kappa)) * grid["A"]).sum() - want)
    assert error <= 1e-12 * abs(want) if kb == 0.0 else error > 0.1 * abs(want)


@pytest.mark.parametrize(("sweep", "mesh"), [(30.0, dlm.Mesh.uniform(3, 8, 0.5)),
                                           (-20.0, dlm.Mesh(5, (0.0, 0.1, 0.35, 0.4, 1.0), 0.3)),
                                           (10.0, dlm.Mesh.uniform(1, 4))])
def test_symmetric_aic_is_the_right_rows_of_the_whole_mirrored_lattice(sweep, mesh):
    """_symmetric_aic's translated boxes give A_RR + A_RL of the whole 2n-box lattice
    (panelaero on the right half and its mirror image together) to roundoff: swept either
    way, so the mirror image's boxes differ from the right half's; at Mach 0.5 and 0.3,
    where panelaero scales the x of receivers and senders alike; on equal strips (A_RR
    from strips translated too) and unequal ones (the lattice's own strips); and with one
    box a chord (m = 1: the lattice's own rows)."""
    planform = dlm.Planform(6.096, 1.8288, sweep)
    corners = dlm.lattice(planform, mesh)
    n = corners.shape[0]
    for kappa in (0.0, 0.4, 3.0):
        whole = dlm._aic(dlm.aerogrid(np.concatenate([corners, dlm._mirror(corners)])),
                         mesh.mach, [kappa])[0]
        want = whole[:n, :n] + whole[:n, n:]
        np.testing.assert_allclose(dlm._symmetric_aic(planform, mesh, [kappa])[0], want,
                                   rtol=0, atol=1e-13 * np.abs(want).max())


@pytest.mark.parametrize(("sweep", "mesh"), [(-30.0, dlm.Mesh.uniform(8, 24)),
                                           (25.0, dlm.Mesh(3, (0.0, 0.2, 0.3, 0.7, 1.0), 0.5))])
def test_doublet_increment_is_panelaeros_calc_ajj(sweep, mesh, monkeypatch):
    """_doublet_increment, the kernel of all a table's k at once, against panelaero's own
    DLM.calc_Ajj one k at a time: on both blocks of _symmetric_aic (receivers loaded by
    their half wing and by its mirror image, whose boxes lie outboard of, ahead of and
    across the receivers), swept either way, Mach 0 and 0.5, equal and unequal strips,
    at every k of the table (0 included, where both are 0); in chunks of k too."""
    _, module = dlm._panelaero()
    planform = dlm.Planform(6.096, 1.8288, sweep)
    kappas = np.array(dlm.K_GRID) * math.cos(math.radians(sweep)) / 0.9144
    for mirror in (False, True):
        grid = dlm._block_lattice(planform, mesh, mirror)[0]
        with np.errstate(all="ignore"):
            want = np.array([module.calc_Ajj(copy.deepcopy(grid), mesh.mach, kappa)
                             if kappa else np.zeros((grid["n"], grid["n"]))
                             for kappa in kappas])
        got = dlm._doublet_increment(grid, mesh.mach, kappas)
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-13 * np.abs(want).max())
        assert not got[0].any()
    monkeypatch.setattr(dlm, "KERNEL_CHUNK", 1)  # one k at a time
    np.testing.assert_allclose(dlm._doublet_increment(grid, mesh.mach, kappas), got, rtol=0,
                               atol=1e-15 * np.abs(got).max())  # numpy's SIMD: roundoff
    tilted = dict(grid, offset_P3=grid["offset_P3"] + [0.0, 0.0, 0.01])
    with pytest.raises(ValueError, match="planar"):
        dlm._doublet_increment(tilted, mesh.mach, kappas)


def test_panelaero_xz_symmetry_root_cause():
    """Both faults of panelaero's xz_symmetry for the DLM, each shown by fixing it:
    VLM.mirror_aerogrid_xz puts the right half's 'offset_k' (1/2 chord) into
    'offset_l', the DLM's sending points; and DLM.calc_Ajj takes the dihedral from
    arcsin(sin gamma) only, so a mirrored (upside-down) box gets gamma = 0 and the cross
    terms lack the sign the VLM takes from the normals.  Both fixed, it is the explicit
    mirror to 1e-12."""
    vlm, module = dlm._panelaero()
    planform, mesh = dlm.Planform(6.096, 1.8288, 0.0), dlm.Mesh.uniform(4, 12)
    right = dlm.aerogrid(dlm.lattice(planform, mesh))
    n, kappa = right["n"], 0.5 / 0.9144
    mirrored = vlm.mirror_aerogrid_xz(right)
    np.testing.assert_array_equal(mirrored["offset_l"][:n], right["offset_k"])
    mirrored["offset_l"][:n] = right["offset_l"]
    with np.errstate(all="ignore"):
        a_dlm = module.calc_Ajj(mirrored, 0.0, kappa)
        a_dlm[:n, n:] *= -1.0
        a_dlm[n:, :n] *= -1.0
        a = vlm.calc_Ajj(dict(mirrored, offset_j=mirrored["offset_j"].copy(),
                              offset_P1=mirrored["offset_P1"].copy(),
                              offset_P3=mirrored["offset_P3"].copy()), 0.0)[0] + a_dlm
    inverse = -np.linalg.inv(a)
    fixed = inverse[:n, :n] - inverse[n:, :n]
    np.testing.assert_allclose(fixed, dlm.symmetric_qjj(planform, mesh, kappa), rtol=0,
                               atol=1e-12 * np.abs(fixed).max())


# ------------------------------------------------------------------ table, kernel, cache
def test_spline_table_against_direct_evaluation_and_its_tail():
    """The cubic spline on K_GRID (Eq. T7b.5) reproduces direct evaluation of Q_hh to
    1e-4 of the largest entry between the grid points (1.5e-6 ... 1e-4 measured); above
    the table the tail is continuous, and at V = 0 the loads are an apparent mass,
    symmetric positive definite as strip theory's."""
    case = wingstore.load_case(dlm_dict())
    gal = Galerkin(case)
    basis = modes(case, count=4).vectors
    aero = dlm.DLMAero(gal, basis)
    coupling = dlm._Coupling(gal, basis)
    b, speed = case.wing.chord / 2, 100.0
    kbs = (0.03, 0.13, 0.35, 0.45, 0.7, 1.1, 2.75)
    for kb, direct in zip(kbs, 0.5 * case.flow.density * speed**2
                          * coupling.qhat([kb / b for kb in kbs]), strict=True):
        got = aero.matrix(np.array([kb * speed / b]), speed)[0]
        assert np.abs(got - direct).max() < 1e-4 * np.abs(direct).max(), kb
    top = dlm.K_GRID[-1] * speed / b
    below, above = aero.matrix(np.array([top * (1 - 1e-9), top * (1 + 1e-9)]), speed)
    np.testing.assert_allclose(above, below, rtol=1e-6)
    added = aero.matrix(np.array([1.0]), 0.0)[0]
    assert np.abs(added.imag).max() == 0.0
    assert np.all(np.linalg.eigvalsh(0.5 * (added.real + added.real.T)) > 0)


def test_the_pieces_are_the_spline_through_the_table():
    """Eq. T7b.5 on its pieces of k is the not-a-knot cubic spline through the table rows
    (scipy's CubicSpline on the table itself, to roundoff): as DLMAero.matrix evaluates
    it, and as the solver assembles it, the kernel's psi_j at p = i w times the matrices
    of each root's piece (DLMAero.pieces), on both sides of knots and at the table's
    end."""
    import scipy.interpolate

    case = wingstore.load_case(dlm_dict())  # unswept: k = w b / V
    aero = dlm.DLMAero(Galerkin(case), modes(case, count=4).vectors)
    m = len(dlm.K_GRID)
    spline = scipy.interpolate.CubicSpline(dlm.K_GRID, aero.terms[:m] + 1j * aero.terms[m:],
                                           axis=0)
    b, speed = case.wing.chord / 2, 100.0
    k = np.array([1e-4, 0.01 - 1e-12, 0.01, 0.037, 0.37, 0.8, 1.1, 2.6, 3.0])
    omega = k * speed / b
    want = speed**2 * spline(k)
    tol = 1e-13 * np.abs(want).max()
    np.testing.assert_allclose(aero.matrix(omega, speed), want, rtol=0, atol=tol)
    coef, piece = aero.kernel([aero])(np.zeros(k.size, int), 1j * omega, omega,
                                      np.full(k.size, speed), k)
    assert list(piece) == [0, 0, 1, 2, 9, 13, 14, 18, 18]
    assert aero.pieces.shape[1] == coef.shape[2] == len(aero.TERMS)  # the solver's lanes
    np.testing.assert_allclose(np.einsum("nj,njab->nab", coef[:, 0], aero.pieces[piece]),
                               want, rtol=0, atol=tol)


def test_kernel_derivatives_against_finite_differences():
    """The DLM kernel's d psi / dp (at fixed w), d/dw and d/dV (Eq. T8.3 on Eq. T7b.5)
    are the derivatives of its psi, inside the table (k = 0.37) and on its tail (4.2)."""
    kernel = dlm.DLMAero.kernel([])
    b_cos = 0.9144  # k = w b / (V cos L)

    def psi(p: complex, w: float, v: float) -> np.ndarray:
        return kernel(np.zeros(1, int), np.array([p]), np.array([w]), np.array([v]),
                      np.array([w * b_cos / v]))[0][0]

    for p, w, v in ((-2.0 + 60.0j, 60.0, 150.0), (-1.0 + 41.0j, 41.0, 9.0)):
        coef = psi(p, w, v)
        for row, step in ((1, (1e-6, 0.0, 0.0)), (2, (0.0, 1e-6 * w, 0.0)),
                          (3, (0.0, 0.0, 1e-6 * v))):
            h = max(step)
            up = psi(p + step[0], w + step[1], v + step[2])[0]
            down = psi(p - step[0], w - step[1], v - step[2])[0]
            np.testing.assert_allclose(coef[row], (up - down) / (2 * h), rtol=1e-6,
                                       atol=1e-7 * np.abs(coef[row]).max())


def test_influence_matrices_cached_per_planform_mesh_mach_and_k(tmp_path, monkeypatch):
    """A second point with other stores, another elastic axis, density and R computes no
    new Q_jj (a count of panelaero solves); another Mach does; WINGSTORE_DLM_CACHE
    serves a new process's memory from disk, a damaged file is computed again, and a
    folder that cannot be written only costs the time."""
    calls = []
    aic = dlm._symmetric_aic
    monkeypatch.setattr(dlm, "_symmetric_aic",
                        lambda *a: calls.extend((a[1].mach, k) for k in a[2]) or aic(*a))
    monkeypatch.setenv(dlm.CACHE_ENV, str(tmp_path))
    dlm._MEMORY.clear()
    first = dlm_dict(2, 6)
    gal = Galerkin(wingstore.load_case(first))
    aerodynamics(gal, np.eye(gal.size)[:, :2])
    assert len(calls) == len(dlm.K_GRID)
    other = dlm_dict(2, 6, wing={"elastic_axis": 0.4, "shear_ratio": 100.0},
                     flow={"density": 0.5},
                     stores=[{"mass_ratio": 0.7, "position": 0.5, "offset": 0.3}],
                     tip_store={"mass_ratio": 0.2})
    f = wingstore.flutter(other, max_speed=400.0)
    assert len(calls) == len(dlm.K_GRID)
    wingstore.divergence(other)  # the steady table's k = 0 entry
    assert len(calls) == len(dlm.K_GRID)
    assert len(list(tmp_path.glob("qsym-*.npy"))) == len(dlm.K_GRID)
    dlm._MEMORY.clear()  # as a new process: from disk, bit for bit
    again = wingstore.flutter(other, max_speed=400.0)
    assert again == f and len(calls) == len(dlm.K_GRID)
    wingstore.divergence(dlm_dict(2, 6, flow={"mach": 0.3}))
    assert calls[-1] == (0.3, 0.0)
    case = wingstore.load_case(other)  # one of its table's files (not the Mach 0.3 one)
    damaged = dlm._cache_file(dlm.Planform.of(case), dlm.Mesh.of(case), 0.0)
    damaged.write_bytes(b"not a matrix")  # computed again and replaced
    dlm._MEMORY.clear()
    wingstore.flutter(other, max_speed=400.0)
    assert len(calls) == len(dlm.K_GRID) + 2 and damaged.stat().st_size > 100
    monkeypatch.setenv(dlm.CACHE_ENV, str(damaged / "below-a-file"))  # cannot be written
    dlm._MEMORY.clear()
    assert wingstore.flutter(other, max_speed=400.0) == f


def test_a_lattice_march_stopped_past_divergence_is_the_whole_range_below_it():
    """flutter_batch's stop_past on the lattice (the meeting's solutions), whose static
    divergence is the vortex lattice's and whose dynamic one its quasi-steady limit: below
    the speed reached, the crossings of the whole range to the bit."""
    cases = [dlm_dict(2, 6, wing={"sweep": sweep}) for sweep in (-50.0, -20.0)]
    whole = flutter_batch(cases, 600.0)
    for kind in ("dynamic", "static"):
        for full, got in zip(whole, flutter_batch(cases, 600.0, kind), strict=True):
            v_d = (full.divergence_speed_m_s if kind == "dynamic"
                   else full.static_divergence_speed_m_s)
            assert v_d is not None and v_d <= got.max_speed_m_s < 600.0
            assert got.crossings == tuple(c for c in full.crossings
                                          if c.speed_m_s <= got.max_speed_m_s)


def test_lattice_keys_are_what_sets_a_points_tables():
    """The study's LATTICE_KEYS (Study.work counts the planforms of their values) are the
    keys that dlm.Planform.of and dlm.Mesh.of read: changing each changes a point's
    tables, changing any other key of the case does not."""
    from wingstore.case import set_path
    from wingstore.study.analyses import LATTICE_KEYS

    base = dlm_dict(wing={"sweep": 10.0}, stores=[{"mass_ratio": 0.3, "position": 0.5}])

    def tables(raw: dict) -> tuple:
        case = wingstore.load_case(raw)
        return dlm.Planform.of(case), dlm.Mesh.of(case)

    changed = {"wing.semispan": 5.0, "wing.chord": 1.5, "wing.sweep": -10.0,
               "aero.panels_chordwise": 3, "aero.panels_spanwise": 7, "flow.mach": 0.3}
    assert set(changed) == set(LATTICE_KEYS)
    for key, value in changed.items():
        assert tables(set_path(base, key, value)) != tables(base), key
    others = {"wing.elastic_axis": 0.4, "wing.mass_axis": 0.5, "wing.mass": 40.0,
              "wing.shear_ratio": 100.0, "flow.density": 0.5, "solver.terms": 5,
              "stores[0].position": 0.2, "stores[0].mass_ratio": 0.7,
              "aero.strip_theory": "full"}
    for key, value in others.items():
        assert tables(set_path(base, key, value)) == tables(base), key


def test_numpy_error_settings_survive_panelaero_import():
    before = np.geterr()
    dlm._panelaero()
    assert np.geterr() == before


# ------------------------------------------------------------------ the switch
def test_strip_theory_unchanged():
    """aero.unsteady: strip (with any lattice keys) gives the answers of the solver before
    the doublet lattice was integrated (commit e64eeec), to 1e-12."""
    def strip(**sections):
        return goland_dict(aero={"unsteady": "strip", "panels_chordwise": 3,
                                 "panels_spanwise": 5}, **sections)

    stores = strip(wing={"sweep": -20.0, "shear_ratio": 100.0}, stores=[
        {"mass_ratio": 0.7, "position": 0.5, "offset": 0.3, "gyration": 0.1}])
    for raw, want in ((strip(), (136.95043104331648, 11.143763907960121, 252.27795842988908,
                                 319.10918083828966, 62371.28494336161, 2.2521719028434752)),
                      (stores, (117.91371805674582, 9.447886329165616, 208.16246584366425,
                                261.34465099707495, 36940.68610150137, 2.4211035885054613))):
        f = wingstore.flutter(raw)
        got = (f.flutter_speed_m_s, f.flutter_frequency_hz, f.divergence_speed_m_s,
               f.static_divergence_speed_m_s, wingstore.divergence(raw).pressure_pa,
               float(wingstore.static_response(raw, pressure_ratio=0.5).theta_eff_ratio[-1]))
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=0)
    v = wingstore.vg(stores, [50.0, 150.0])
    np.testing.assert_allclose(v.damping[:, :2], [[-0.1286285144274645, -0.021628426058800505],
                                                  [-1.2318047180967286, 0.28660886400195656]],
                               rtol=1e-12, atol=0)


def test_vlm_divergence_is_the_dynamic_systems_and_static_response_runs():
    """With dlm both divergence speeds are the vortex lattice's: the static eigenproblem
    (static.divergence on the VLM static_aero) and p = 0 of the p-k system agree, swept
    too (the VLM's Eq. T7b.2 is the k = 0 case of the unsteady one); 298.74 m/s at
    4 x 12, rho 1.225 (bench/dlm_convergence.py).  The static response's tip
    theta_eff / theta_0 grows past 1 towards divergence."""
    for sweep, want in ((0.0, 298.74), (-20.0, None)):
        raw = dlm_dict(wing={"sweep": sweep})
        d = wingstore.divergence(raw)
        f = wingstore.flutter(raw, max_speed=400.0)
        assert d.speed_m_s == pytest.approx(f.divergence_speed_m_s, rel=1e-9)
        assert f.static_divergence_speed_m_s == pytest.approx(d.speed_m_s, rel=1e-12)
        if want:
            assert d.speed_m_s == pytest.approx(want, abs=0.005)
    r = wingstore.static_response(dlm_dict(), pressure_ratio=0.5)
    assert r.theta_eff_ratio[0] == pytest.approx(1.0) and r.theta_eff_ratio[-1] > 1.5


# ------------------------------------------------------------------ flutter
def test_goland_flutter_coarse_lattice():
    """Goland wing, 4 x 12 boxes, rho 1.02 and 1.225: the convergence benchmark's
    162.82 m/s / 11.436 Hz and 151.53 m/s / 11.441 Hz (bench/dlm_convergence.py,
    printed to 0.01 m/s and 1 mHz: the tolerances), 1st torsion.  The converged lattice is
    about 4 % higher; strip theory gives 146.7 and 137.0."""
    for rho, speed, frequency in ((1.02, 162.82, 11.436), (1.225, 151.53, 11.441)):
        f = wingstore.flutter(dlm_dict(flow={"density": rho}), max_speed=400.0)
        assert f.converged and f.flutter_mode == "1st torsion"
        assert f.flutter_speed_m_s == pytest.approx(speed, abs=0.005)
        assert f.flutter_frequency_hz == pytest.approx(frequency, abs=0.0005)


def test_mesh_convergence_is_monotone_on_coarse_lattices():
    """2 x 6, 3 x 9, 4 x 12 (the box aspect ratio of 8 x 24): the flutter speed rises
    and the lift slope falls with every refinement, as in the benchmark's finer meshes
    (docs/validation.md section 12), towards the converged 169.7 m/s (rho 1.02)."""
    speeds, slopes = [], []
    case = wingstore.goland_case()
    for n in (2, 3, 4):
        f = wingstore.flutter(dlm_dict(n, 3 * n, flow={"density": 1.02}), max_speed=400.0)
        speeds.append(f.flutter_speed_m_s)
        slopes.append(lift_slope(case, dlm.Mesh.uniform(n, 3 * n)))
    assert np.all(np.diff(speeds) > 0) and speeds[-1] < 169.7
    assert np.all(np.diff(slopes) < 0)


def test_batched_dlm_points_equal_single_ones():
    """A batch mixing both families (strip and dlm lanes are stacked apart) gives each
    point's own answer, bit for bit."""
    raws = [dlm_dict(), goland_dict(), dlm_dict(wing={"sweep": 15.0})]
    assert flutter_batch(raws, 400.0) == [
        wingstore.flutter(r, max_speed=400.0) for r in raws]


def test_crossings_beyond_the_table_are_listed_not_taken_as_flutter(monkeypatch):
    """Above the table (k > K_GRID[-1]) the loads are the extrapolated tail of Eq. T7b.5:
    a crossing there is kind "extrapolated", never the flutter point (with the table cut
    at k = 0.4, the Goland wing's 1st torsion crossing at k = 0.434 becomes one).  Found
    in the Fig. 13 DLM study at 8 x 24: a nearly neutral 289 Hz root (|g| < 1e-5) crossing
    at k = 16.7 (docs/theory.md section 7b)."""
    raw = dlm_dict()
    assert [c.kind for c in wingstore.flutter(raw).crossings] == [
        "flutter", "divergence", "flutter"]
    monkeypatch.setattr(dlm.DLMAero, "k_max", 0.4)
    f = wingstore.flutter(raw)
    assert [c.kind for c in f.crossings] == ["extrapolated", "divergence", "extrapolated"]
    assert f.flutter_speed_m_s is None


def test_vg_batch_and_the_command_line_on_the_lattice(capsys):
    """V-g of lattice cases batched equals each alone; ``wingstore flutter`` names the
    lattice and the Mach number (its JSON the aerodynamics) of a dlm case."""
    raws = [dlm_dict(), dlm_dict(wing={"shear_ratio": 100.0})]
    speeds = np.linspace(20.0, 300.0, 8)
    for raw, got in zip(raws, vg_batch(raws, speeds), strict=True):
        np.testing.assert_array_equal(got.damping, wingstore.vg(raw, speeds).damping)
    case = str(Path(__file__).parents[1] / "examples" / "goland_dlm.yaml")
    assert main(["flutter", case]) == 0
    assert ("aerodynamics       doublet lattice, 4 x 12 boxes on the half wing (96 full span), "
            "Mach 0") in capsys.readouterr().out
    assert main(["divergence", case, "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["aerodynamics"] == {
        "unsteady": "dlm", "panels_chordwise": 4, "panels_spanwise": 12, "mach": 0.0}


@pytest.mark.parametrize("sections", [{}, {"wing": {"sweep": 30.0, "shear_ratio": 100.0},
                                           "stores": [{"mass_ratio": 0.7, "position": 0.5,
                                                       "offset": 0.3, "gyration": 0.1}]}],
                         ids=["goland", "swept_store_R100"])
def test_flutter_on_the_lattice_against_an_independent_k_method_scan(sections):
    """The p-k solver on the lattice (its kernel's assembled psi_j and derivatives, Eq.
    T8.3) against the k-method scan of tests/test_flutter_brute_force.py, which shares only
    DLMAero.matrix with it: the lowest onset to 1e-6 (measured 1e-15)."""
    from tests.test_flutter_brute_force import k_method_crossings

    raw = dlm_dict(**sections)
    scan = k_method_crossings(raw, 400.0)
    f = wingstore.flutter(raw, max_speed=400.0)
    assert scan and f.flutter_speed_m_s == pytest.approx(scan[0].speed_m_s, rel=1e-6)
    assert f.flutter_frequency_hz == pytest.approx(scan[0].frequency_hz, rel=1e-6)


def test_two_static_roots_that_leave_the_real_axis_as_one_pair_are_both_followed():
    """Regression (Fig. 13's lattice study, mu_w = 0.7 at eta_w = 0.95, R = 0): past
    divergence (299.8 m/s) two roots on the real axis, 0.05 and 14.7 1/s at 300 m/s, meet
    and leave it as one conjugate pair by 312.5 m/s.  A real start cannot leave the axis,
    so the divergence root's Newton failed there; from that non-root the next step landed
    on the pair, and the two trackers on one root were taken for a lost mode: the point
    was reported not converged, as was R = 100 at eta_w = 1.0 (docs/theory.md section 8).
    Now both trackers sit on the pair, a root of T(p) (assembled here from the lattice's Q,
    not the solver's kernel), and both points are converged."""
    store = {"mass_ratio": 0.7, "offset": 0.3, "gyration": 0.1}
    raws = [dlm_dict(8, 24, stores=[{**store, "position": 0.95}]),
            dlm_dict(8, 24, wing={"shear_ratio": 100.0}, stores=[{**store, "position": 1.0}])]
    assert all(f.converged for f in flutter_batch(raws, 500.0))
    speeds = np.linspace(12.5, 500.0, 40)  # the march's own stops
    got = wingstore.vg(raws[0], speeds)
    p = got.decay_rate[23:25, :2] + 2j * np.pi * got.frequency_hz[23:25, :2]
    assert got.converged[23:25, :2].all()
    assert np.abs(p[0].imag).max() < 1e-9 and p[0].real == pytest.approx([0.052, 14.698], abs=1e-3)
    assert p[1, 0] == pytest.approx(p[1, 1], rel=1e-9) and p[1, 0].imag > 1.0
    from tests.test_flutter import _pk_sigma

    model = wingstore.flutter_solver._Model(wingstore.load_case(raws[0]))
    sigma = _pk_sigma(model, p[1, 0], speeds[24])
    assert sigma[-1] <= 1e-10 * sigma[0]

"""Mesh convergence of the Goland wing's doublet-lattice flutter speed, with timings.

For each half-wing lattice (chordwise x spanwise boxes, box aspect ratio 1.11 on the
Goland planform; ``aero.panels_chordwise``, ``aero.panels_spanwise``) one row: the
steady lift slope of the wing; the time of one symmetric influence matrix Q_sym(k)
(VLM + DLM of the half wing on itself and on its mirror image, and the n x n inverse,
k b = 0.5); the time of the modal table (len(dlm.K_GRID) reduced frequencies: the
one-off cost of a planform and lattice); the time of the table's doublet increment alone
(both blocks, its non-zero k: ``dlm._doublet_increment``) beside panelaero's
``DLM.calc_Ajj`` computing the same one k at a time (the implementation it reproduces);
the flutter speed, frequency and reduced frequency at rho = 1.02 (SHARPy's density) and
1.225 kg/m^3 (p-k, max speed 400 m/s, n = 7, every root tracked) with the time of one
flutter solution once the table is cached; and the divergence speed at 1.225 (the vortex
lattice's: static and p = 0 coincide).  Strip theory (aero.unsteady: strip) first.
Then the extrapolation V = V_inf - a h^p, h = 1/N, through the three finest rows.
docs/validation.md section 12 has the table of the last run.

A measurement, nothing asserted.  Single-threaded, as the tests (the machine is
shared):

    OPENBLAS_NUM_THREADS=1 .venv/bin/python bench/dlm_convergence.py [NxM ...]

Default lattices: 4x12 6x18 8x24 10x30 12x36 16x48 (about 3 minutes in all).
"""

from __future__ import annotations

import copy
import sys
import time
from importlib.metadata import version

import numpy as np
import scipy.optimize

import wingstore
from wingstore import dlm
from wingstore.cases import GOLAND_WING
from wingstore.structure import Galerkin
from wingstore.vibration import modes

DENSITIES = (1.02, 1.225)
MAX_SPEED = 400.0
HEADER = ("| lattice (half wing) | boxes (full span) | CL_alpha /rad | t Q_sym(k) s | "
          "t table s | t increment s | panelaero s | V_F 1.02 m/s | f_F Hz | k_F | "
          "V_F 1.225 m/s | f_F Hz | k_F | t flutter s | V_div 1.225 m/s |")


def _case(rho: float, mesh: tuple[int, int] | None) -> wingstore.Case:
    aero = ({"unsteady": "strip"} if mesh is None else
            {"unsteady": "dlm", "panels_chordwise": mesh[0], "panels_spanwise": mesh[1]})
    return wingstore.load_case({"wing": GOLAND_WING, "flow": {"density": rho}, "aero": aero})


def _flutter_cells(mesh: tuple[int, int] | None) -> tuple[list[str], list[float], float]:
    cells, speeds = [], []
    for rho in DENSITIES:
        t = time.perf_counter()
        f = wingstore.flutter(_case(rho, mesh), max_speed=MAX_SPEED)
        dt = time.perf_counter() - t
        cells += [f"{f.flutter_speed_m_s:.3f}", f"{f.flutter_frequency_hz:.4f}",
                  f"{f.reduced_frequency:.4f}"]
        speeds.append(f.flutter_speed_m_s)
    return [*cells, f"{dt:.3f}", f"{f.divergence_speed_m_s:.2f}"], speeds, dt


def _increments(planform: dlm.Planform, lattice: dlm.Mesh) -> tuple[float, float]:
    """Seconds of the doublet increment of a table's non-zero k on both blocks of
    dlm._symmetric_aic: this project's kernel of all k at once, and panelaero's
    DLM.calc_Ajj one k at a time (the implementation it reproduces)."""
    _, module = dlm._panelaero()
    kappas = np.array(dlm.K_GRID[1:]) / (planform.chord / 2)
    grids = [dlm._block_lattice(planform, lattice, mirror)[0] for mirror in (False, True)]
    t = time.perf_counter()
    for grid in grids:
        dlm._doublet_increment(grid, lattice.mach, kappas)
    ours = time.perf_counter() - t
    t = time.perf_counter()
    with np.errstate(all="ignore"):
        for grid in grids:
            for kappa in kappas:
                module.calc_Ajj(copy.deepcopy(grid), lattice.mach, kappa)
    return ours, time.perf_counter() - t


def _row(mesh: tuple[int, int] | None) -> tuple[str, list[float]]:
    if mesh is None:
        cells, speeds, _ = _flutter_cells(None)
        return "| strip theory | - | - | - | - | - | - | " + " | ".join(cells) + " |", speeds
    case = _case(DENSITIES[0], mesh)
    planform, lattice = dlm.Planform.of(case), dlm.Mesh.of(case)
    grid = dlm.aerogrid(dlm.lattice(planform, lattice))
    t = time.perf_counter()
    dlm.symmetric_qjj(planform, lattice, 0.5 / (planform.chord / 2) * (1 + 1e-9))  # off-table
    t_q = time.perf_counter() - t
    t = time.perf_counter()
    q0 = dlm.symmetric_qjj(planform, lattice, 0.0).real
    dlm.DLMAero(Galerkin(case), modes(case).vectors)
    t_table = time.perf_counter() - t
    slope = (q0 @ np.ones(grid["n"])) @ grid["A"] / (planform.semispan * planform.chord)
    ours, theirs = _increments(planform, lattice)
    cells, speeds, _ = _flutter_cells(mesh)
    head = [f"{mesh[0]}x{mesh[1]}", f"{2 * lattice.boxes}", f"{slope:.4f}", f"{t_q:.2f}",
            f"{t_table:.2f}", f"{ours:.2f}", f"{theirs:.2f}"]
    return "| " + " | ".join(head + cells) + " |", speeds


def _extrapolate(n: list[int], v: list[float]) -> tuple[float, float]:
    """V_inf and p of V = V_inf - a (1/N)^p through three (N, V)."""
    h = 1.0 / np.asarray(n, dtype=float)

    def gap(p: float) -> float:  # equal V_inf from the two pairs
        return ((v[1] - v[0]) / (h[0] ** p - h[1] ** p)
                - (v[2] - v[1]) / (h[1] ** p - h[2] ** p))

    p = scipy.optimize.brentq(gap, 0.3, 4.0)
    a = (v[2] - v[1]) / (h[1] ** p - h[2] ** p)
    return v[2] + a * h[2] ** p, p


def main(argv: list[str]) -> None:
    meshes = [tuple(int(x) for x in a.split("x")) for a in argv] or [
        (4, 12), (6, 18), (8, 24), (10, 30), (12, 36), (16, 48)]
    print(HEADER)
    print("|" + "---|" * HEADER.count(" | ") + "---|")
    print(_row(None)[0], flush=True)
    found = []
    for mesh in meshes:
        line, speeds = _row(mesh)
        found.append((mesh[0], speeds))
        print(line, flush=True)
    if len(found) >= 3:
        (n, speeds) = zip(*found[-3:], strict=True)
        for i, rho in enumerate(DENSITIES):
            try:
                v_inf, p = _extrapolate(list(n), [s[i] for s in speeds])
                print(f"rho {rho}: V_F -> {v_inf:.2f} m/s (p = {p:.2f}, lattices "
                      f"{', '.join(map(str, n))} chordwise)")
            except ValueError:
                print(f"rho {rho}: no extrapolation V_inf - a h^p through the last three")
    print(f"(panelaero {version('panelaero')}, a k table of {len(dlm.K_GRID)} points up to "
          f"k = {dlm.K_GRID[-1]:g})")


if __name__ == "__main__":
    main(sys.argv[1:])

"""Doublet-lattice aerodynamics (``aero.unsteady: dlm``): panelaero's VLM + DLM on the wing.

The lifting-surface alternative to the strip theory of :mod:`wingstore.aero`: the
steady vortex lattice plus the doublet-lattice increment of DLR's panelaero
(DLR-AE/PanelAero, BSD-3; the DLM of Albano & Rodden 1969; its increment re-expressed
here for the planar lattice and all of a table's k at once, :func:`_doublet_increment`)
on the streamwise parallelogram planform of the swept wing and its explicit mirror
image.  Flutter and
V-g use the generalized aerodynamic forces Q_hh(k) (:class:`DLMAero`), static response
and divergence the steady (k = 0) vortex-lattice limit of the same lattice
(:func:`static_aero`).  Derivation, conventions and validation: docs/theory.md
section 7b (Eqs. T7b.1-T7b.5).

The symmetric influence matrices depend only on the planform (semispan, chord, sweep),
the lattice, the Mach number and k: they are cached in memory and, with the environment
variable ``WINGSTORE_DLM_CACHE`` naming a directory, on disk (:func:`symmetric_qjj`).
"""

from __future__ import annotations

import contextlib
import copy
import hashlib
import math
import os
import threading
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from importlib.metadata import version
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import scipy.interpolate

from .case import Case
from .structure import Galerkin

if TYPE_CHECKING:
    from .compiled import Kernel

__all__ = ["CACHE_ENV", "K_GRID", "DLMAero", "Mesh", "Planform", "aerogrid", "lattice",
           "static_aero", "symmetric_qjj", "symmetric_qjjs"]

#: Reduced frequencies k = w b / (V cos L) of the modal table (the solver's k: on the
#: streamwise semichord b / cos L), cubic spline between them (theory.md Eq. T7b.5).
K_GRID = (0.0, 0.01, 0.025, 0.05, 0.075, 0.1, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5, 0.6, 0.8,
          1.0, 1.25, 1.5, 2.0, 2.5, 3.0)
#: Directory of the optional on-disk cache of Q_sym(k) (unset: memory only).
CACHE_ENV = "WINGSTORE_DLM_CACHE"
#: Q_sym(k) matrices kept in memory: four modal tables (a study ordered with the sweep
#: outermost meets its planforms one after another).  12 MB a table at 8 x 24 boxes.
CACHE_ENTRIES = 4 * len(K_GRID)
#: Kernel pairs times reduced frequencies that _doublet_increment holds at once (the
#: memory of its complex temporaries: 16 MB each).
KERNEL_CHUNK = 2**20
#: Laschka's exponential approximation of u / sqrt(1 + u^2) (coefficients a_n, exponent
#: c): Rodden, Giesing & Kalman 1971, Eq. A.4, as read in Blair 1992, p. 89, and panelaero
#: (DLM.py, laschka_approximation).
LASCHKA_A = (0.24186198, -2.7918027, 24.991079, -111.59196, 271.43549, -305.75288,
             -41.183630, 545.98537, -644.78155, 328.72755, -64.279511)
LASCHKA_C = 0.372


def _panelaero():
    """panelaero's VLM and DLM modules.  Importing DLM calls numpy.seterr(all='ignore')
    (DLM.py line 11), which is undone here."""
    old = np.geterr()
    try:
        from panelaero import DLM, VLM
    finally:
        np.seterr(**old)
    return VLM, DLM


@dataclass(frozen=True)
class Planform:
    """The half wing's planform: semispan l along the axis, chord c normal to it (m), and
    the sweep (deg).  The streamwise parallelogram of theory.md section 7b."""

    semispan: float
    chord: float
    sweep: float

    @classmethod
    def of(cls, case: Case) -> Planform:
        w = case.wing
        return cls(float(w.semispan), float(w.chord), float(w.sweep))


@dataclass(frozen=True)
class Mesh:
    """The half wing's lattice: ``chordwise`` equal boxes along every streamwise chord,
    strips between the spanwise ``stations`` (fractions of the span, 0 ... 1, equal in
    Y for a case), and the Mach number."""

    chordwise: int
    stations: tuple[float, ...]
    mach: float = 0.0

    @classmethod
    def uniform(cls, chordwise: int, spanwise: int, mach: float = 0.0) -> Mesh:
        return cls(chordwise, tuple(np.linspace(0.0, 1.0, spanwise + 1).tolist()), mach)

    @classmethod
    def of(cls, case: Case) -> Mesh:
        """The mesh of a case's keys aero.panels_chordwise, aero.panels_spanwise, flow.mach."""
        return cls.uniform(case.aero.panels_chordwise, case.aero.panels_spanwise,
                           case.flow.mach)

    @property
    def spanwise(self) -> int:
        return len(self.stations) - 1

    @property
    def boxes(self) -> int:
        """Boxes of the half wing (the full-span lattice has twice as many)."""
        return self.chordwise * self.spanwise


# ------------------------------------------------------------------ lattice
def lattice(planform: Planform, mesh: Mesh, rows: np.ndarray | None = None,
            strips: np.ndarray | None = None) -> np.ndarray:
    """Corners (n, 4, 3) of the right half wing's boxes in the frame of theory.md section
    7b (X aft, Y to starboard, Z up; the root's leading edge at X = 0).  Corners 1-2-3-4
    are front-left, rear-left, rear-right, front-right (panelaero's order, its
    doc/tutorials/helper_functions/build_aeromodel.py): every box is defined left to
    right, normal up.  Strip by strip from the root, front to rear within a strip.

    ``rows`` and ``strips``: the chordwise rows and spanwise strips (default: the wing's,
    0 ... chordwise - 1 and 0 ... spanwise - 1).  Others are the same boxes translated by
    whole box lengths, along the chord ahead of or behind the wing, and (on equal strips
    only, which continue past the mesh's stations) along the span (``_symmetric_aic``)."""
    lam = math.radians(planform.sweep)
    c_s = planform.chord / math.cos(lam)  # streamwise chord
    ns = mesh.spanwise
    rows = np.arange(mesh.chordwise) if rows is None else np.asarray(rows)
    strips = np.arange(ns) if strips is None else np.asarray(strips)
    edges = strips[:, None] + np.array([0, 1])  # (strip, left/right): station numbers
    eta = np.where((edges >= 0) & (edges <= ns),
                   np.asarray(mesh.stations)[np.clip(edges, 0, ns)], edges / ns)
    y = eta * planform.semispan * math.cos(lam)
    d = c_s * (rows[:, None] + np.array([0.0, 1.0])) / mesh.chordwise  # (row, front/rear)
    i, j = (g.ravel() for g in np.meshgrid(np.arange(rows.size), np.arange(strips.size)))
    zero = np.zeros(i.size)
    return np.stack([np.stack([y[j, e] * math.tan(lam) + d[i, f], y[j, e], zero], axis=1)
                     for e, f in ((0, 0), (0, 1), (1, 1), (1, 0))], axis=1)


def _mirror(corners: np.ndarray) -> np.ndarray:
    """Mirror images (Y -> -Y) of boxes, still defined left to right (normal up): new
    corners 1, 2, 3, 4 are the images of 4, 3, 2, 1; box i's image is box i."""
    out = corners[:, [3, 2, 1, 0], :].copy()
    out[:, :, 1] *= -1.0
    return out


def aerogrid(corners: np.ndarray) -> dict:
    """panelaero's aerogrid of boxes given by their corners (n, 4, 3), built as its
    tutorial reader builds it: 'l' x-length of the mean chord line, 'A' area, 'N' unit
    normal (l_1 x b_1), 'offset_l' / 'offset_k' / 'offset_j' the points at 1/4, 1/2 and
    3/4 of the mean chord at mid-span (load point, mid-chord, collocation point),
    'offset_P1', 'offset_P3' the ends of the 1/4-chord line."""
    c1, c2, c3, c4 = (corners[:, i, :] for i in range(4))
    l1, l2, b1 = c2 - c1, c3 - c4, c4 - c1
    lm, bm = 0.5 * (l1 + l2), 0.5 * (b1 + (c3 - c2))
    normal = np.cross(l1, b1)
    normal /= np.linalg.norm(normal, axis=1)[:, None]
    return {
        "l": lm[:, 0].copy(),
        "A": np.linalg.norm(np.cross(lm, bm), axis=1),
        "N": normal,
        "offset_l": c1 + 0.25 * lm + 0.5 * b1,
        "offset_k": c1 + 0.50 * lm + 0.5 * b1,
        "offset_j": c1 + 0.75 * lm + 0.5 * b1,
        "offset_P1": c1 + 0.25 * l1,
        "offset_P3": c4 + 0.25 * l2,
        "n": corners.shape[0],
    }


def _aic(grid: dict, mach: float, kappas: Sequence[float], steady: np.ndarray | None = None
         ) -> np.ndarray:
    """A = VLM.calc_Ajj + DLM.calc_Ajj (normalwash per delta cp) at each k = kappa = w / V
    in 1/m (panelaero's k), (len(kappas), receivers, senders); Q_jj = -A^-1 (theory.md
    Eq. T7b.4).  ``steady``: the VLM part of this grid, if computed already (it does not
    depend on k)."""
    if steady is None:
        steady = _steady_aic(grid, mach)
    return steady + _doublet_increment(grid, mach, kappas)


def _steady_aic(grid: dict, mach: float) -> np.ndarray:
    """VLM.calc_Ajj, complex: the steady vortex lattice."""
    vlm, _ = _panelaero()
    with np.errstate(all="ignore"):  # panelaero divides by zero on purpose (self terms)
        # deep copies: calc_Ajj scales x by 1/beta in the grid it is given (VLM.py l.34-36)
        return vlm.calc_Ajj(copy.deepcopy(grid), mach)[0].astype(complex)


def _doublet_increment(grid: dict, mach: float, kappas: Sequence[float]) -> np.ndarray:
    """panelaero's DLM.calc_Ajj (the oscillatory increment; parabolic approximation of the
    kernel across a box, Laschka's approximation of its integrals) at each kappa, for a
    planar grid: (len(kappas), receivers, senders), 0 at kappa = 0 as in panelaero.

    The same formulas (Rodden, Giesing & Kalman 1971, Eqs. 4-16, 27-34, A.1-A.5; theory.md
    section 7b, "The kernel"), computed once for all of a table's k: everything but the
    terms in k r_1 depends only on the geometry (the 11 exponentials exp(-n c |u_1|) of
    Laschka's sum among it), and on a planar lattice (z-bar = 0, no dihedral) the
    nonplanar part D2 is zero.  Equal to panelaero's to roundoff (tests/test_dlm.py)."""
    pr, pm, pp, ps = (grid[key] for key in ("offset_j", "offset_P1", "offset_P3", "offset_l"))
    plane = pr[0, 2]
    if (np.any(grid["N"][:, :2] != 0.0) or np.any(pp[:, 1] <= pm[:, 1])
            or any(np.any(q[:, 2] != plane) for q in (pr, pm, pp))):
        raise ValueError("_doublet_increment: the lattice must be planar, boxes left to right")
    kappas = np.asarray(kappas, dtype=float)
    out = np.zeros((kappas.size, pr.shape[0], ps.shape[0]), dtype=complex)
    e = 0.5 * np.abs(pp[:, 1] - pm[:, 1])  # the sending box's semiwidth (Eq. 4's e)
    tan_l = (pp[:, 0] - pm[:, 0]) / (2.0 * e)
    x = pr[:, None, 0] - ps[None, :, 0]
    y = pr[:, None, 1] - ps[None, :, 1]  # y-bar (boxes left to right: cos gamma = 1)
    beta2 = 1.0 - mach**2
    geometry = []
    with np.errstate(all="ignore"):  # r_1 = 0 (Eq. 4) is set apart below, as in panelaero
        for e_bar in (-e, e, 0.0):  # the box's left end, right end and middle
            xe = x - e_bar * tan_l
            r1 = np.abs(y - e_bar)  # Eq. 4
            big_r = np.sqrt(xe * xe + beta2 * r1 * r1)  # Eq. 10
            u1 = (mach * big_r - xe) / (beta2 * r1)  # Eq. 11
            w = np.abs(u1)
            decays = [np.exp(-n * LASCHKA_C * w) for n in range(1, len(LASCHKA_A) + 1)]
            steady = -1.0 - xe / big_r  # K_10, Eq. 15: subtracted (the VLM has it)
            geometry.append((xe, r1, big_r, u1, w, decays, steady))
        e2 = e * e
        f = 2.0 * e / (y * y - e2)  # Eq. 31a (planar)
        log = np.log((y - e) ** 2 / (y + e) ** 2)
        chunk = max(1, KERNEL_CHUNK // max(1, x.size))
        live = np.flatnonzero(kappas != 0.0)
        for start in range(0, live.size, chunk):
            sel = live[start : start + chunk]
            kappa = kappas[sel, None, None]
            p1m, p1p, p1s = (_planar_p1(kappa, mach, x, g) for g in geometry)
            a1 = (p1m - 2.0 * p1s + p1p) / (2.0 * e2)  # Eq. 28
            b1 = (p1p - p1m) / (2.0 * e)  # Eq. 29
            out[sel] = grid["l"] / (8.0 * np.pi) * (  # Eq. 34, with C_1 = P_1s (Eq. 30)
                (y * y * a1 + y * b1 + p1s) * f + (0.5 * b1 + y * a1) * log + 2.0 * e * a1)
    return out


def _planar_p1(kappa: np.ndarray, mach: float, x: np.ndarray, geometry: tuple
               ) -> np.ndarray:
    """P_1 (Eq. 27b, T_1 = 1 on a planar lattice) at one point of the sending boxes, at
    each kappa (K, 1, 1), from the point's geometry (_doublet_increment)."""
    xe, r1, big_r, u1, w, decays, steady = geometry
    k1 = kappa * r1  # Eq. 12
    k1sq = k1 * k1
    # Laschka: I_0 = sum a_n exp(-n c u) (n c - i k_1) / (n^2 c^2 + k_1^2) (Eq. A.4) at u =
    # |u_1| (s) and at u = 0 (t), real sums: I_0 = s_1 - i k_1 s_0
    s0 = s1 = t0 = 0.0
    for n, (a, decay) in enumerate(zip(LASCHKA_A, decays, strict=True), start=1):
        nc = n * LASCHKA_C
        term = a / (nc * nc + k1sq)
        t0 = t0 + term
        term = term * decay
        s0 = s0 + term
        s1 = s1 + nc * term
    ejku = np.exp(-1j * k1 * u1)
    ahead = u1 >= 0.0
    # I_1(u) = (1 - u / sqrt(1 + u^2) - i k_1 I_0(u)) exp(-i k_1 u) (Eq. A.1) at u = |u_1|;
    # for u_1 < 0, I_1 = 2 Re I_1(0) - Re I_1(-u_1) + i Im I_1(-u_1) (Eq. A.5)
    i1 = (1.0 - w / np.sqrt(1.0 + w * w) - k1sq * s0 - 1j * k1 * s1) * np.where(
        ahead, ejku, ejku.conj())
    i1 = np.where(ahead, i1, 2.0 * (1.0 - k1sq * t0) - i1.real + 1j * i1.imag)
    k_1 = -i1 - ejku * (mach * r1 / big_r / np.sqrt(1.0 + u1 * u1))  # K_1, Eq. 7
    k_1 = np.where(r1 == 0.0, np.where(x >= 0.0, -2.0, 0.0), k_1)  # r_1 = 0 (panelaero)
    return steady - k_1 * np.exp(-1j * kappa * xe)


def _symmetric_aic(planform: Planform, mesh: Mesh, kappas: Sequence[float]) -> np.ndarray:
    """A_RR + A_RL (len(kappas), n, n) of the full-span lattice (theory.md Eq. T7b.4): the
    right half's collocation points, loaded by the right half and by its mirror image.

    panelaero's calc_Ajj takes the receiving points ('offset_j') and their normals ('N')
    from the rows of its grid and everything else from the sending boxes, pair by pair,
    and the kernel depends only on where the receiver lies relative to the box.  The
    boxes of a strip are one box translated along the chord, so the entry of receiving
    box (row a, strip b) and sending box (row c, strip d) depends on (a - c, b, d) only;
    on equal strips A_RR's depends on (a - c, b - d) (the mirror image's boxes are
    translated along the other wing's span, so A_RL's still needs b and d).  Every
    offset is the difference of one of m receiving and one of m sending positions
    (``_offsets``), so grids of those give every entry: (m N_s)^2 kernel pairs for A_RL
    and (m m_s)^2 for A_RR against n^2 each (8 x 24 boxes: m = 4, m_s = 7, 7 times fewer
    in all).  The translated boxes lie ahead of the wing (and, for A_RR, inboard of its
    root); the entries equal the lattice's own to roundoff (tests/test_dlm.py).
    panelaero's VLM zeroes a whole row where a receiver meets a vortex line, which no
    pair of these grids does either (receivers sit mid-strip, at 3/4 of a box's chord).
    The lattice is planar, so the relative dihedral that calc_Ajj forms from the sending
    boxes alone is zero, as it is in the whole lattice."""
    a = (_block(planform, mesh, kappas, mirror=False)
         + _block(planform, mesh, kappas, mirror=True))
    return a.reshape(len(kappas), mesh.boxes, mesh.boxes)


def _offsets(count: int) -> tuple[np.ndarray, ...]:
    """Positions along one direction of the lattice (rows or strips): m receiving ones
    i - (count - 1) and m sending ones -m j (i, j = 0 ... m - 1), whose differences i + m j
    - (count - 1) are every offset of count boxes, -(count - 1) ... count - 1 (m is the
    smallest with m^2 >= 2 count - 1); and, for each pair (k, l) of the lattice's boxes
    (count, count), the i and the j whose positions differ by k - l."""
    m = math.isqrt(2 * count - 2) + 1
    offset = np.arange(count)[:, None] - np.arange(count)[None, :] + count - 1
    return np.arange(m) - (count - 1), -m * np.arange(m), offset % m, offset // m


@lru_cache(maxsize=2 * CACHE_ENTRIES // len(K_GRID))  # both blocks of each table in memory
def _block_lattice(planform: Planform, mesh: Mesh, mirror: bool
                   ) -> tuple[dict, tuple[np.ndarray, ...], tuple[np.ndarray, ...], np.ndarray]:
    """The grid of receiving points and sending boxes of A_RR (or with ``mirror`` A_RL)
    that calc_Ajj takes, the row and strip positions of :func:`_offsets` it stands for, and
    its steady vortex-lattice part, which is the same at every k of a table (read-only)."""
    ns = mesh.spanwise
    rows = _offsets(mesh.chordwise)
    equal = np.allclose(np.diff(mesh.stations), 1.0 / ns, rtol=0.0, atol=1e-12)
    if equal and not mirror:
        strips = _offsets(ns)
    else:  # the lattice's own strips, each pair as it is
        strips = (np.arange(ns), np.arange(ns),
                  *np.meshgrid(np.arange(ns), np.arange(ns), indexing="ij"))
    points = aerogrid(lattice(planform, mesh, rows[0], strips[0]))
    boxes = lattice(planform, mesh, rows[1], strips[1])
    grid = {**aerogrid(_mirror(boxes) if mirror else boxes), "offset_j": points["offset_j"],
            "N": points["N"]}
    steady = _steady_aic(grid, mesh.mach)
    steady.flags.writeable = False
    return grid, rows, strips, steady


def _block(planform: Planform, mesh: Mesh, kappas: Sequence[float], mirror: bool
           ) -> np.ndarray:
    """A_RR (or with ``mirror`` A_RL) at each kappa as (kappa, b, a, d, c): receiving
    strip and row, sending strip and row."""
    grid, rows, strips, steady = _block_lattice(planform, mesh, mirror)
    g = _aic(grid, mesh.mach, kappas, steady).reshape(
        len(kappas), strips[0].size, rows[0].size, strips[1].size, rows[1].size)
    return g[:, strips[2][:, None, :, None], rows[2][None, :, None, :],
             strips[3][:, None, :, None], rows[3][None, :, None, :]]


#: SHA-256 of this module's source: the on-disk cache holds matrices of this lattice code.
_SOURCE = hashlib.sha256(Path(__file__).read_bytes()).hexdigest()


def _cache_file(planform: Planform, mesh: Mesh, kappa: float) -> Path | None:
    folder = os.environ.get(CACHE_ENV)
    if not folder:
        return None
    text = repr((planform, mesh, float(kappa), _panelaero_version(), _SOURCE))
    return Path(folder) / f"qsym-{hashlib.sha256(text.encode()).hexdigest()[:32]}.npy"


@lru_cache(maxsize=1)
def _panelaero_version() -> str:
    return version("panelaero")  # importlib.metadata reads the installed files: 1 ms


def symmetric_qjj(planform: Planform, mesh: Mesh, kappa: float) -> np.ndarray:
    """Q_sym (n, n) of the right half wing for symmetric motion, delta cp = Q_sym w / V
    (theory.md Eq. T7b.4), at panelaero's k = kappa = w / V (1/m); read-only.

    The left half is the explicit mirror image (panelaero's own ``xz_symmetry`` is wrong
    for the DLM: theory.md section 7b), so Q_sym = -(A_RR + A_RL)^-1 of the full-span
    lattice.  Cached in memory (CACHE_ENTRIES) and, when WINGSTORE_DLM_CACHE names a
    directory, on disk, named by a hash of (planform, mesh, Mach, k, the panelaero
    version, this module's source): what the matrix depends on, and nothing else
    (stores, structure, elastic axis, density and speed do not enter).
    """
    return symmetric_qjjs(planform, mesh, [kappa])[0]


#: The memory cache of symmetric_qjjs: (planform, mesh, kappa) -> Q_sym, least recently
#: used first.
_MEMORY: OrderedDict[tuple[Planform, Mesh, float], np.ndarray] = OrderedDict()
_MEMORY_LOCK = threading.Lock()


def symmetric_qjjs(planform: Planform, mesh: Mesh, kappas: Sequence[float]
                   ) -> list[np.ndarray]:
    """:func:`symmetric_qjj` at each of ``kappas``: those in neither cache are computed
    together (the kernel of all their k at once, :func:`_doublet_increment`)."""
    kappas = [float(kappa) for kappa in kappas]
    found: dict[float, np.ndarray] = {}
    with _MEMORY_LOCK:
        for kappa in kappas:
            q = _MEMORY.get((planform, mesh, kappa))
            if q is not None:
                found[kappa] = q
    paths = {kappa: _cache_file(planform, mesh, kappa)
             for kappa in dict.fromkeys(kappas) if kappa not in found}
    for kappa, path in paths.items():
        q = _load(path, mesh.boxes) if path is not None else None
        if q is not None:
            found[kappa] = q
    missing = [kappa for kappa in paths if kappa not in found]
    if missing:
        for kappa, q in zip(missing, -np.linalg.inv(_symmetric_aic(planform, mesh, missing)),
                            strict=True):
            found[kappa] = q = q.copy()  # its own memory, not the stack's
            if paths[kappa] is not None:
                _save(paths[kappa], q)
    with _MEMORY_LOCK:
        for kappa in kappas:
            q = found[kappa]
            q.flags.writeable = False
            _MEMORY[(planform, mesh, kappa)] = q
            _MEMORY.move_to_end((planform, mesh, kappa))
        while len(_MEMORY) > CACHE_ENTRIES:
            _MEMORY.popitem(last=False)
    return [found[kappa] for kappa in kappas]


def _load(path: Path, n: int) -> np.ndarray | None:
    """A cached Q_sym, or None: absent, unreadable or not (n, n) complex (it is then
    computed again and the file replaced)."""
    try:
        q = np.load(path)
    except (OSError, ValueError, EOFError):
        return None
    return q if q.shape == (n, n) and q.dtype == complex else None


def _save(path: Path, q: np.ndarray) -> None:
    """Write a temporary name, then rename (jobs may share the folder).  The cache only
    saves time: a folder that cannot be written is skipped."""
    tmp = path.with_name(f".{path.stem}.{os.getpid()}.tmp.npy")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        np.save(tmp, q)
        os.replace(tmp, path)
    except OSError:
        with contextlib.suppress(OSError):
            tmp.unlink()


# ------------------------------------------------------------------ coupling
def _beam_coordinates(points: np.ndarray, planform: Planform,
                      elastic_axis: float) -> tuple[np.ndarray, np.ndarray]:
    """(x1, x2) of points of the right half wing (theory.md Eq. T7b.1): x1 aft of the
    elastic axis, normal to it; x2 along it from the root."""
    lam = math.radians(planform.sweep)
    x = points[:, 0] - elastic_axis * planform.chord / math.cos(lam)  # X from the axis root
    y = points[:, 1]
    return x * math.cos(lam) - y * math.sin(lam), x * math.sin(lam) + y * math.cos(lam)


def panel_maps(gal: Galerkin, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows (len(points), gal.size) mapping the unknowns onto u3 and -du3/dX at points
    (theory.md Eq. T7b.2): u3 = h - x1 theta, -du3/dX = cos L theta - sin L (h' - x1
    theta').  Beyond the tip (the tip triangle of a swept wing) the wing moves rigidly
    with its tip section; ahead of the root (the root triangle) it is clamped."""
    planform = Planform.of(gal.case)
    lam = math.radians(planform.sweep)
    x1, x2 = _beam_coordinates(points, planform, gal.case.wing.elastic_axis)
    eta = x2 / planform.semispan
    f = gal.at(np.clip(eta, 0.0, 1.0))
    tip, root = (eta > 1.0)[:, None], (eta < 0.0)[:, None]
    h = f["h"] + np.where(tip, (x2 - planform.semispan)[:, None] * f["dh"], 0.0)
    dtheta = np.where(tip, 0.0, f["dtheta"])
    h, dh, theta, dtheta = (np.where(root, 0.0, a) for a in (h, f["dh"], f["theta"], dtheta))
    u3 = h - x1[:, None] * theta
    slope = math.cos(lam) * theta - math.sin(lam) * (dh - x1[:, None] * dtheta)
    return u3, slope


class _Coupling:
    """The projection of Eq. T7b.3: D1 Phi, D2 Phi at the collocation points and
    Phi_l^T diag(A) at the load points, for the columns of ``basis``."""

    def __init__(self, gal: Galerkin, basis: np.ndarray):
        self.planform = Planform.of(gal.case)
        self.mesh = Mesh.of(gal.case)
        grid = aerogrid(lattice(self.planform, self.mesh))
        u3_j, slope_j = panel_maps(gal, grid["offset_j"])
        u3_l, _ = panel_maps(gal, grid["offset_l"])
        self.d1 = slope_j @ basis  # (n, r)
        self.d2 = -u3_j @ basis
        self.left = (u3_l @ basis).T * grid["A"]  # (r, n)

    def qhat(self, kappas: Sequence[float]) -> np.ndarray:
        """Q_hh (len(kappas), r, r) per unit q at panelaero's k = kappa (1/m), Eq. T7b.3."""
        return np.array([self.left @ q @ (self.d1 + 1j * kappa * self.d2) for kappa, q in
                         zip(kappas, symmetric_qjjs(self.planform, self.mesh, kappas),
                             strict=True)])


def static_aero(gal: Galerkin) -> tuple[np.ndarray, np.ndarray]:
    """The steady vortex-lattice counterpart of :func:`wingstore.aero.static_aero`, per
    unit q_n = q cos^2 L: ``delta W = q_n delta s^T (A s + b theta_0)`` with theta_0 a
    rigid twist about the elastic axis, whose downwash is theta_0 cos L (theory.md
    section 7b, "Steady limit")."""
    coupling = _Coupling(gal, np.eye(gal.size))
    cos = math.cos(math.radians(coupling.planform.sweep))
    q0 = symmetric_qjj(coupling.planform, coupling.mesh, 0.0).real
    left = coupling.left @ q0 / cos**2
    return left @ coupling.d1, left @ np.full(coupling.d1.shape[0], cos)


# ------------------------------------------------------------------ the modal table
_KNOTS = np.array(K_GRID)
_KMAX, _KLAST = K_GRID[-1], K_GRID[-2]


def _piece_weights() -> tuple[np.ndarray, np.ndarray]:
    """Weights (M, 4, M) of the table rows in the coefficients of t^d (t = k - k_i, d = 0
    ... 3) of Re Q / V^2 and Im Q / V^2 on each piece i (theory.md Eq. T7b.6): the
    not-a-knot cubic spline on K_GRID on pieces 0 ... M-2 (its cardinal functions' own
    coefficients: the spline is linear in its data), and on piece M-1, above K_GRID[-1],
    the tail: Re Q grows like the apparent mass, (k^2 - k_M^2) = t^2 + 2 k_M t times the
    last two rows' quadratic slope, and Im Q linearly, Im Q(k_M) k / k_M, so that the
    loads tend to w^2 times the apparent mass as V -> 0."""
    m = len(K_GRID)
    cardinal = scipy.interpolate.CubicSpline(_KNOTS, np.eye(m), axis=0)
    spline = cardinal.c[::-1].transpose(1, 0, 2)  # (M - 1, 4, M), ascending powers of t
    gap = _KMAX**2 - _KLAST**2
    re, im = np.zeros((4, m)), np.zeros((4, m))
    re[0, -1] = im[0, -1] = 1.0
    re[1, -1], re[1, -2] = 2.0 * _KMAX / gap, -2.0 * _KMAX / gap
    re[2, -1], re[2, -2] = 1.0 / gap, -1.0 / gap
    im[1, -1] = 1.0 / _KMAX
    return np.concatenate([spline, re[None]]), np.concatenate([spline, im[None]])


_RE_WEIGHTS, _IM_WEIGHTS = _piece_weights()


def _piece(k: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The piece of Eq. T7b.6 that each k lies on (spline interval i, or M - 1 above the
    table) and t = k - k_i, its distance from the piece's start."""
    k = np.asarray(k, dtype=float)
    piece = np.clip(np.searchsorted(_KNOTS, k, side="right") - 1, 0, len(K_GRID) - 2)
    piece = np.where(k > _KMAX, len(K_GRID) - 1, piece)
    return piece, k - _KNOTS[piece]


def _powers(t: np.ndarray) -> np.ndarray:
    """t^d (len(t), 4), d = 0 ... 3: a piece's scalar functions of k."""
    return t[:, None] ** np.arange(4)


class DLMAero:
    """Doublet-lattice generalized aerodynamic forces of a case in a reduced basis: the
    aerodynamics the flutter solver asks for (the interface of
    :class:`wingstore.aero.UnsteadyAero`).

    ``Q(w, V) = V^2 sum_m [R_m(k) A_m + i I_m(k) B_m]`` (theory.md Eq. T7b.5) with
    ``k = w b / (V cos L)``, ``A_m``, ``B_m`` = rho/2 times the real and imaginary parts of
    Q_hh (Eq. T7b.3) at the reduced frequencies of K_GRID, and the spline weights R_m,
    I_m: on each piece of k (:func:`_piece`) a cubic in t = k - k_i, so Q / V^2 is 8 real
    matrices of the piece (Eq. T7b.6; :attr:`pieces`: t^d times the real parts, i t^d
    times the imaginary ones) times scalar functions of k, and the solver's assembled
    Newton iteration (docs/theory.md section 8) runs on it unchanged (:meth:`kernel`).
    """

    family = "dlm"
    #: The scalar functions of a piece's matrices (:attr:`pieces`, Eq. T7b.6), t = k - k_i.
    TERMS = tuple(f"V^2 t^{d}" for d in range(4)) + tuple(f"i V^2 t^{d}" for d in range(4))
    #: Reduced frequencies up to which the loads are the lattice's (the table); above, the
    #: tail of Eq. T7b.5, whose crossings the solver reports as "extrapolated".
    k_max = K_GRID[-1]

    def __init__(self, gal: Galerkin, basis: np.ndarray):
        case = gal.case
        self.mesh = Mesh.of(case)
        self.semichord = case.wing.chord / 2.0
        self.cos = math.cos(math.radians(case.wing.sweep))
        coupling = _Coupling(gal, basis)
        kappa = np.asarray(K_GRID) * self.cos / self.semichord  # panelaero's k = w / V
        table = coupling.qhat(kappa)  # (M, r, r)
        self.terms = 0.5 * case.flow.density * np.concatenate([table.real, table.imag])
        self._scale = (self.semichord / self.cos) ** 2  # k^2 = w^2 scale / V^2

    @property
    def pieces(self) -> np.ndarray:
        """(M, 8, r, r): piece i's matrices of t^d in Re Q / V^2, then in Im Q / V^2, d = 0
        ... 3, from the table (``terms``: A_m, then B_m), computed when asked: a case keeps
        the table, a quarter of their size."""
        m = len(K_GRID)
        return np.concatenate([np.einsum("idm,mab->idab", _RE_WEIGHTS, self.terms[:m]),
                               np.einsum("idm,mab->idab", _IM_WEIGHTS, self.terms[m:])],
                              axis=1)

    def apparent_mass(self) -> np.ndarray:
        """M_a (r, r), real, of Q = w^2 M_a at V = 0 (:meth:`matrix`)."""
        return self.matrix(np.array([1.0]), 0.0)[0].real

    def quasi_steady(self) -> np.ndarray:
        """Q_1 (r, r), real, of Re Q(w -> 0, V) = V^2 Q_1 (:meth:`matrix`)."""
        return self.matrix(np.array([0.0]), 1.0)[0].real

    def matrix(self, omega: np.ndarray, speed: float) -> np.ndarray:
        """Generalised aerodynamic force matrices Q (len(omega), r, r): forces = Q x.
        At V = 0 only the apparent mass remains (the limit of Eq. T7b.5)."""
        omega = np.atleast_1d(np.asarray(omega, dtype=float))
        m = len(K_GRID)
        if speed <= 0.0:  # the tail's t^2 term of Re Q / V^2, times V^2 t^2 -> w^2 scale
            mass = np.einsum("m,mab->ab", _RE_WEIGHTS[-1, 2], self.terms[:m])
            return (omega**2 * self._scale)[:, None, None] * mass + 0j
        piece, t = _piece(omega * self.semichord / (speed * self.cos))
        powers = _powers(t)
        weights = np.concatenate([np.einsum("nd,ndm->nm", powers, _RE_WEIGHTS[piece]),
                                  1j * np.einsum("nd,ndm->nm", powers, _IM_WEIGHTS[piece])],
                                 axis=1)  # (len(omega), 2 M): the table rows' weights
        return speed**2 * np.einsum("nj,jab->nab", weights, self.terms)

    @staticmethod
    def kernel(aeros: list[DLMAero]) -> Kernel:
        """psi_j of Eq. T8.3 for the 8 matrices of a piece of Eq. T7b.6 and their
        derivatives in p (at fixed w), w and V, and each root's piece (:func:`_piece`),
        compiled (``_pk.c``).  With q = p / w, dk/dw = k / w and dk/dV = -k / V, for the
        piece's functions R = I = t^d of k: real rows psi = V^2 R, (0, V^2 R' k / w,
        V (2 R - k R')); imaginary rows psi = q V^2 I, (V^2 I / w, q V^2 (k I' - I) / w,
        q V (2 I - k I'))."""
        from .compiled import kernel

        return kernel("dlm", np.zeros(len(aeros)), _KNOTS)

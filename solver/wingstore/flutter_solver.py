"""Flutter: p-k solution with true damping along the speed axis (paper Eqs. 21-24).

The Galerkin system is reduced, exactly, to its natural modes (all the
modes the basis resolves; the massless shear fields are condensed out by
this step) and the aeroelastic roots p = sigma + i w are followed in speed
by Hassig's p-k method, each root tracked by eigenvector correlation.
Every zero crossing of sigma is refined to |g| < 1e-8 (docs/theory.md,
section 8).  The aerodynamic matrix is assembled once per case (strip
theory, Eq. T8.2, or the doublet lattice, Eq. T7b.5: ``aero.unsteady``); the
march and its Newton iteration are compiled (``_pk.c``, :mod:`wingstore.compiled`),
many cases in one call (``flutter_batch``, ``vg_batch``).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Literal, get_args

import numpy as np

from . import compiled
from .aero import UnsteadyAero, aerodynamics
from .case import DEFAULT_MAX_SPEED, Case, CaseError, load_case
from .static import divergence
from .structure import Galerkin
from .vibration import character, eigh, label_modes, natural_modes

__all__ = ["DEFAULT_MAX_SPEED", "VG", "Crossing", "DivergenceKind", "Flutter", "flutter",
           "flutter_batch", "vg", "vg_batch"]

#: The two divergence speeds: the dynamic system's (p = 0 of the flutter equations, lift
#: slope 2 pi) and the static one of Eq. (18) with the case's lift slope.
DivergenceKind = Literal["dynamic", "static"]

#: Smallest reduced frequency at which the aerodynamic matrices are evaluated: below it
#: a root is static (divergence), and Im Q / w would grow like log k.
K_MIN = 1e-4
#: Speed intervals of the march before adaptive refinement.
BASE_STEPS = 40
#: The march's first step, as a fraction of its last speed: small, because at V = 0 every
#: damping is exactly 0 (no sign to compare) and the hump check needs three points, so a
#: crossing inside a long first step would go unseen.
FIRST_STEP = 1.0 / (4 * BASE_STEPS)
#: Speed points after which the march stops refining steps (a bound on the work).
MAX_MARCH_POINTS = 3000
#: Cases solved together at most (flutter_batch, vg_batch): the compiled march gains nothing
#: from more (it marches one case after the other), while the stack's matrices grow with
#: the number times the aerodynamic terms J: MAX_LANES for strip theory's 5 terms,
#: proportionally fewer for more (the doublet lattice's 8 a piece of k: 80).
MAX_LANES = 128
#: Damping |g| to which a crossing is refined.
CROSSING_TOLERANCE = 1e-8
#: Damping ratio -Re p / |p| above which a root is followed without step control.
TIGHT_DAMPING_RATIO = 0.5
#: Reduced frequency below which a root does not steer the step (quasi-static: near
#: divergence, where the p-k damping terms Im Q / w and g_s K / w lose their meaning).
K_QUASI_STATIC = 0.01
#: Relative frequency below which a root is static (a divergence, not flutter).
STATIC_ROOT = 1e-3
#: |Im p| / |p| below which a root lies on the real axis: the complex solve leaves a real
#: root an imaginary part of roundoff (about 1e-16 relative), which differs between
#: machines' BLAS kernels, so it is set to 0.
ON_AXIS = 1e-12
#: A Newton correction below sqrt(QUADRATIC tol) also ends the iteration: the next one would
#: be about K |p| QUADRATIC tol with K |p| (second derivative over first) below 20 for 99 % of
#: the roots of the Goland studies (docs/theory.md, section 8) ...
QUADRATIC = 1e-4
#: ... and so does a correction whose successor, estimated by quadratic convergence from
#: the last two (rel^2 / rel_before), is below NEXT tol.
NEXT = 1e-2


@dataclass(frozen=True)
class Crossing:
    """A zero crossing of a root's damping in speed.

    ``mode`` is the natural mode the root started from at V = 0; ``bending_share`` the
    share of bending in the root's strain energy at the crossing and ``character`` its
    name by that share ("bending" at 0.5 or more, else "torsion"), as natural modes are
    named (vibration.label_modes).  ``direction`` is "onset" (stable below, unstable
    above) or "recovery"; ``kind`` is "flutter", "divergence" (the root is static) or
    "extrapolated": a crossing at a reduced frequency above the aerodynamic model's range
    (the doublet lattice's table, k > 3: its loads there are the apparent-mass tail of
    docs/theory.md Eq. T7b.5, there to start the march), listed but never the flutter
    point.
    """

    speed_m_s: float
    frequency_hz: float
    reduced_frequency: float
    mode: str
    direction: str
    kind: str
    bending_share: float
    character: str


@dataclass(frozen=True)
class Flutter:
    """Flutter and divergence of a case below ``max_speed_m_s`` (``None``: none found)."""

    flutter_speed_m_s: float | None
    flutter_frequency_hz: float | None
    reduced_frequency: float | None
    flutter_mode: str | None  # the natural mode the flutter root started from
    flutter_character: str | None  # "bending" or "torsion" by its strain energy at V_F
    flutter_bending_share: float | None
    crossings: tuple[Crossing, ...]
    divergence_speed_m_s: float | None  # the dynamic system's (p = 0), below max_speed
    static_divergence_speed_m_s: float | None  # Eq. 18 with the case's lift slope, any speed
    max_speed_m_s: float
    # False: some speed step was accepted without meeting the step control (a root that
    # steers it did not converge, lost its identity or hid a crossing at the smallest step);
    # roots outside the step control (heavily damped, quasi-static) do not count.
    converged: bool = True


@dataclass(frozen=True)
class VG:
    """Frequency and damping of every root against speed (the data of a V-g / V-f plot).

    ``damping`` is g = 2 sigma / |p| (2 sigma / w for light damping, -2 or 2 for a static root);
    ``decay_rate`` is sigma, 1/s, positive when unstable.
    """

    speeds_m_s: np.ndarray
    frequency_hz: np.ndarray  # (speed, mode)
    damping: np.ndarray
    decay_rate: np.ndarray
    labels: tuple[str, ...]
    converged: np.ndarray  # (speed, mode) bool


class _Model:
    """The aeroelastic system of one case in modal coordinates (docs/theory.md, section 8).

    Modal mass I, modal stiffness W^2 = diag(omega0^2), and the aerodynamic matrix assembled
    once as real modal matrices times scalar functions of (w, V) (strip theory: Eq. T8.2;
    the doublet lattice: Eq. T7b.5).
    """

    def __init__(self, case: Case):
        self.case = case
        gal = Galerkin(case)
        self.omega0, vectors, share = natural_modes(gal)
        self.labels = label_modes(share)
        # bending strain energy in modal coordinates (the modal stiffness is omega0^2)
        self.bending = vectors.T @ gal.bending_stiffness @ vectors
        self.w2 = self.omega0**2
        self.aero = aerodynamics(gal, vectors)
        self.r = self.omega0.size
        self.stiff = np.diag(self.w2)  # modal stiffness; modal mass is the identity
        self.g_s = case.aero.structural_damping
        self.b = case.wing.chord / 2.0
        self.cos = math.cos(math.radians(case.wing.sweep))
        # Roots as V -> 0+: the in-vacuo modes loaded by the apparent mass of the air, which
        # does not vanish with V (docs/theory.md, section 8); the march starts from them.
        w2, vec = eigh(self.stiff, np.eye(self.r) + self.aero.apparent_mass())
        # each start root's natural mode: its dominant one, which is the best one-to-one
        # match (largest sum of |vec|^2) unless two share one; then scipy's assignment,
        # imported only then (scipy.optimize costs a process 0.2 s)
        weight = np.abs(vec) ** 2
        mode = np.argmax(weight, axis=0)
        if np.unique(mode).size < self.r:
            from scipy.optimize import linear_sum_assignment

            rows, cols = linear_sum_assignment(-weight)
            mode = rows[np.argsort(cols)]
        order = np.argsort(mode)  # start root matching natural mode j
        self.start_p = 1j * np.sqrt(w2[order])
        self.start_vec = (vec[:, order] / np.linalg.norm(vec[:, order], axis=0)).T

    @cached_property
    def quasi_steady(self) -> tuple[float | None, np.ndarray | None]:
        """The lowest speed at which K - Re Q(w -> 0, V) is singular (divergence of the
        dynamic system) and its null vector, the static mode (modal): Q(0, V) = V^2 Q1, so
        K y = V^2 Q1 y; with K = W^2 diagonal, (mu, z) = (1 / V^2, W y) are the eigenpairs
        of W^-1 Q1 W^-1.  (None, None) if no real mu > 0."""
        w = self.omega0
        mu, z = np.linalg.eig(self.aero.quasi_steady() / np.outer(w, w))
        scale = np.abs(mu).max()
        real = np.flatnonzero((np.abs(mu.imag) <= 1e-9 * scale) & (mu.real > 1e-10 * scale))
        if not real.size:
            return None, None
        top = real[np.argmax(mu.real[real])]
        return float(1.0 / math.sqrt(mu.real[top])), z[:, top].real / w

    def bending_share(self, x: np.ndarray) -> float:
        """Share of bending in the strain energy of modal vector ``x`` (complex)."""
        total = np.vdot(x, self.w2 * x).real
        return min(max(float(np.vdot(x, self.bending @ x).real / total), 0.0), 1.0)


def _stack_args(kernel: compiled.Kernel, pieces: np.ndarray, w2: np.ndarray, g_s: np.ndarray,
                b: np.ndarray, cos: np.ndarray, omega0: np.ndarray) -> tuple:
    """Models as _pk.c reads them (``stack_parse``): their family's kernel, the matrices
    A_j of each piece of k (P, S, J, r, r; piece i of model l at l S + i; passed as
    their padded columns, compiled.columns), modal
    stiffness w2 and natural frequencies omega0 (P, r), structural damping g_s, semichord
    b and cos of the sweep (P,), then the solver's constants in the order of _pk.c's
    enum."""
    models, s, j, r, _ = pieces.shape
    f8 = np.float64
    return (r, s, kernel.code, kernel.flags, kernel.params,
            compiled.columns(pieces.reshape(models * s, j, r, r)),
            *(np.ascontiguousarray(a, dtype=f8) for a in (w2, g_s, b, cos, omega0)),
            np.array([K_MIN, QUADRATIC, NEXT, ON_AXIS, STATIC_ROOT, TIGHT_DAMPING_RATIO,
                      K_QUASI_STATIC, FIRST_STEP, MAX_MARCH_POINTS], dtype=f8))


class _Stack:
    """The p-k roots of many models of one basis size r and one aerodynamic family,
    solved together.

    Every array is stacked over lanes (an independent root search of one model: a speed
    march of one case, or the refinement of one crossing) and the roots of each lane, as
    the compiled solver reads them (``args``; docs/theory.md, section 8).  The
    aerodynamics of a lane is, on each of S pieces of k (``aero.pieces``; strip theory
    one, the doublet lattice's spline 20), J real matrices A_j times scalar functions; the
    family's ``kernel`` gives those scalars psi_j, their derivatives (Eq. T8.3) and each
    root's piece.
    """

    def __init__(self, models: list[_Model]):
        self.models = models
        self.r = models[0].r
        self.args = _stack_args(models[0].aero.kernel([m.aero for m in models]),
                                np.stack([m.aero.pieces for m in models]),
                                np.stack([m.w2 for m in models]),
                                np.array([m.g_s for m in models]),
                                np.array([m.b for m in models]),
                                np.array([m.cos for m in models]),
                                np.stack([m.omega0 for m in models]))

    def solve(self, lanes: np.ndarray, speed: np.ndarray, p: np.ndarray, x: np.ndarray,
              tol: float = 1e-10, iterations: int = 30) -> tuple[np.ndarray, ...]:
        """p-k roots near the guesses ``p`` (L, n) with vectors ``x`` (L, n, r) of models
        ``lanes`` (L,) at speeds ``speed`` (L,).

        Newton's method on T(p, w) x = 0, x_0^H x = 1 (x_0: the guess) with the p-k
        condition w = Im p built in (Eq. T8.1).  The dependence on w through Im p is not
        holomorphic; it enters as one real column, so each step is one complex bordered
        solve with three right-hand sides (the step, that column, and d/dV, which gives
        the roots' tangent in speed for the march's predictor).  All derivatives are
        analytic (the family's kernel: dC/dk of Eq. T8.2, or the spline's dQ/dk of Eq.
        T7b.5).  A root has converged when its last
        correction is below ``tol`` relative, or below sqrt(QUADRATIC * tol), after which
        Newton's quadratic convergence leaves an error far below ``tol`` (docs/theory.md,
        section 8).  Compiled: ``_pk.c``, ``solve_root``.  Returns the roots (L, n), unit
        vectors (L, n, r), whether each converged (L, n), and dp/dV, dx/dV.
        """
        L, n = p.shape
        r = self.r
        p = np.array(p, dtype=complex).reshape(L * n)
        x = np.array(x, dtype=complex).reshape(L * n, r)
        dp = np.zeros_like(p)
        dx = np.zeros_like(x)
        done = np.zeros(L * n, dtype=np.uint8)
        compiled.solve(self.args, np.repeat(np.asarray(lanes, dtype=np.int64), n),
                       np.repeat(np.asarray(speed, dtype=float), n), p, x, dp, dx, done, tol,
                       iterations)
        return (p.reshape(L, n), x.reshape(L, n, r), done.astype(bool).reshape(L, n),
                dp.reshape(L, n), dx.reshape(L, n, r))


def damping(p: np.ndarray) -> np.ndarray:
    """g = 2 Re(p) / |p|: 2 sigma / w for light damping, bounded (+-2 for a static root)."""
    return 2.0 * p.real / np.abs(p)


def _damping_slope(p: np.ndarray, dp: np.ndarray) -> np.ndarray:
    """dg/dV of g = 2 Re p / |p| from dp/dV."""
    mag = np.abs(p)
    return 2.0 * (dp.real * mag - p.real * (p.conj() * dp).real / mag) / (mag * mag)


@dataclass
class _Bracket:
    """A sign change of root ``root``'s damping between two march points of lane ``lane``."""

    lane: int
    root: int
    onset: bool
    lo: float
    hi: float
    ends: tuple[tuple[complex, np.ndarray, complex, np.ndarray], ...]  # (p, x, dp/dV, dx/dV)


@dataclass
class _Lanes:
    """The result of marching lanes: crossing brackets, the speed each reached, the march
    points that vg reports, the root nearest p = 0 at the point nearest each lane's
    divergence speed."""

    controlled: np.ndarray
    brackets: list[_Bracket]
    reached: np.ndarray | None = None
    stop_p: np.ndarray | None = None
    stop_ok: np.ndarray | None = None
    near_divergence: np.ndarray | None = None


def _march(stack: _Stack, stops: np.ndarray, record_stops: bool = False,
           divergence_speeds: np.ndarray | None = None, until: np.ndarray | None = None
           ) -> _Lanes:
    """Follow every root of every model of ``stack`` from the natural modes through its
    speeds ``stops`` (models, stops; ascending); a model with a speed ``until`` ends at its
    first march point at or past it (compiled: ``_pk.c``, ``march_lane``).

    Each step predicts the roots from the last two march points (cubic Hermite in speed,
    with the tangents of :meth:`_Stack.solve`) and corrects them with Newton.  A model's
    step is halved whenever a root that steers it (oscillatory, k > K_QUASI_STATIC, damped
    less than TIGHT_DAMPING_RATIO) fails to converge, its eigenvector changes much (MAC <
    0.9 against the last speed) or it jumps onto the real axis, two roots land on each
    other, or a parabola through the last dampings hides a sign change inside the step (a
    hump mode), so no crossing is stepped over; at the smallest step (1e-6 of the top
    speed) or after MAX_MARCH_POINTS a step is accepted and the model is no longer
    ``controlled``.  Near the real axis a p-k root can cross it in a step where Newton
    cannot follow: from a real start Newton stays real, so a static root that has met
    another and left the axis with it as one conjugate pair is not found; and a heavily
    damped pair can vanish just before it reaches the axis, where its two real roots
    appear (the p-k equation is not analytic in p; docs/theory.md section 8).  So a root
    that failed and did not steer the step starts once more on the other side of the
    axis.  Two trackers on one conjugate pair that left the real axis together are
    twins, not a lost mode.  Every sign change of an oscillatory root's damping between
    march points is a bracket.
    """
    models = stack.models
    L, r = len(models), stack.r
    stops = np.ascontiguousarray(stops, dtype=float)
    out = _Lanes(np.zeros(L, dtype=np.uint8), [], np.zeros(L))
    if record_stops:
        out.stop_p = np.zeros((L, stops.shape[1], r), dtype=complex)
        out.stop_ok = np.zeros((L, stops.shape[1], r), dtype=np.uint8)
    if divergence_speeds is not None:
        out.near_divergence = np.zeros((L, r), dtype=complex)
    table, _, _ = compiled.march(
        stack.args, np.stack([m.start_p for m in models]).astype(complex),
        np.stack([m.start_vec for m in models]).astype(complex), stops,
        np.full(L, np.inf) if until is None else np.asarray(until, dtype=float),
        np.full(L, np.inf) if divergence_speeds is None
        else np.asarray(divergence_speeds, dtype=float),
        out.near_divergence, out.stop_p, out.stop_ok, out.controlled, out.reached)
    out.controlled = out.controlled.astype(bool)
    if record_stops:
        out.stop_ok = out.stop_ok.astype(bool)
    rows = np.frombuffer(table, dtype=float).reshape(-1, 5 + 4 * (2 + 2 * r))
    for row in rows:
        ends = row[5:].view(complex).reshape(2, 2 * r + 2)
        out.brackets.append(_Bracket(
            int(row[0]), int(row[1]), bool(row[2]), float(row[3]), float(row[4]),
            tuple((end[0], end[1 : r + 1].copy(), end[r + 1], end[r + 2 :].copy())
                  for end in ends)))
    return out


def _refine(stack: _Stack, brackets: list[_Bracket]
            ) -> list[tuple[float, complex, np.ndarray] | None]:
    """Speed between the ends of each bracket at which its root has zero damping, to
    |g| < CROSSING_TOLERANCE, with the root and its vector there (None: the sign change
    does not survive re-solving, or g jumps across zero without passing it).

    All brackets are refined together: each is re-solved at its two ends (tolerance
    1e-14), then narrowed by Newton steps in speed on g(V), with the slope dg/dV from the
    solver's tangent, safeguarded by bisection inside the bracket (rtsafe); each trial
    speed starts from the nearer end of the current bracket, predicted along its tangent.
    """
    count = len(brackets)
    if not count:
        return []
    lanes = np.array([br.lane for br in brackets])
    hi = np.array([br.hi for br in brackets])
    march_lo = np.array([br.lo for br in brackets])
    lo = np.where(march_lo > 0, march_lo, 1e-9 * hi)  # g(0) = 0: bracket from just above 0

    def solve(sel: np.ndarray, v: np.ndarray, start: tuple[np.ndarray, ...], at: np.ndarray
              ) -> list[np.ndarray]:
        p0, x0, d0, dx0 = start
        u = v - at
        p, x, _, dp, dx = stack.solve(lanes[sel], v, (p0 + u * d0)[:, None],
                                      (x0 + u[:, None] * dx0)[:, None], tol=1e-14)
        return [np.array(v, dtype=float), p[:, 0], x[:, 0], dp[:, 0], dx[:, 0]]

    every = np.arange(count)
    ends = [tuple(np.array([br.ends[e][f] for br in brackets]) for f in range(4))
            for e in (0, 1)]
    ends = [solve(every, lo, ends[0], march_lo), solve(every, hi, ends[1], hi)]
    g_end = [damping(ends[0][1]), damping(ends[1][1])]
    alive = g_end[0] * g_end[1] <= 0  # the march's sign change must survive re-solving
    going = alive.copy()
    for iteration in range(100):
        best = np.abs(g_end[1]) < np.abs(g_end[0])  # (True: the upper end)
        g_best = np.where(best, g_end[1], g_end[0])
        going &= (g_best != 0) & (ends[1][0] - ends[0][0] > 1e-13 * hi)
        sel = np.flatnonzero(going)
        if not sel.size:
            break
        va, vb = ends[0][0][sel], ends[1][0][sel]
        up = best[sel]
        v_best = np.where(up, vb, va)
        slope = _damping_slope(np.where(up, ends[1][1][sel], ends[0][1][sel]),
                               np.where(up, ends[1][3][sel], ends[0][3][sel]))
        with np.errstate(divide="ignore", invalid="ignore"):
            trial = v_best - g_best[sel] / slope
        # converged: the next Newton step is below roundoff of the speed
        still = ~(np.abs(trial - v_best) <= 1e-12 * hi[sel])
        going[sel[~still]] = False
        sel, va, vb, trial = sel[still], va[still], vb[still], trial[still]
        if not sel.size:
            break
        bisect = ~((trial > va) & (trial < vb)) | (iteration >= 12) & (iteration % 2 == 1)
        trial = np.where(bisect, 0.5 * (va + vb), trial)
        near_b = vb - trial < trial - va
        start = tuple(np.where(near_b.reshape((-1,) + (1,) * (e.ndim - 1)), e_b[sel], e_a[sel])
                      for e, e_a, e_b in zip(ends[0][1:], ends[0][1:], ends[1][1:],
                                             strict=True))
        new = solve(sel, trial, start, np.where(near_b, vb, va))
        g = damping(new[1])
        right = np.sign(g) == np.sign(g_end[0][sel])  # the zero lies above the trial
        for side, mask in ((0, right), (1, ~right)):
            rows = sel[mask]
            for f in range(5):
                ends[side][f][rows] = new[f][mask]
            g_end[side][rows] = g[mask]
    out: list[tuple[float, complex, np.ndarray] | None] = []
    for c in range(count):
        e = 1 if abs(g_end[1][c]) < abs(g_end[0][c]) else 0
        if not alive[c] or abs(g_end[e][c]) > CROSSING_TOLERANCE:
            out.append(None)  # g jumps across zero without passing it: not a root of T(p)
        else:
            out.append((float(ends[e][0][c]), complex(ends[e][1][c]), ends[e][2][c]))
    return out


def _check_speed(name: str, value: float) -> float:
    if not (isinstance(value, int | float) and math.isfinite(value) and 0 < value <= 1e4):
        raise CaseError(f"{name} = {value!r}: must be a number in (0, 10000] (m/s)")
    return float(value)


def _groups(models: list[_Model]) -> list[list[int]]:
    """Indices of the models by basis size r and aerodynamic family (the models a _Stack
    can hold together), in groups of at most MAX_LANES 5 / J (the memory of a Newton step
    grows with lanes times terms J)."""
    by_kind: dict[tuple[int, str], list[int]] = {}
    for i, m in enumerate(models):
        by_kind.setdefault((m.r, m.aero.family), []).append(i)
    out = []
    for members in by_kind.values():
        size = max(1, MAX_LANES * len(UnsteadyAero.TERMS) // len(models[members[0]].aero.TERMS))
        out += [members[k : k + size] for k in range(0, len(members), size)]
    return out


def _static_divergence(case: Case, cache: dict) -> float | None:
    """Static divergence speed of Eq. 18 with the case's own lift slope (Sec. 6; theory.md
    sec. 7, "Two divergence speeds"); stores do not enter it, so cases differing only in
    stores share one solve."""
    key = dataclasses.replace(case, stores=(), tip_store=None)
    if key not in cache:
        cache[key] = divergence(key).speed_m_s
    return cache[key]


def _flutter_result(model: _Model, lanes: _Lanes, index: int, brackets: list[_Bracket],
                    found: list, v_div: float | None, static: float | None,
                    max_speed: float) -> Flutter:
    """The Flutter of one case from its march and its refined crossings."""
    crossings = []
    for br, hit in zip(brackets, found, strict=True):
        if hit is None:
            continue
        v, p, x = hit
        w = abs(p.imag)
        share = model.bending_share(x)
        k = w * model.b / (v * model.cos)
        crossings.append(Crossing(
            speed_m_s=v,
            frequency_hz=w / (2 * np.pi),
            reduced_frequency=k,
            mode=model.labels[br.root],
            direction="onset" if br.onset else "recovery",
            kind="flutter" if k <= model.aero.k_max else "extrapolated",
            bending_share=share,
            character=character(share),
        ))
    onsets = [c for c in crossings if c.direction == "onset" and c.kind == "flutter"]
    first = min(onsets, key=lambda c: c.speed_m_s) if onsets else None
    if v_div is not None and v_div <= max_speed:
        # the divergence as a crossing, attributed to the root nearest p = 0 at the march
        # point nearest v_div and named by the strain energy of the static mode there
        near = lanes.near_divergence[index]
        real = np.abs(near.imag) <= STATIC_ROOT * model.omega0
        j = int(np.argmin(np.where(real if real.any() else True, np.abs(near), np.inf)
                          / model.omega0))
        share = model.bending_share(model.quasi_steady[1])
        crossings.append(Crossing(v_div, 0.0, 0.0, model.labels[j], "onset", "divergence",
                                  share, character(share)))
    else:
        v_div = None
    return Flutter(
        flutter_speed_m_s=first.speed_m_s if first else None,
        flutter_frequency_hz=first.frequency_hz if first else None,
        reduced_frequency=first.reduced_frequency if first else None,
        flutter_mode=first.mode if first else None,
        flutter_character=first.character if first else None,
        flutter_bending_share=first.bending_share if first else None,
        crossings=tuple(sorted(crossings, key=lambda c: c.speed_m_s)),
        divergence_speed_m_s=v_div,
        static_divergence_speed_m_s=static,
        max_speed_m_s=max_speed,
        converged=bool(lanes.controlled[index]),
    )


def flutter_batch(cases: Sequence[Case | dict], max_speed: float | Sequence[float]
                  = DEFAULT_MAX_SPEED,
                  stop_past: DivergenceKind | Sequence[DivergenceKind | None] | None = None
                  ) -> list[Flutter]:
    """:func:`flutter` of many cases, solved together: the same answers, point by point.

    The cases are grouped by basis size (number of natural modes); each group's speed
    marches are one call of the compiled march, and the crossings of all its cases are
    refined together.  Each case keeps its own step control, so the result for a case
    does not depend on the others.

    ``max_speed`` is one top speed for all, or one per case (m/s).  ``stop_past`` (one for
    all, or one per case; None: the whole range) ends a case's march at its first speed at
    or past its divergence speed of that kind (DivergenceKind), which is all that a
    question about the flutter below divergence needs (:mod:`wingstore.meeting`).  That
    solution's ``max_speed_m_s`` is the speed reached, and below it everything is what the
    whole range gives, to the bit: the march up to there is the same, and so is every
    crossing it brackets (test).

    Examples
    --------
    >>> from wingstore import goland_case
    >>> a, b = flutter_batch([goland_case(), goland_case(sweep=-20.0)])
    >>> a == flutter(goland_case())
    True
    >>> round(a.flutter_speed_m_s, 1), round(b.flutter_speed_m_s, 1)
    (137.0, 152.2)
    """
    cases = [load_case(c) for c in cases]
    tops = [max_speed] * len(cases) if np.ndim(max_speed) == 0 else list(max_speed)
    if len(tops) != len(cases):
        raise CaseError(f"max_speed: {len(tops)} speeds for {len(cases)} cases")
    tops = [_check_speed("max_speed", v) for v in tops]
    kinds = ([stop_past] * len(cases) if stop_past is None or isinstance(stop_past, str)
             else list(stop_past) if isinstance(stop_past, Sequence) else [stop_past])
    if len(kinds) != len(cases) or not all(
            k is None or (isinstance(k, str) and k in get_args(DivergenceKind)) for k in kinds):
        raise CaseError(f"stop_past = {stop_past!r}: must be one of "
                        f"{', '.join(get_args(DivergenceKind))} or None, for all cases or "
                        f"one per case ({len(cases)})")
    models = [_Model(c) for c in cases]
    cache: dict = {}
    static = [_static_divergence(c, cache) for c in cases]
    out: list[Flutter | None] = [None] * len(cases)
    for members in _groups(models):
        stack = _Stack([models[i] for i in members])
        top = np.array([tops[i] for i in members])
        stops = np.linspace(top / BASE_STEPS, top, BASE_STEPS, axis=1)
        v_div = [models[i].quasi_steady[0] for i in members]
        speed = {"dynamic": v_div, "static": [static[i] for i in members]}
        until = np.array([np.inf if kinds[i] is None or speed[kinds[i]][n] is None
                          else speed[kinds[i]][n] for n, i in enumerate(members)])
        lanes = _march(stack, stops, divergence_speeds=np.array(
            [np.inf if v is None else v for v in v_div]), until=until)
        brackets = sorted(lanes.brackets, key=lambda br: (br.lane, br.root, br.lo))
        found = _refine(stack, brackets)
        for n, i in enumerate(members):
            mine = [k for k, br in enumerate(brackets) if br.lane == n]
            out[i] = _flutter_result(models[i], lanes, n, [brackets[k] for k in mine],
                                     [found[k] for k in mine], v_div[n], static[i],
                                     float(lanes.reached[n]))
    return out


def flutter(case: Case | dict, max_speed: float = DEFAULT_MAX_SPEED) -> Flutter:
    """Flutter speed, frequency and mode, every damping crossing, and divergence.

    Parameters
    ----------
    case
        The configuration.
    max_speed
        Top of the speed range searched, m/s (default DEFAULT_MAX_SPEED).

    Examples
    --------
    >>> from wingstore import goland_case
    >>> f = flutter(goland_case())
    >>> round(f.flutter_speed_m_s), f.flutter_mode  # Goland & Luke (1948): 137.2 m/s
    (137, '1st torsion')
    """
    case = load_case(case)
    return flutter_batch([case], _check_speed("max_speed", max_speed))[0]


def _check_speeds(speeds: np.ndarray) -> np.ndarray:
    speeds = np.asarray(speeds, dtype=float)
    if speeds.ndim != 1 or speeds.size == 0 or np.any(np.diff(speeds) <= 0):
        raise CaseError("speeds: must be a non-empty ascending list of speeds (m/s)")
    for v in speeds:
        _check_speed("speeds", float(v))
    return speeds


def vg_batch(cases: Sequence[Case | dict], speeds: np.ndarray) -> list[VG]:
    """:func:`vg` of many cases at the same speeds, solved together (as flutter_batch)."""
    cases = [load_case(c) for c in cases]
    speeds = _check_speeds(speeds)
    models = [_Model(c) for c in cases]
    out: list[VG | None] = [None] * len(cases)
    for members in _groups(models):
        stack = _Stack([models[i] for i in members])
        lanes = _march(stack, np.tile(speeds, (len(members), 1)), record_stops=True)
        for n, i in enumerate(members):
            p = lanes.stop_p[n]
            out[i] = VG(
                speeds_m_s=speeds.copy(),
                frequency_hz=np.abs(p.imag) / (2 * np.pi),
                damping=damping(p),
                decay_rate=p.real,
                labels=models[i].labels,
                # two trackers on one root: one mode was lost, whatever the step control said
                converged=lanes.stop_ok[n].copy(),
            )
    return out


def vg(case: Case | dict, speeds: np.ndarray) -> VG:
    """Frequency and damping of every root at the given speeds (m/s, ascending, > 0).

    Examples
    --------
    >>> from wingstore import goland_case
    >>> data = vg(goland_case(), [50.0, 100.0])
    >>> data.frequency_hz.shape
    (2, 14)
    """
    return vg_batch([load_case(case)], speeds)[0]

"""Flutter: p-k solution with true damping along the speed axis (paper Eqs. 21-24).

The Galerkin system is reduced, exactly, to its natural modes (all the
modes the basis resolves; the massless shear fields are condensed out by
this step) and the aeroelastic roots p = sigma + i w are followed in speed
by Hassig's p-k method, each root tracked by eigenvector correlation.
Every zero crossing of sigma is refined to |g| < 1e-8 (docs/theory.md,
section 8).  The aerodynamic matrix is assembled once per case (strip
theory, Eq. T8.2, or the doublet lattice, Eq. T7b.5: ``aero.unsteady``),
and the Newton iterations of many roots, speeds and cases run together in
batched numpy and LAPACK calls (``flutter_batch``, ``vg_batch``).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal, get_args

import numpy as np
import scipy.linalg

from . import compiled
from .aero import UnsteadyAero, aerodynamics
from .case import DEFAULT_MAX_SPEED, Case, CaseError, load_case
from .static import divergence
from .structure import Galerkin
from .vibration import character, galerkin_modes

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
#: Cases solved together at most (flutter_batch, vg_batch): above about 100 the shared numpy
#: and LAPACK calls gain little, while the memory of a Newton step grows with the number
#: times the aerodynamic terms J: MAX_LANES for strip theory's 5 terms, proportionally
#: fewer for more (the doublet lattice's 8 a piece of k: 80).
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
        nat = galerkin_modes(gal)
        self.labels = nat.labels
        # bending strain energy in modal coordinates (the modal stiffness is omega0^2)
        self.bending = nat.vectors.T @ gal.bending_stiffness @ nat.vectors
        self.omega0 = 2.0 * np.pi * nat.frequencies_hz
        self.w2 = self.omega0**2
        self.aero = aerodynamics(gal, nat.vectors)
        self.r = self.omega0.size
        self.stiff = np.diag(self.w2)  # modal stiffness; modal mass is the identity
        self.g_s = case.aero.structural_damping
        self.b = case.wing.chord / 2.0
        self.cos = math.cos(math.radians(case.wing.sweep))
        # Roots as V -> 0+: the in-vacuo modes loaded by the apparent mass of the air, which
        # does not vanish with V (docs/theory.md, section 8); the march starts from them.
        added = self.aero.matrix(np.array([1.0]), 0.0)[0].real  # Q = w^2 M_a at V = 0
        w2, vec = scipy.linalg.eigh(self.stiff, np.eye(self.r) + added)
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

    def quasi_steady_divergence(self) -> float | None:
        """Lowest speed at which K - Re Q(w -> 0, V) is singular (divergence of the dynamic
        system): Q(0, V) = V^2 Q1, so K y = V^2 Q1 y is a generalized eigenproblem."""
        q1 = self.aero.matrix(np.array([0.0]), 1.0)[0].real
        mu = scipy.linalg.eigvals(q1, self.stiff)
        scale = np.abs(mu).max()
        real = mu.real[(np.abs(mu.imag) <= 1e-9 * scale) & (mu.real > 1e-10 * scale)]
        return float(1.0 / math.sqrt(real.max())) if real.size else None

    def static_mode(self, speed: float) -> np.ndarray:
        """The null vector of K - Re Q(0, V) nearest singular at ``speed`` (modal)."""
        _, _, vh = np.linalg.svd(self.stiff - speed**2 * self.aero.matrix(
            np.array([0.0]), 1.0)[0].real)
        return vh[-1].conj()

    def bending_share(self, x: np.ndarray) -> float:
        """Share of bending in the strain energy of modal vector ``x`` (complex)."""
        total = np.vdot(x, self.w2 * x).real
        return float(np.clip(np.vdot(x, self.bending @ x).real / total, 0.0, 1.0))


class _Stack:
    """The p-k roots of many models of one basis size r and one aerodynamic family,
    solved together.

    Every array is stacked over lanes (an independent root search of one model: a speed
    march of one case, or the refinement of one crossing) and the roots of each lane; the
    Newton iteration runs on all unconverged roots of all lanes at once, so that its numpy
    and LAPACK calls are shared (docs/theory.md, section 8).  The aerodynamics of a lane
    is, on each of S pieces of k (``aero.pieces``; strip theory one, the doublet
    lattice's spline 20), J real matrices A_j times scalar functions; the family's
    ``kernel`` gives those scalars psi_j, their derivatives (Eq. T8.3) and each root's
    piece.
    """

    def __init__(self, models: list[_Model]):
        self.models = models
        self.r = models[0].r
        r = self.r
        self.kernel = models[0].aero.kernel([m.aero for m in models])
        pieces = np.stack([m.aero.pieces for m in models])  # (P, S, J, r, r)
        self.s, j = pieces.shape[1:3]
        # (P S, J, r, r): piece i of lane l at l S + i
        self.terms = np.ascontiguousarray(pieces.reshape(-1, j, r, r))
        self.w2 = np.stack([m.w2 for m in models])
        self.g_s = np.array([m.g_s for m in models], dtype=float)
        self.b = np.array([m.b for m in models])
        self.cos = np.array([m.cos for m in models])
        self.omega0 = np.stack([m.omega0 for m in models])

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
        section 8).  Only unconverged roots are iterated.  Returns the roots (L, n), unit
        vectors (L, n, r), whether each converged (L, n), and dp/dV, dx/dV.
        """
        L, n = p.shape
        r = self.r
        p = np.array(p, dtype=complex).reshape(L * n)
        x0 = np.asarray(x, dtype=complex).reshape(L * n, r)
        x = x0 / np.einsum("mi,mi->m", x0.conj(), x0)[:, None]  # x0^H x0 = 1
        dp = np.zeros_like(p)
        dx = np.zeros_like(x)
        done = np.zeros(L * n, dtype=np.uint8)
        kern = self.kernel
        compiled.newton(r, self.s, kern.code, kern.flags, kern.params, self.terms, self.w2,
                        self.g_s, self.b, self.cos, K_MIN, tol,
                        max(tol, math.sqrt(QUADRATIC * tol)), NEXT, iterations,
                        np.repeat(np.asarray(lanes, dtype=np.int64), n),
                        np.repeat(np.asarray(speed, dtype=float), n), p, x, x.conj(), dp, dx,
                        done)
        done = done.astype(bool)
        # D and E are real, so conj(p) is a root with vector conj(x): the same physical root.
        # Keep every root on the upper half-plane so that two trackers on one root are seen.
        lower = p.imag < 0
        p[lower], x[lower], dp[lower], dx[lower] = (p[lower].conj(), x[lower].conj(),
                                                    dp[lower].conj(), dx[lower].conj())
        axis = np.abs(p.imag) <= ON_AXIS * np.abs(p)  # and a real root's tangent is real
        p[axis], dp[axis] = p[axis].real, dp[axis].real
        norm = np.linalg.norm(x, axis=1)[:, None]
        return (p.reshape(L, n), (x / norm).reshape(L, n, r), done.reshape(L, n),
                dp.reshape(L, n), (dx / norm).reshape(L, n, r))


def damping(p: np.ndarray) -> np.ndarray:
    """g = 2 Re(p) / |p|: 2 sigma / w for light damping, bounded (+-2 for a static root)."""
    return 2.0 * p.real / np.abs(p)


def _damping_slope(p: np.ndarray, dp: np.ndarray) -> np.ndarray:
    """dg/dV of g = 2 Re p / |p| from dp/dV."""
    mag = np.abs(p)
    return 2.0 * (dp.real * mag - p.real * (p.conj() * dp).real / mag) / (mag * mag)


def _mac(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Modal assurance criterion of the rows of a and b (unit vectors): |a^H b|^2."""
    return np.abs(np.einsum("...i,...i->...", a.conj(), b)) ** 2


def _hidden_crossings(x0: np.ndarray, x1: np.ndarray, x2: np.ndarray, y0: np.ndarray,
                      y1: np.ndarray, y2: np.ndarray) -> np.ndarray:
    """Per lane (speeds x (L, 1), dampings y (L, r)): does a parabola through the last three
    dampings cross zero between the last two speeds while both ends have the same sign (a
    hump inside the step)?"""
    # Newton's divided differences: y = y1 + d1 (x - x1) + a2 (x - x1)(x - x2)
    with np.errstate(divide="ignore", invalid="ignore"):  # lanes with fewer than 3 points
        d1 = (y2 - y1) / (x2 - x1)
        a2 = (d1 - (y1 - y0) / (x1 - x0)) / (x2 - x0)
        curved = a2 != 0.0
        a2 = np.where(curved, a2, 1.0)
        vertex = 0.5 * (x1 + x2) - d1 / (2.0 * a2)
        peak = y1 + d1 * (vertex - x1) + a2 * (vertex - x1) * (vertex - x2)
    inside = curved & (vertex > x1) & (vertex < x2)
    same = np.sign(y1) == np.sign(y2)
    return np.any(inside & same & (np.sign(peak) != np.sign(y2)), axis=-1)


def _hidden_crossing(speeds: list[float], g_hist: list[np.ndarray], v: float,
                     g: np.ndarray) -> bool:
    """True if a parabola through the last three dampings crosses zero between the last two
    speeds while both ends have the same sign (a hump inside the step)."""
    (x0, x1), (y0, y1) = speeds, g_hist
    return bool(_hidden_crossings(np.array([[x0]]), np.array([[x1]]), np.array([[v]]),
                                  np.atleast_2d(y0), np.atleast_2d(y1), np.atleast_2d(g))[0])


def _steers(p: np.ndarray, v: np.ndarray, b: np.ndarray, cos: np.ndarray) -> np.ndarray:
    """The roots that steer the march's step (models, roots): oscillatory (reduced
    frequency above K_QUASI_STATIC) and damped less than TIGHT_DAMPING_RATIO."""
    return ((-p.real < TIGHT_DAMPING_RATIO * np.abs(p))
            & (np.abs(p.imag) * b[:, None] > K_QUASI_STATIC * v[:, None] * cos[:, None]))


def _coincident(p: np.ndarray, vec: np.ndarray, left: np.ndarray, twin: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray]:
    """Per root (p (..., n), vec (..., n, r)): does another tracked root sit on the same root
    (a lost mode)?  And is it a twin: one of two trackers on one conjugate pair?

    Two roots on the real axis that meet and leave it together (``left``: static at the last
    march point, oscillatory now) are one conjugate pair, which the solver keeps on the
    upper half-plane: both trackers then sit on one root and no mode is lost.  They stay
    ``twin`` (the second return) while they sit together.  Only a new lost-mode coincidence
    steers the step; one that the step control could not resolve (accepted at the smallest
    step) is not re-examined at every step.
    """
    close = np.abs(p[..., :, None] - p[..., None, :]) <= 1e-6 * np.abs(p)[..., :, None]
    same = np.abs(vec.conj() @ np.swapaxes(vec, -1, -2)) ** 2 > 0.99
    both = close & same
    n = p.shape[-1]
    both[..., np.arange(n), np.arange(n)] = False
    pair = ((left[..., :, None] & left[..., None, :])
            | (twin[..., :, None] & twin[..., None, :])) & both
    return (both & ~pair).any(axis=-1), pair.any(axis=-1)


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
    speeds ``stops`` (models, stops; ascending), all models in lockstep; a model with a
    speed ``until`` ends at its first march point at or past it.

    Each step predicts the roots from the last two march points (cubic Hermite in speed,
    with the tangents of :meth:`_Stack.solve`) and corrects them with Newton.  A model's
    step is halved whenever a root fails to converge, its eigenvector changes much (MAC
    < 0.9 against the last speed), two roots land on each other, or a parabola through the
    last dampings hides a sign change inside the step (a hump mode), so no crossing is
    stepped over; the models do not wait for each other.
    """
    models = stack.models
    L, r = len(models), stack.r
    lanes = np.arange(L)
    nstops = stops.shape[1]
    omega0 = stack.omega0
    b, cos = stack.b, stack.cos
    p_cur = np.stack([m.start_p for m in models])
    vec_cur = np.stack([m.start_vec for m in models]).astype(complex)
    d_cur = np.zeros_like(p_cur)
    dvec_cur = np.zeros_like(vec_cur)
    p_prev, d_prev = p_cur.copy(), d_cur.copy()
    g_cur, g_prev = np.zeros((L, r)), np.zeros((L, r))
    # at V = 0+ the air damps every structural mode (g(0) is exactly 0)
    sign_cur = -np.ones((L, r))
    osc_cur = np.abs(p_cur.imag) > STATIC_ROOT * omega0
    twin_cur = np.zeros((L, r), dtype=bool)  # no root has left the real axis yet
    coin_cur, _ = _coincident(p_cur, vec_cur, twin_cur, twin_cur)
    v_cur, v_prev = np.zeros(L), np.zeros(L)
    steer_cur = _steers(p_cur, v_cur, b, cos)  # the roots that steer the next step
    points = np.ones(L, dtype=int)  # march points so far, V = 0 included
    min_step = 1e-6 * np.maximum(stops[:, -1], 1.0)
    step = np.minimum(stops[:, 0], FIRST_STEP * stops[:, -1])
    retry = np.zeros(L, dtype=bool)
    at = np.zeros(L, dtype=int)  # index of the stop being marched to
    controlled = np.ones(L, dtype=bool)
    brackets: list[_Bracket] = []
    out = _Lanes(controlled, brackets)
    if record_stops:
        out.stop_p = np.zeros((L, nstops, r), dtype=complex)
        out.stop_ok = np.zeros((L, nstops, r), dtype=bool)
    if divergence_speeds is not None:
        best = np.abs(divergence_speeds)  # distance from V = 0
        out.near_divergence = p_cur.copy()
    until = np.full(L, np.inf) if until is None else until
    active = lanes
    while active.size:
        a = active
        stop = stops[a, at[a]]
        v0 = v_cur[a]
        st = np.where(retry[a], step[a], np.minimum(2.0 * step[a], stop - v0))
        step[a] = st
        # the last stretch to a stop within roundoff of the step goes to the stop itself
        v = np.where(st >= (1.0 - 1e-9) * (stop - v0), stop, v0 + st)
        u = (v - v0)[:, None]
        pc, dc = p_cur[a], d_cur[a]
        two = (points[a] >= 3)[:, None]  # tangents at both of the last two points
        one = (points[a] == 2)[:, None]  # at the last point only (the one before is V = 0)
        span = np.where(points[a] >= 2, v0 - v_prev[a], 1.0)[:, None]
        secant = (pc - p_prev[a]) / span
        cubic = (dc + d_prev[a] - 2.0 * secant) / (span * span)
        quad = np.where(two, (2.0 * dc + d_prev[a] - 3.0 * secant) / span,
                        (p_prev[a] - pc + dc * span) / (span * span))
        # cubic Hermite in speed through the last two points (quadratic from V = 0); a
        # root on the real axis (static) along its tangent, as a pair that split on the
        # real axis lies on a branch point (a straight line through the last two points
        # would leave the axis)
        real = ~osc_cur[a] & (points[a] >= 2)[:, None]
        guess = np.where(real, pc + u * dc, np.where(
            two | one, pc + u * (dc + u * (quad + np.where(two, u * cubic, 0.0))), pc))
        xg = vec_cur[a] + u[..., None] * dvec_cur[a]
        p, vec, conv, dp, dvec = stack.solve(a, v, guess, xg)
        # Near the real axis a p-k root can cross it in a step where Newton cannot follow:
        # from a real start Newton stays real, so a static root that has met another and
        # left the axis with it as one conjugate pair is not found; and a heavily damped
        # pair can vanish just before it reaches the axis, where its two real roots appear
        # (the p-k equation is not analytic in p; docs/theory.md section 8).  So a root
        # that failed and did not steer the step starts once more on the other side of the
        # axis: off it by as much as it was predicted to move, or on it.
        steered = steer_cur[a]
        rows, cols = np.nonzero(~conv & ~steered & (points[a] >= 2)[:, None])
        if rows.size:
            start = guess[rows, cols]
            shift = np.abs(start - pc[rows, cols]) + STATIC_ROOT * omega0[a[rows], cols]
            start = np.where(real[rows, cols], start + 1j * shift, start.real)
            again = stack.solve(a[rows], v[rows], start[:, None], xg[rows, cols][:, None])
            got = again[2][:, 0]
            rows, cols = rows[got], cols[got]
            for whole, part in zip((p, vec, conv, dp, dvec), again, strict=True):
                whole[rows, cols] = part[got, 0]
        g = damping(p)
        # Only oscillatory roots (k > K_QUASI_STATIC) damped less than TIGHT_DAMPING_RATIO
        # steer the step: the others (lag-like pairs split on the real axis, roots near
        # divergence) cannot reach zero damping as flutter within a step; divergence is
        # found separately (p = 0).
        tight = _steers(p, v, b[a], cos[a])
        same = _mac(vec_cur[a], vec) >= 0.9
        # A steering root must not jump onto the real axis within a step (lost to a static
        # root, its flutter would go unseen); one that reaches it gradually (divergence)
        # has stopped steering before, as its reduced frequency falls below K_QUASI_STATIC.
        lost = steered & ~tight & ~same
        osc = np.abs(p.imag) > STATIC_ROOT * omega0[a]
        coin, twin = _coincident(p, vec, ~osc_cur[a] & osc, twin_cur[a])
        ok = ((conv | ~tight).all(axis=1)
              & (same | ~tight).all(axis=1) & ~lost.any(axis=1)
              & ~np.any(coin & tight & ~coin_cur[a], axis=1)
              & ~((points[a] >= 3) & _hidden_crossings(v_prev[a][:, None], v0[:, None],
                                                       v[:, None], g_prev[a], g_cur[a], g)))
        accept = ok | (st <= min_step[a]) | (points[a] >= MAX_MARCH_POINTS)
        controlled[a[accept & ~ok]] = False  # accepted without meeting the step control
        retry[a] = ~accept
        step[a[~accept]] = st[~accept] / 2.0
        if not accept.any():
            continue
        k, i = a[accept], np.flatnonzero(accept)
        pk, veck, gk = p[i], vec[i], g[i]
        sign, osc = np.sign(gk), osc[i]
        change = (sign * sign_cur[k] < 0) & osc & osc_cur[k]
        for row, j in zip(*np.nonzero(change), strict=True):
            lane = k[row]
            brackets.append(_Bracket(
                int(lane), int(j), bool(gk[row, j] > 0), float(v_cur[lane]), float(v[i[row]]),
                # copies: the march overwrites vec_cur and dvec_cur in place
                ((p_cur[lane, j], vec_cur[lane, j].copy(), d_cur[lane, j],
                  dvec_cur[lane, j].copy()),
                 (pk[row, j], veck[row, j], dp[i[row], j], dvec[i[row], j]))))
        if divergence_speeds is not None:
            dist = np.abs(v[i] - divergence_speeds[k])
            closer = dist < best[k]
            best[k[closer]] = dist[closer]
            out.near_divergence[k[closer]] = pk[closer]
        reached = v[i] >= stop[i]
        if record_stops:
            hit = k[reached]
            out.stop_p[hit, at[hit]] = pk[reached]
            out.stop_ok[hit, at[hit]] = conv[i][reached] & ~coin[i][reached]
        v_prev[k], v_cur[k] = v_cur[k], v[i]
        p_prev[k], d_prev[k] = p_cur[k], d_cur[k]
        p_cur[k], d_cur[k], vec_cur[k], dvec_cur[k] = pk, dp[i], veck, dvec[i]
        g_prev[k], g_cur[k] = g_cur[k], gk
        sign_cur[k], osc_cur[k], coin_cur[k], twin_cur[k] = sign, osc, coin[i], twin[i]
        steer_cur[k] = tight[i]
        points[k] += 1
        at[k[reached]] += 1
        active = lanes[(at < nstops) & (v_cur < until)]
    out.reached = v_cur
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
        share = model.bending_share(model.static_mode(v_div))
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
    marches run in lockstep, every Newton iteration on the unconverged roots of all its
    cases at once, and the crossings of all its cases are refined together.  Each case
    keeps its own step control, so the result for a case does not depend on the others.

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
        v_div = [models[i].quasi_steady_divergence() for i in members]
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

"""Aerodynamics of the swept wing: strip theory (paper Eqs. 18-23), or the doublet lattice.

``aero.unsteady`` chooses the model everywhere: ``strip`` (default) is this module's
strip theory, ``dlm`` the doublet-lattice method of :mod:`wingstore.dlm`;
:func:`aerodynamics` and :func:`static_aero` return the case's.  Loads act on the wing
only; aerodynamic loads on the stores are neglected, as in the paper's results.
"""

from __future__ import annotations

import functools
import math
from functools import cached_property
from typing import TYPE_CHECKING, NamedTuple

import numpy as np
import scipy.special

from .case import Case
from .structure import Galerkin

if TYPE_CHECKING:
    from .compiled import Kernel
    from .dlm import DLMAero

__all__ = ["UnsteadyAero", "aerodynamic_offset", "aerodynamics", "lift_slope", "static_aero",
           "theodorsen", "theodorsen_derivative"]


def lift_slope(case: Case) -> float:
    """Sectional lift-curve slope a0 per radian.

    ``"finite-span"`` is the paper's Eq. (18): a0 = 2 pi AR / (AR + 4 cos L),
    AR = 2 l / c; a number is used as given.

    Examples
    --------
    >>> from wingstore import goland_case
    >>> round(lift_slope(goland_case()), 4)
    3.927
    """
    a0 = case.aero.lift_slope
    if a0 == "finite-span":
        ar = case.wing.aspect_ratio
        return 2.0 * math.pi * ar / (ar + 4.0 * math.cos(math.radians(case.wing.sweep)))
    return float(a0)


def aerodynamic_offset(case: Case) -> float:
    """e, the distance (m) of the aerodynamic centre ahead of the elastic axis."""
    return (case.wing.elastic_axis - case.aero.aerodynamic_centre) * case.wing.chord


def static_aero(gal: Galerkin) -> tuple[np.ndarray, np.ndarray]:
    """Aerodynamic stiffness per unit q_n and rigid-angle load per unit q_n theta_0.

    Virtual work of L = q_n c a0 theta_eff and M = e L (Eq. 18) with
    theta_eff = theta_0 + theta - h' tan L (Eq. 19):
    ``delta W = q_n delta s^T (A s + b theta_0)``.  A is not symmetric once
    the wing is swept.  With ``aero.unsteady: dlm`` the same from the steady vortex
    lattice (:func:`wingstore.dlm.static_aero`).
    """
    case = gal.case
    if case.aero.unsteady == "dlm":
        from . import dlm  # on first use: its spline imports scipy.interpolate (0.2 s)

        return dlm.static_aero(gal)
    fields, w = gal.quadrature
    scale = case.wing.chord * lift_slope(case) * w
    virtual = fields["h"] + aerodynamic_offset(case) * fields["theta"]
    angle = fields["theta"] - math.tan(math.radians(case.wing.sweep)) * fields["dh"]
    return (virtual.T * scale) @ angle, virtual.T @ scale


# ------------------------------------------------------------------ unsteady
def theodorsen(k: np.ndarray | float, kind: str = "exact") -> np.ndarray:
    """Theodorsen's function C(k) = F + iG for motion ~ exp(i w t).

    ``"exact"``: C = H1(k) / (H1(k) + i H0(k)), Hankel functions of the second
    kind; ``"rational"``: the paper's Eq. (23) with G's sign for exp(i w t)
    (docs/references.md, section 3).  C(0) = 1 for "exact".

    Examples
    --------
    >>> c = theodorsen(0.5)
    >>> round(float(c.real), 4), round(float(c.imag), 4)
    (0.5979, -0.1507)
    """
    k = np.asarray(k, dtype=float)
    if kind == "rational":
        f = np.polyval([0.500502, 0.512607, 0.210400, 0.021573], k) / np.polyval(
            [1.0, 1.035378, 0.251239, 0.021508], k)
        g = -np.polyval([0.000146, 0.122397, 0.327214, 0.001995], k) / np.polyval(
            [1.0, 2.481481, 0.934530, 0.089318], k)
        return f + 1j * g
    safe = np.where(k > 0.0, k, 1.0)
    h1, h0 = scipy.special.hankel2(1, safe), scipy.special.hankel2(0, safe)
    return np.where(k > 0.0, h1 / (h1 + 1j * h0), 1.0 + 0.0j)


@functools.cache
def _steady_theodorsen(kind: str) -> float:
    """Re C(0): 1 for the exact function, the fit's value for the rational one."""
    return float(np.real(theodorsen(0.0, kind)))


#: Coefficients of F and -G of the rational fit (Eq. 23), numerator and denominator.
_RATIONAL = ((0.500502, 0.512607, 0.210400, 0.021573), (1.0, 1.035378, 0.251239, 0.021508),
             (0.000146, 0.122397, 0.327214, 0.001995), (1.0, 2.481481, 0.934530, 0.089318))


def theodorsen_derivative(k: np.ndarray, kind: str = "exact") -> tuple[np.ndarray, np.ndarray]:
    """C(k) and dC/dk, for k > 0 (docs/theory.md, section 8).

    ``"exact"``: with H0' = -H1 and H1' = H0 - H1/k (Hankel functions of the second
    kind), dC/dk = i (H0^2 + H1^2 - H0 H1 / k) / (H1 + i H0)^2; ``"rational"``: the
    quotient rule on Eq. (23).

    Examples
    --------
    >>> k = np.array([0.5])
    >>> c, dc = theodorsen_derivative(k)
    >>> bool(abs(c[0] - theodorsen(0.5)) < 1e-15)  # to roundoff (real Bessel functions)
    True
    >>> fd = (theodorsen(0.5 + 1e-6) - theodorsen(0.5 - 1e-6)) / 2e-6
    >>> bool(abs(dc[0] - fd) < 1e-8)
    True
    """
    k = np.asarray(k, dtype=float)
    if kind == "rational":
        parts = []
        for num, den in (_RATIONAL[:2], _RATIONAL[2:]):
            n, d = np.polyval(num, k), np.polyval(den, k)
            dn, dd = np.polyval(np.polyder(num), k), np.polyval(np.polyder(den), k)
            parts.append((n / d, (dn * d - n * dd) / (d * d)))
        (f, df), (g, dg) = parts
        return f - 1j * g, df - 1j * dg
    # H_n = J_n - i Y_n for real k: the real Bessel functions are ten times faster than the
    # complex Hankel routine
    j0, j1, y0, y1 = (scipy.special.j0(k), scipy.special.j1(k), scipy.special.y0(k),
                      scipy.special.y1(k))
    h0, h1 = j0 - 1j * y0, j1 - 1j * y1
    den = (j1 + y0) + 1j * (j0 - y1)  # H1 + i H0
    return h1 / den, 1j * (h0 * h0 + h1 * h1 - h0 * h1 / k) / (den * den)


def _noncirculatory_operators(variant: str, s: np.ndarray, v_t: float):
    """Operators replacing d2/dt2 and d/dt in the noncirculatory terms (docs/theory.md, 7).

    Returns the coefficients of (f, f', f'') of each, shape (len(s), 3), s = i w:
    "circulatory" keeps the unswept terms; "bcg" and "bcg-no-moment" convect the
    downwash once, so each second time derivative gets V_t d/dy (Barmby, Cunningham &
    Garrick, NACA Rep. 1014; Yates, NACA RM L57L10); "full" replaces d/dt by
    d/dt + V_t d/dy everywhere, in the pressure too.
    """
    zero = np.zeros_like(s)
    if variant == "full":
        acc = [s * s, 2.0 * s * v_t, zero + v_t * v_t]
        vel = [s, zero + v_t, zero]
    else:
        acc = [s * s, zero if variant == "circulatory" else s * v_t, zero]
        vel = [s, zero, zero]
    return np.stack(acc, axis=-1), np.stack(vel, axis=-1)


class _Strip(NamedTuple):
    """What strip theory's loads per unit span depend on (Eq. T7.1): the air density, the
    semichord b, the elastic axis a (in b, aft of mid-chord), cos and sin of the sweep, and
    the variant of the noncirculatory terms."""

    density: float
    semichord: float
    a: float
    cos: float
    sin: float
    variant: str


def _strip_loads(strip: _Strip, s: np.ndarray, speed: float | np.ndarray, c: np.ndarray
                 ) -> np.ndarray:
    """Eq. (T7.1) per unit span: coefficients (len(s), 2, 6) of L and M on h, h', h'',
    theta, theta', theta'' at s = i w, speed V (one, or one for each s), C(k) = c."""
    rho, b, a = strip.density, strip.semichord, strip.a
    speed = np.broadcast_to(np.asarray(speed, dtype=float), s.shape)
    v_n, v_t = speed * strip.cos, speed * strip.sin
    zero = np.zeros_like(s)
    # -(downwash at 3/4 chord), h positive up: Theodorsen's Q with d/dt -> d/dt + V_t d/dy
    bracket = np.stack([-s, zero - v_t, zero, v_n + b * (0.5 - a) * s,
                        zero + b * (0.5 - a) * v_t, zero], axis=-1)
    acc, vel = _noncirculatory_operators(strip.variant, s, v_t)
    nc = np.pi * rho * b * b
    lift = nc * np.concatenate([-acc, v_n[:, None] * vel - b * a * acc], axis=-1)
    moment = nc * np.concatenate(
        [-b * a * acc, (-v_n * b * (0.5 - a))[:, None] * vel
         - b * b * (0.125 + a * a) * acc], axis=-1)
    if strip.variant == "bcg":
        # BCG's pitch-rate downwash (theta-dot + V_t theta') in the midchord moment
        # -P (b/2) V_n W1, which its lift's V_n theta-dot (d/dt of V_n theta) lacks
        # (docs/theory.md Eq. T7.2; Yates' LAR-10199, integral twent2)
        moment[:, 4] -= nc * b * 0.5 * v_n * v_t
    circ = (2.0 * np.pi * rho * v_n * b * c)[:, None] * bracket
    return np.stack([lift + circ, moment + b * (a + 0.5) * circ], axis=1)


@functools.lru_cache(maxsize=256)
def _term_coefficients(strip: _Strip) -> np.ndarray:
    """The real coefficients (5, 12) of each term of Eq. T8.2 in the loads of
    :func:`_strip_loads` (the cases of one planform and flow share them).

    Every load of Eq. (T7.1) is homogeneous of degree 2 in (s, V) (A replaces d2/dt2,
    B d/dt, and each V_t comes with one d/dx2) and affine in C with no C s^2 term, so
    the five real coefficient arrays are read off the loads at (s, V, C) in {0, 1}; any
    strip-theory variant of ``_noncirculatory_operators`` of that form is assembled
    here without further code.  Checked at one complex point (the last).
    """
    s, v, c = 0.3 + 0.7j, 1.7, 0.4 - 0.2j
    points = np.array([(1, 0, 0), (0, 1, 0), (1, 1, 0), (0, 1, 1), (1, 1, 1), (s, v, c)])
    a_ss, a_vv, a_sv0, b_vv1, b_sv1, want = _strip_loads(strip, points[:, 0],
                                                         points[:, 1].real, points[:, 2])
    a_sv = a_sv0 - a_ss - a_vv
    b_vv = b_vv1 - a_vv
    b_sv = b_sv1 - a_sv0 - b_vv
    coef = np.array([a_ss, a_sv, a_vv, b_sv, b_vv]).reshape(5, 12)
    probe = np.array([s * s, s * v, v * v, c * s * v, c * v * v]) @ coef
    want = want.reshape(12)
    if np.abs(coef.imag).max() > 0 or not (np.abs(probe - want) <= 1e-12 * np.abs(want)).all():
        raise ValueError(f"strip theory {strip.variant!r}: loads are not of the form "
                         "of Eq. (T8.2)")
    out = coef.real.copy()
    out.flags.writeable = False
    return out


class UnsteadyAero:
    """Harmonic strip-theory loads of the swept wing in a reduced basis (paper Eq. 22).

    Theodorsen's thin-airfoil loads on strips normal to the elastic axis, with
    V_n = V cos L and the spanwise-flow terms of swept strip theory
    (docs/theory.md, section 7).  Lift slope 2 pi and the aerodynamic centre
    at quarter chord are implied, as in the paper's Ref. 16 coefficients.

    Parameters
    ----------
    gal
        The Galerkin discretisation.
    basis
        Columns spanning the reduced coordinates (e.g. the natural modes).
    """

    _FIELDS = ("h", "dh", "d2h", "theta", "dtheta", "d2theta")
    #: The flutter solver stacks cases of one family (the same scalar functions, Eq. T8.2).
    family = "strip"
    #: Reduced frequencies up to which the loads hold: Theodorsen's, at any k.
    k_max = math.inf

    def __init__(self, gal: Galerkin, basis: np.ndarray):
        case = gal.case
        lam = math.radians(case.wing.sweep)
        self.kind = case.aero.theodorsen
        # the elastic axis aft of mid-chord, in b: 2 x_ea / c - 1
        self._strip = _Strip(case.flow.density, case.wing.chord / 2.0,
                             2.0 * case.wing.elastic_axis - 1.0, math.cos(lam), math.sin(lam),
                             case.aero.strip_theory)
        fields, w = gal.quadrature
        # (2, 6, r, r): span integrals of basis^T [h; theta]^T (field q) basis, in modal
        # coordinates first (the fields at the Gauss points times the basis)
        modal = {q: fields[q] @ basis for q in self._FIELDS}
        left = np.stack([modal[a] * w[:, None] for a in ("h", "theta")])  # (2, P, r)
        right = np.stack([modal[q] for q in self._FIELDS])  # (6, P, r)
        self._blocks = np.swapaxes(left, 1, 2)[:, None] @ right[None]

    def coefficients(self, omega: np.ndarray, speed: float) -> np.ndarray:
        """Complex coefficients (len(omega), 2, 6) of L and M on h, h', h'', theta, theta', theta''.

        ``omega`` > 0 (rad/s), ``speed`` >= 0 (m/s); k = omega b / V_n.
        """
        b, v_n = self._strip.semichord, speed * self._strip.cos
        s = 1j * np.atleast_1d(np.asarray(omega, dtype=float))
        # at V = 0 only the apparent mass remains (the circulatory terms carry a factor V_n)
        c = theodorsen(s.imag * b / v_n, self.kind) if v_n > 0 else np.zeros_like(s)
        return self._loads(s, speed, c)

    def _loads(self, s: np.ndarray, speed: float | np.ndarray, c: np.ndarray) -> np.ndarray:
        """Eq. (T7.1) per unit span: coefficients (len(s), 2, 6) at s = i w, speed V (one,
        or one for each s), C(k) = c."""
        return _strip_loads(self._strip, s, speed, c)

    #: The scalar functions of Eq. (T8.2), in the order of :attr:`terms`.
    TERMS = ("s^2", "s V", "V^2", "C s V", "C V^2")

    @cached_property
    def terms(self) -> np.ndarray:
        """Real modal matrices A_j (5, r, r) of Q(w, V) = s^2 A_0 + s V A_1 + V^2 A_2
        + C(k) (s V A_3 + V^2 A_4), s = i w (docs/theory.md, Eq. T8.2): the loads'
        coefficients of each term (:func:`_term_coefficients`) on the span integrals."""
        r = self._blocks.shape[-1]
        return (_term_coefficients(self._strip) @ self._blocks.reshape(12, r * r)).reshape(
            5, r, r)

    @property
    def pieces(self) -> np.ndarray:
        """:attr:`terms` as the flutter solver takes an aerodynamic model's matrices,
        (pieces of k, J, r, r): one piece, every k."""
        return self.terms[None]

    def apparent_mass(self) -> np.ndarray:
        """M_a (r, r), real, of Q = w^2 M_a at V = 0: -A_0 of Eq. T8.2 (Q = s^2 A_0 there,
        s = i w)."""
        return -self.terms[0]

    def quasi_steady(self) -> np.ndarray:
        """Q_1 (r, r), real, of Re Q(w -> 0, V) = V^2 Q_1: A_2 + Re C(0) A_4 of Eq. T8.2."""
        return self.terms[2] + _steady_theodorsen(self.kind) * self.terms[4]

    def matrix(self, omega: np.ndarray, speed: float) -> np.ndarray:
        """Generalised aerodynamic force matrices Q (len(omega), r, r): forces = Q x."""
        coef = self.coefficients(omega, speed)
        r = self._blocks.shape[-1]
        flat = self._blocks.reshape(12, r * r)
        return (coef.reshape(-1, 12) @ flat).reshape(-1, r, r)

    @staticmethod
    def kernel(aeros: list[UnsteadyAero]) -> Kernel:
        """The scalars of Eq. T8.3 for a stack of cases (the flutter solver's lanes):
        psi_j = Re phi_j + (p / w) Im phi_j for phi = (-w^2, i w V, V^2, i w V C, V^2 C)
        of Eq. T8.2 and their derivatives, with each case's Theodorsen function
        (compiled: ``_pk.c``, as :func:`theodorsen_derivative`; imported here, so that
        the static and vibration analyses do not need the compiled part)."""
        from .compiled import kernel

        return kernel("strip", [a.kind == "rational" for a in aeros], np.ravel(_RATIONAL))


def aerodynamics(gal: Galerkin, basis: np.ndarray) -> UnsteadyAero | DLMAero:
    """The case's harmonic aerodynamics in the reduced ``basis`` (``aero.unsteady``):
    strip theory (:class:`UnsteadyAero`) or the doublet lattice (:class:`dlm.DLMAero`)."""
    if gal.case.aero.unsteady == "dlm":
        from . import dlm  # as in static_aero

        return dlm.DLMAero(gal, basis)
    return UnsteadyAero(gal, basis)

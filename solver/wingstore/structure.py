"""The wing/store structural model: equivalent plate, Galerkin fields, stiffness and mass.

The reduced eighth-order plate-beam of the paper (Eqs. 1-17) in the fields
f2 (called ``psi`` here), g2, theta and h, with the reference axis on the
elastic axis (x0 = 0).  R = 0 is the Kirchhoff limit, imposed exactly as
f2 = -h', g2 = theta' (paper, after Eq. 4f).  Derivations:
docs/theory.md, sections 2-5.
"""

from __future__ import annotations

import functools
import itertools
import math
import threading
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np

from .basis import gauss_points, trial_functions
from .case import Case, Store, Wing

__all__ = ["EquivalentPlate", "Galerkin", "equivalent_plate", "warping_stiffness"]

#: Names of the physical quantities a :class:`Galerkin` maps the unknowns onto.
QUANTITIES = ("h", "dh", "d2h", "theta", "dtheta", "d2theta", "psi", "dpsi", "g", "dg")


@dataclass(frozen=True)
class EquivalentPlate:
    """Stiffness quantities of the equivalent plate behind a wing's beam data (SI).

    See docs/theory.md, section 3.  ``bending_shear`` and ``warping_shear``
    are ``inf`` in the Kirchhoff limit R = 0.
    """

    thickness: float  # t, m
    youngs_modulus: float  # E, Pa
    inplane_shear_modulus: float  # G12, Pa, chosen so that the plate has the wing's GJ
    transverse_shear_modulus: float  # G' = E / R, Pa
    bending: float  # EI = Q22 t^3 c / 12, N m^2
    torsion: float  # GJ = 4 G12 t^3 c / 12, N m^2
    warping: float  # E Gamma (0 without warping restraint), N m^4: warping_stiffness()
    bending_shear: float  # G' t c, N
    warping_shear: float  # G' t c^3 / 12, N m^2


#: Width and depth of the closed box behind ``warping_stiffness: box``, in chords: the
#: spars of a wing box stand at about 15 % and 65 % of the chord of a wing about 10 %
#: thick (docs/theory.md section 3).  Fixed, so that the equivalent plate's thickness
#: enters only the shear stiffnesses, as R (t/c)^2.
BOX_WIDTH, BOX_DEPTH = 0.5, 0.1


def warping_stiffness(wing: Wing) -> float:
    """E Gamma (N m^4) of ``wing.warping_stiffness``: a number as given, or by name

    - ``"plate"``: the solid equivalent plate, E Gamma = EI c^2 / 12 (theory.md Eq. T3.1);
    - ``"box"``: a closed box of uniform wall, width w = BOX_WIDTH c and depth
      d = BOX_DEPTH c, E Gamma = GJ (E/G) (w - d)^2 / 48 with E/G = 2 (1 + nu)
      (theory.md Eq. T3.2).

    Examples
    --------
    >>> from wingstore import goland_case
    >>> round(warping_stiffness(goland_case().wing) / 1e4, 3)  # box
    2.861
    >>> round(warping_stiffness(goland_case(warping_stiffness="plate").wing) / 1e6, 3)
    2.723
    """
    value = wing.warping_stiffness
    if value == "plate":
        return wing.bending_stiffness * wing.chord**2 / 12.0
    if value == "box":
        width, depth = BOX_WIDTH * wing.chord, BOX_DEPTH * wing.chord
        return (wing.torsion_stiffness * 2.0 * (1.0 + wing.poisson_ratio)
                * (width - depth) ** 2 / 48.0)
    return float(value)


def equivalent_plate(wing: Wing) -> EquivalentPlate:
    """Map a wing's beam data onto the plate model's stiffness quantities.

    A homogeneous transversely isotropic plate of thickness t = (t/c) c and
    chord c, centred on the elastic axis (docs/theory.md, section 3).

    Examples
    --------
    >>> from wingstore import goland_case
    >>> p = equivalent_plate(goland_case().wing)
    >>> round(p.bending / goland_case().wing.bending_stiffness, 12)
    1.0
    """
    c = wing.chord
    t = wing.plate_thickness_ratio * c
    nu = wing.poisson_ratio
    q22 = 12.0 * wing.bending_stiffness / (c * t**3)  # E / (1 - nu^2), Eq. (16a)
    e = q22 * (1.0 - nu**2)
    g12 = 3.0 * wing.torsion_stiffness / (c * t**3)
    g_t = math.inf if wing.shear_ratio == 0 else e / wing.shear_ratio
    return EquivalentPlate(
        thickness=t,
        youngs_modulus=e,
        inplane_shear_modulus=g12,
        transverse_shear_modulus=g_t,
        bending=wing.bending_stiffness,
        torsion=wing.torsion_stiffness,
        warping=warping_stiffness(wing) if wing.warping else 0.0,
        bending_shear=g_t * t * c,
        warping_shear=g_t * t * c**3 / 12.0,
    )


#: Stores closer than this (in eta) to the root or the tip get no kink functions: there
#: the kink lies at a boundary (clamped root, free tip) and is no singularity, and near
#: it the kink functions become nearly polynomial (ill-conditioned).
KINK_MARGIN = 0.02
#: Relative Gram eigenvalue below which a direction of a field's enriched basis is dropped.
ORTHONORMAL_FLOOR = 1e-12


def store_kinks(case: Case) -> np.ndarray:
    """The distinct interior stations eta_s of the wing stores, ascending."""
    at = sorted({s.position for s in case.stores
                 if KINK_MARGIN <= s.position <= 1.0 - KINK_MARGIN})
    return np.array(at, dtype=float)


def _kink_powers(kirchhoff: bool, warping: bool, name: str) -> tuple[int, ...]:
    """Powers p of the kink functions (eta - eta_s)_+^p of a field: from the order m of
    its highest derivative in the strain energy (a jump in the m-th derivative still has
    finite energy) on.  A store's force and moment make the m-th and (m+1)-th derivatives
    jump; with warping restraint the jump spreads over a layer of width sqrt(E Gamma/GJ),
    which two more powers resolve (docs/theory.md section 4)."""
    if kirchhoff:
        m = {"h": 2, "theta": 2 if warping else 1}[name]
    else:
        m = 0 if name == "g" and not warping else 1
    return tuple(range(m, m + (4 if warping and name in ("theta", "g") else 2)))


def _layer_width(wing: Wing, plate: EquivalentPlate) -> float:
    """1 / kappa = sqrt(E Gamma / GJ) / l, the width in eta of the warping restraint's root
    boundary layer (0: no warping restraint)."""
    if not (wing.warping and plate.warping > 0):
        return 0.0
    return math.sqrt(plate.warping / plate.torsion) / wing.semispan


def _root_layer(width: float, name: str, eta: np.ndarray) -> list[np.ndarray]:
    """With warping restraint (a layer ``width`` > 0): the root boundary layer of Vlasov's
    torsion, decaying like exp(-kappa eta), kappa = l sqrt(GJ / E Gamma) (docs/theory.md
    Eq. T3.3), as one more trial function of theta (value and slope 0 at the root) and of
    g2 (value 0).  The quadrature is graded into the layer (widths 2^k / kappa), so its
    integrals are exact to rounding."""
    if not width or name not in ("theta", "g"):
        return []
    kappa = 1.0 / width
    e = np.exp(-kappa * eta)
    if name == "theta":
        rows = [e - 1.0 + kappa * eta, kappa * (1.0 - e), kappa**2 * e]
    else:
        rows = [1.0 - e, kappa * e, -(kappa**2) * e]
    return [np.stack(rows)[:, :, None]]


def _kink(eta: np.ndarray, at: float, p: int) -> np.ndarray:
    """(eta - at)_+^p and its first two derivatives, (3, len(eta), 1); the delta of a
    derivative's jump is not included (it carries no strain energy in the space)."""
    x = np.maximum(eta - at, 0.0)
    on = (eta > at).astype(float)
    d = [x**p * on, p * x ** max(p - 1, 0) * on, p * (p - 1) * x ** max(p - 2, 0) * on]
    return np.stack(d)[:, :, None]


#: Bases kept (_basis), and the field maps kept per basis (_Basis.maps): cases of one basis
#: (a study over store masses, sweep, stiffnesses or the flow) share its trial functions.
BASES_KEPT = 16
MAPS_KEPT = 8


class _Basis:
    """The trial functions of every field, the quadrature and the field maps of one
    basis: n terms, the root conditions (Kirchhoff or not, warping restraint or not), the
    store stations and the warping layer's width.  Nothing else of a case enters them, so
    the cases of one basis share one (_basis); its arrays are read-only."""

    def __init__(self, n: int, kirchhoff: bool, warping: bool, kinks: tuple[float, ...],
                 layer: float):
        self.n, self.kirchhoff, self.warping, self.kinks, self.layer = (
            n, kirchhoff, warping, kinks, layer)
        # Root conditions (13a-e): k = number of vanishing root derivatives.
        if kirchhoff:
            # f2(0) = 0 is h'(0) = 0; g2(0) = 0 (warping restraint) is theta'(0) = 0.
            self.fields = {"theta": 2 if warping else 1, "h": 2}
        else:
            self.fields = {"psi": 1, "g": 1 if warping else 0, "theta": 1, "h": 1}
        # composite Gauss rule, split at the stores (exact for the piecewise polynomials)
        # and graded into the warping root layer (whose exponential it must resolve)
        graded = layer * 2.0 ** np.arange(0, 60) if layer else np.array([])
        edges = np.unique(np.concatenate([[0.0, 1.0], kinks, graded[graded < 1.0]]))
        x, wt = gauss_points(n + 4)
        self.quad_eta = _frozen(np.concatenate([a + (b - a) * x
                                                for a, b in itertools.pairwise(edges)]))
        self.quad_w = _frozen(np.concatenate([(b - a) * wt
                                              for a, b in itertools.pairwise(edges)]))
        self._quad_raw = self._raw_trials(self.quad_eta)  # the maps at the quadrature reuse it
        self.orthonormal = {name: self._orthonormalize(self._quad_raw[name])
                            for name in self.fields}
        self.counts = {name: n if t is None else t.shape[1]
                       for name, t in self.orthonormal.items()}
        self.size = sum(self.counts.values())
        self._maps: dict[tuple[float, bytes], dict[str, np.ndarray]] = {}
        self._products: dict[float, dict[tuple[str, str], np.ndarray]] = {}
        self._lock = threading.Lock()  # cases of one basis may be built in several threads

    def block(self, name: str) -> slice:
        """Slice of the unknown vector holding the amplitudes of field ``name``."""
        start = 0
        for field, count in self.counts.items():
            if field == name:
                return slice(start, start + count)
            start += count
        raise KeyError(name)

    def _raw_trials(self, eta: np.ndarray) -> dict[str, np.ndarray]:
        """Each field's n integrated Legendre polynomials, the root-layer function of
        warping restraint and the kink functions (eta - eta_s)_+^p of every store station
        eta_s, with two eta-derivatives: (3, len(eta), count); the Legendre table and the
        kink functions computed once for all fields."""
        vander = np.polynomial.legendre.legvander(2.0 * eta - 1.0,
                                                  self.n + max(self.fields.values()) - 1)
        kinks: dict[tuple[float, int], np.ndarray] = {}
        out = {}
        for name, clamp in self.fields.items():
            extra = _root_layer(self.layer, name, eta)
            for at in self.kinks:
                for p in _kink_powers(self.kirchhoff, self.warping, name):
                    if (at, p) not in kinks:
                        kinks[at, p] = _kink(eta, at, p)
                    extra.append(kinks[at, p])
            phi = trial_functions(self.n, clamp, eta, vander)
            out[name] = np.concatenate([phi, *extra], axis=2) if extra else phi
        return out

    def _orthonormalize(self, phi: np.ndarray) -> np.ndarray | None:
        """With extra functions: the map of a field's functions ``phi`` at the quadrature
        (:meth:`_raw_trials`) onto an orthonormal basis of the same space in the
        H^2 product int (f g + f' g' + f'' g'') deta, directions with less than
        ORTHONORMAL_FLOOR of the largest Gram eigenvalue dropped (a kink close to a
        polynomial).  Without: None (the Legendre basis is well conditioned as it is)."""
        if phi.shape[2] == self.n:
            return None
        flat = phi.reshape(-1, phi.shape[2])  # (3 points, functions)
        gram = (phi * self.quad_w[:, None]).reshape(flat.shape).T @ flat
        lam, vec = np.linalg.eigh(gram)
        keep = lam > ORTHONORMAL_FLOOR * lam.max()
        return _frozen(vec[:, keep] / np.sqrt(lam[keep]))

    def trial(self, name: str, eta: np.ndarray) -> np.ndarray:
        """Field ``name``'s trial functions and two eta-derivatives, (3, len(eta), count)
        (docs/theory.md section 4)."""
        return self._trials(np.atleast_1d(np.asarray(eta, dtype=float)))[name]

    def _trials(self, eta: np.ndarray) -> dict[str, np.ndarray]:
        """:meth:`trial` of every field at eta."""
        raw = self._quad_raw if eta is self.quad_eta else self._raw_trials(eta)
        return {name: phi if (t := self.orthonormal[name]) is None else phi @ t
                for name, phi in raw.items()}

    def maps(self, eta: np.ndarray, semispan: float) -> dict[str, np.ndarray]:
        """:meth:`Galerkin.at` of a wing of this basis and ``semispan`` (read-only; the
        last MAPS_KEPT are kept)."""
        eta = np.atleast_1d(np.asarray(eta, dtype=float))
        with self._lock:
            return _kept(self._maps, (semispan, eta.tobytes()),
                         lambda: self._compute_maps(eta, semispan))

    def product(self, semispan: float, a: str, b: str) -> np.ndarray:
        """The span integral of a^T b of quantities a and b (dx2, m) of a wing of this basis
        and ``semispan``: what :meth:`Galerkin.integral` sums (read-only; those of the last
        MAPS_KEPT semispans are kept)."""
        kept = self._products.get(semispan, {})  # a dict's reads need no lock
        if (a, b) in kept:
            return kept[a, b]
        fields = self.maps(self.quad_eta, semispan)
        with self._lock:
            return _kept(_kept(self._products, semispan, dict), (a, b), lambda: _frozen(
                (fields[a].T * (self.quad_w * semispan)) @ fields[b]), limit=None)

    def _compute_maps(self, eta: np.ndarray, lsp: float) -> dict[str, np.ndarray]:
        zero = np.zeros((eta.size, self.size))
        out = {q: zero.copy() for q in QUANTITIES}
        for name, phi in self._trials(eta).items():
            scale = {"h": lsp, "g": 1.0 / lsp}.get(name, 1.0)
            sl = self.block(name)
            value, slope, curvature = (scale * phi[d] / lsp**d for d in range(3))
            if name == "h":
                out["h"][:, sl], out["dh"][:, sl], out["d2h"][:, sl] = value, slope, curvature
                if self.kirchhoff:  # f2 = -h'
                    out["psi"][:, sl], out["dpsi"][:, sl] = -slope, -curvature
            elif name == "theta":
                out["theta"][:, sl], out["dtheta"][:, sl] = value, slope
                out["d2theta"][:, sl] = curvature
                if self.kirchhoff:  # g2 = theta'
                    out["g"][:, sl], out["dg"][:, sl] = slope, curvature
            else:
                out[name][:, sl], out["d" + name][:, sl] = value, slope
        return {q: _frozen(a) for q, a in out.items()}


def _kept(cache: dict, key: Any, make: Callable[[], Any], limit: int | None = MAPS_KEPT
          ) -> Any:
    """``cache[key]``, made by ``make()`` the first time, the oldest entry dropped when
    ``limit`` are kept (the caller holds the basis's lock)."""
    if key not in cache:
        if limit is not None and len(cache) >= limit:
            del cache[next(iter(cache))]
        cache[key] = make()
    return cache[key]


def _frozen(a: np.ndarray) -> np.ndarray:
    a.flags.writeable = False
    return a


@functools.lru_cache(maxsize=BASES_KEPT)
def _basis(n: int, kirchhoff: bool, warping: bool, kinks: tuple[float, ...],
           layer: float) -> _Basis:
    return _Basis(n, kirchhoff, warping, kinks, layer)


class Galerkin:
    """Extended-Galerkin discretisation of a case: n trial functions per field.

    The unknown vector holds the modal amplitudes of the independent fields,
    ``[T, H]`` in the Kirchhoff limit and ``[F, G, T, H]`` otherwise (paper,
    Eq. 17).  :meth:`at` maps it onto every physical quantity at given span
    stations, so that stiffness, mass, store and aerodynamic terms are all
    assembled by the same few lines.  The trial functions are those of the case's
    basis (:class:`_Basis`), shared with every case of the same basis.

    ``terms`` overrides ``case.solver.terms``.  ``smooth=True`` leaves out the kink
    functions at the stores: for problems whose solution has no singularity there
    (divergence, where the stores enter neither matrix).

    Examples
    --------
    >>> from wingstore import goland_case
    >>> gal = Galerkin(goland_case())
    >>> gal.size
    14
    """

    def __init__(self, case: Case, terms: int | None = None, smooth: bool = False):
        self.case = case
        self.n = case.solver.terms if terms is None else terms
        self.kirchhoff = case.wing.shear_ratio == 0
        self.plate = equivalent_plate(case.wing)
        kinks = () if smooth else tuple(store_kinks(case).tolist())
        self.basis = _basis(self.n, self.kirchhoff, case.wing.warping, kinks,
                            _layer_width(case.wing, self.plate))
        self.fields, self.counts, self.size = (self.basis.fields, self.basis.counts,
                                               self.basis.size)

    def block(self, name: str) -> slice:
        """Slice of the unknown vector holding the amplitudes of field ``name``."""
        return self.basis.block(name)

    def trial(self, name: str, eta: np.ndarray) -> np.ndarray:
        """Field ``name``'s trial functions and two eta-derivatives, (3, len(eta), count)
        (docs/theory.md section 4)."""
        return self.basis.trial(name, eta)

    def at(self, eta: np.ndarray) -> dict[str, np.ndarray]:
        """Matrices (len(eta), size) mapping the unknowns onto each quantity of QUANTITIES
        (read-only).

        Units: h in m (the amplitudes of h are scaled by l), angles in rad,
        g2 in rad/m, derivatives with respect to x2 in 1/m.
        """
        return self.basis.maps(eta, self.case.wing.semispan)

    @cached_property
    def quadrature(self) -> tuple[dict[str, np.ndarray], np.ndarray]:
        """Field maps at the Gauss points and the weights of dx2 (m)."""
        return self.at(self.basis.quad_eta), self.basis.quad_w * self.case.wing.semispan

    def integral(self, pairs: list[tuple[float, str, str]]) -> np.ndarray:
        """Sum over (coefficient, a, b) of the span integral of coefficient * a^T b (the
        basis's products, shared by the cases of one basis and semispan)."""
        out = np.zeros((self.size, self.size))
        for coef, a, b in pairs:
            out += coef * self.basis.product(self.case.wing.semispan, a, b)
        return out

    @cached_property
    def stiffness(self) -> np.ndarray:
        """Strain-energy matrix (docs/theory.md, Eq. T3.4), symmetric positive definite."""
        p = self.plate
        terms = [(p.bending, "dpsi", "dpsi"), (p.warping, "dg", "dg")]
        # (GJ/4)(theta' + g2)^2 = (GJ/4)(theta'^2 + 2 theta' g2 + g2^2)
        terms += [(p.torsion / 4, "dtheta", "dtheta"), (p.torsion / 4, "g", "g"),
                  (p.torsion / 4, "dtheta", "g"), (p.torsion / 4, "g", "dtheta")]
        if not self.kirchhoff:
            for s, a, b, sign in ((p.bending_shear, "psi", "dh", 1.0),
                                  (p.warping_shear, "g", "dtheta", -1.0)):
                terms += [(s, a, a), (s, b, b), (sign * s, a, b), (sign * s, b, a)]
        return self.integral(terms)

    @cached_property
    def bending_stiffness(self) -> np.ndarray:
        """The bending part of :attr:`stiffness`: EI f2'^2 and the bending shear
        S_b (f2 + h')^2 of docs/theory.md Eq. T2.2."""
        p = self.plate
        k_bend = self.integral([(p.bending, "dpsi", "dpsi")])
        if not self.kirchhoff:
            k_bend = k_bend + self.integral([(p.bending_shear, a, b) for a in ("psi", "dh")
                                             for b in ("psi", "dh")])
        return k_bend

    def store_maps(self, store: Store) -> tuple[np.ndarray, np.ndarray]:
        """Rows mapping the unknowns onto a store's heave at its c.g. and its pitch.

        Store pitch in the stream direction alpha = theta cos L + f2 sin L;
        c.g. heave w = h - E alpha (docs/theory.md, Eq. T5.1).  ``wing.store_pitch:
        eq7`` takes the sign of f2 sin L that the paper's Eq. (7c) prints instead.
        """
        lam = math.radians(self.case.wing.sweep)
        sign = 1.0 if self.case.wing.store_pitch == "consistent" else -1.0
        q = self.at(np.array([store.position]))
        alpha = math.cos(lam) * q["theta"][0] + sign * math.sin(lam) * q["psi"][0]
        heave = q["h"][0] - store.offset * self.case.wing.chord * alpha
        return heave, alpha

    @cached_property
    def mass(self) -> np.ndarray:
        """Kinetic-energy matrix of wing and stores (docs/theory.md, Eqs. T5.2-T5.3)."""
        w = self.case.wing
        d = w.mass_offset
        out = self.integral([(w.mass, "h", "h"), (-w.mass * d, "h", "theta"),
                             (-w.mass * d, "theta", "h"), (w.pitch_inertia, "theta", "theta")])
        for store in self.case.all_stores:
            m_s = store.mass_ratio * w.mass * w.semispan
            k_s = store.gyration * w.chord
            heave, alpha = self.store_maps(store)
            out += m_s * (np.outer(heave, heave) + k_s**2 * np.outer(alpha, alpha))
        return out

    @cached_property
    def store_weight(self) -> np.ndarray:
        """Generalised forces of the store weights (the m g terms of Eqs. 12 and 15)."""
        w = self.case.wing
        out = np.zeros(self.size)
        for store in self.case.all_stores:
            heave, _ = self.store_maps(store)
            out -= store.mass_ratio * w.mass * w.semispan * self.case.flow.gravity * heave
        return out

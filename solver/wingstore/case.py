"""One validated description of a wing/store configuration (a *case*).

A case is a YAML file or the equivalent nested ``dict``.  Every value is
checked for type, finiteness and physical range; unknown keys are
rejected with a did-you-mean.  Problems raise :class:`CaseError`, whose
message is one line naming the key path, the value and the allowed range.
The keys and their meaning are listed in ``docs/case.md``.
"""

from __future__ import annotations

import difflib
import math
import numbers
import os
import re
import reprlib
import stat
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Literal, get_args

import yaml

__all__ = ["Aero", "Case", "CaseError", "Flow", "Solver", "Static", "Store", "Wing", "load_case"]


class CaseError(ValueError):
    """A case (or a value given for one of its keys) is invalid.

    The message is a single line: ``<key path> = <value>: <what is allowed>``.
    """


# --------------------------------------------------------------------- spec
@dataclass(frozen=True)
class _Num:
    """A real number in a range; ``lo_open``/``hi_open`` make the ends exclusive.

    Every rule carries its ``default`` (None: the key is required), its ``unit`` (UDUNITS,
    as in the data's attributes), the ``symbol`` of the figures and a one-line ``doc``:
    the one place these facts are stated (docs/case.md is generated from them).
    """

    lo: float
    hi: float
    lo_open: bool = False
    hi_open: bool = False
    integer: bool = False
    default: Any = None
    unit: str = "1"
    symbol: str = ""
    doc: str = ""

    def describe(self) -> str:
        left = "(" if self.lo_open else "["
        right = ")" if self.hi_open else "]"
        kind = "an integer" if self.integer else "a number"
        return f"{kind} in {left}{_fmt(self.lo)}, {_fmt(self.hi)}{right}"

    def check(self, path: str, value: Any) -> float | int:
        # numbers.Real admits numpy scalars; bool (and numpy's bool) are not numbers here.
        # A float needs neither test (a study checks some 20 values a point).
        if type(value) is not float and (isinstance(value, bool) or type(
                value).__name__ == "bool" or not isinstance(value, numbers.Real)):
            raise CaseError(f"{path} = {_show(value)}: must be {self.describe()}")
        try:
            number = float(value)
        except OverflowError:
            raise CaseError(f"{path} = {_show(value)}: must be {self.describe()}") from None
        if not math.isfinite(number):
            raise CaseError(f"{path} = {_show(value)}: must be finite, {self.describe()}")
        if self.integer and not number.is_integer():
            raise CaseError(f"{path} = {_show(value)}: must be {self.describe()}")
        value = number
        below = value < self.lo or (self.lo_open and value == self.lo)
        above = value > self.hi or (self.hi_open and value == self.hi)
        if below or above:
            raise CaseError(f"{path} = {_show(value)}: must be {self.describe()}")
        return int(value) if self.integer else float(value)


@dataclass(frozen=True)
class _Bool:
    default: Any = None
    unit: str = "1"
    symbol: str = ""
    doc: str = ""

    def describe(self) -> str:
        return "true or false"

    def check(self, path: str, value: Any) -> bool:
        if not isinstance(value, bool):
            raise CaseError(f"{path} = {_show(value)}: must be true or false")
        return value


@dataclass(frozen=True)
class _Choice:
    """One of a set of words, or (when ``number`` is given) a number in that range."""

    words: tuple[str, ...]
    number: _Num | None = None
    default: Any = None
    unit: str = "1"
    symbol: str = ""
    doc: str = ""
    renamed: Mapping[str, str] = field(default_factory=dict)  # old word -> what to say

    def describe(self) -> str:
        words = " or ".join(f'"{w}"' for w in self.words)
        return words + (f" or {self.number.describe()}" if self.number else "")

    def check(self, path: str, value: Any) -> str | float:
        if isinstance(value, str):
            if value in self.words:
                return value
            if value in self.renamed:
                raise CaseError(f"{path} = {_show(value)}: {self.renamed[value]}; must be "
                                f"{self.describe()}")
            hint = difflib.get_close_matches(value, self.words, n=1)
            extra = f" (did you mean {hint[0]!r}?)" if hint else ""
            raise CaseError(f"{path} = {_show(value)}: must be {self.describe()}{extra}")
        if self.number is not None:
            try:
                return self.number.check(path, value)
            except CaseError:
                pass
        raise CaseError(f"{path} = {_show(value)}: must be {self.describe()}")


# The words of the string options (xarray core/types.py style): annotations and checks.
WarpingStiffness = Literal["box", "plate"]
StorePitch = Literal["consistent", "eq7"]
LiftSlope = Literal["finite-span"]
TheodorsenKind = Literal["exact", "rational"]
StripTheory = Literal["bcg", "bcg-no-moment", "circulatory", "full"]
Unsteady = Literal["strip", "dlm"]

_BIG = 1e13  # upper bound for stiffness-like data: far beyond any aircraft wing

_WING: dict[str, Any] = {
    "semispan": _Num(0.0, 1e3, lo_open=True, unit="m", symbol="l",
                     doc="length of the wing along the elastic axis"),
    "chord": _Num(0.0, 1e2, lo_open=True, unit="m", symbol="c",
                  doc="chord normal to the elastic axis"),
    "elastic_axis": _Num(0.0, 1.0, symbol="x_EA/c", doc="position of the elastic axis, "
                         "fraction of the chord aft of the leading edge"),
    "mass_axis": _Num(0.0, 1.0, symbol="x_CG/c", doc="position of the sectional centre of "
                      "mass, fraction of the chord aft of the leading edge"),
    "mass": _Num(0.0, 1e6, lo_open=True, unit="kg m-1", symbol="m",
                 doc="wing mass per unit length"),
    "pitch_inertia": _Num(0.0, 1e7, lo_open=True, unit="kg m", symbol="I_α",
                          doc="sectional mass moment of inertia about the elastic axis, per "
                          "unit length; must exceed mass * ((mass_axis - elastic_axis) * "
                          "chord)^2"),
    "bending_stiffness": _Num(0.0, _BIG, lo_open=True, unit="N m2", symbol="EI",
                              doc="bending stiffness"),
    "torsion_stiffness": _Num(0.0, _BIG, lo_open=True, unit="N m2", symbol="GJ",
                              doc="St Venant torsional stiffness"),
    "shear_ratio": _Num(0.0, 1e4, default=0.0, symbol="R", doc="R = E/G', transverse-shear "
                        "flexibility; 0 is the Kirchhoff limit (rigid in transverse shear); "
                        "0 or >= 0.01"),
    "warping": _Bool(default=False, doc="warping restraint (inhibition) at the root"),
    # docs/theory.md section 3: the closed box (default), the solid plate, or a number.
    "warping_stiffness": _Choice(get_args(WarpingStiffness), _Num(0.0, _BIG),
                                 default="box", unit="N m4", symbol="EΓ",
                                 doc="warping stiffness E Gamma, used with warping restraint: "
                                 "'box' a closed box of width c/2 and depth c/10, 'plate' the "
                                 "solid equivalent plate EI c^2/12, or a number"),
    "sweep": _Num(-90.0, 90.0, lo_open=True, hi_open=True, default=0.0, unit="degree",
                  symbol="Λ", doc="sweep angle of the elastic axis, positive aft"),
    # docs/theory.md Eq. T5.1 (consistent with Eq. 19), or the sign of the paper's Eq. 7c.
    "store_pitch": _Choice(get_args(StorePitch), default="consistent",
                           doc="a store's streamwise pitch: 'consistent' theta cos L + f2 "
                           "sin L (agrees with Eq. 19), 'eq7' theta cos L - f2 sin L as the "
                           "paper's Eq. 7c prints it"),
    # t/c >= 0.01 and R = 0 or R >= MIN_SHEAR_RATIO: G' t ~ E t / R grows without bound
    # as R (t/c)^2 -> 0 and swamps the bending terms (ill-conditioned; Kirchhoff is R = 0).
    "plate_thickness_ratio": _Num(0.01, 0.5, default=0.1, symbol="t/c",
                                  doc="thickness ratio of the equivalent plate; R enters "
                                  "as R (t/c)^2"),
    "poisson_ratio": _Num(0.0, 0.5, hi_open=True, default=0.3, symbol="ν",
                          doc="Poisson's ratio of the equivalent plate"),
}
_STORE: dict[str, Any] = {
    "mass_ratio": _Num(0.0, 1000.0, symbol="μ", doc="store mass / (wing mass per length * "
                       "semispan)"),
    "position": _Num(0.0, 1.0, symbol="η", doc="spanwise station of the attachment x2/l"),
    "offset": _Num(-5.0, 5.0, default=0.0, symbol="ξ", doc="centre of gravity aft of the "
                   "elastic axis, in chords, in the stream direction"),
    "gyration": _Num(0.0, 5.0, default=0.0, symbol="K/c", doc="radius of gyration about the "
                     "store's own centre of gravity, in chords"),
}
_TIP_STORE = {k: v for k, v in _STORE.items() if k != "position"}
_FLOW: dict[str, Any] = {
    "density": _Num(0.0, 100.0, lo_open=True, default=1.225, unit="kg m-3", symbol="ρ",
                    doc="air density"),
    "gravity": _Num(0.0, 100.0, default=9.80665, unit="m s-2", symbol="g",
                    doc="acceleration of gravity on the store weights (0: no weights)"),
    # subsonic: panelaero's DLM kernel (Prandtl-Glauert in its VLM part) is for Ma < 1
    "mach": _Num(0.0, 0.95, default=0.0, symbol="Ma", doc="flight Mach number, "
                 "aero.unsteady: dlm only (strip theory is incompressible: 0)"),
}
_AERO: dict[str, Any] = {
    # docs/theory.md sections 7 and 7b; one switch for flutter, V-g, static and divergence
    "unsteady": _Choice(get_args(Unsteady), default="strip", doc="aerodynamic model of "
                        "every analysis: 'strip' strip theory (flutter, V-g: Theodorsen, "
                        "docs/theory.md section 7; static, divergence: Eq. 18), 'dlm' the "
                        "doublet-lattice method (panelaero) and its steady vortex-lattice "
                        "limit for the static problems (docs/theory.md section 7b)"),
    "lift_slope": _Choice(get_args(LiftSlope), _Num(0.0, 10.0, lo_open=True),
                          default="finite-span", unit="rad-1", symbol="a_0",
                          doc="static lift-curve slope: 'finite-span' is the paper's Eq. 18, "
                          "2 pi AR / (AR + 4 cos L); strip only"),
    "aerodynamic_centre": _Num(0.0, 1.0, default=0.25, symbol="x_ac/c",
                               doc="static aerodynamic centre, fraction of the chord aft of "
                               "the leading edge; strip only"),
    "theodorsen": _Choice(get_args(TheodorsenKind), default="exact", doc="Theodorsen "
                          "function: 'exact' (Hankel functions) or 'rational' (Eq. 23); "
                          "strip only"),
    "strip_theory": _Choice(get_args(StripTheory), default="bcg", doc="swept strip-theory "
                            "form (docs/theory.md section 7); strip only",
                            renamed={"bah": "'bah' (before 0.2) is now 'bcg-no-moment'; "
                                     "'bcg' is the Barmby-Cunningham-Garrick form"}),
    # 8 x 24 (box aspect ratio 1.1 on the Goland wing): the mesh convergence study of
    # docs/validation.md section 12 (0.9 % below 16 x 48 in V_F)
    "panels_chordwise": _Num(1, 64, integer=True, default=8, symbol="N_c", doc="dlm: "
                             "equal boxes along the chord of the half wing's lattice"),
    "panels_spanwise": _Num(1, 256, integer=True, default=24, symbol="N_s", doc="dlm: "
                            "strips along the half wing's span, equal in the spanwise "
                            "coordinate normal to the stream"),
    "structural_damping": _Num(0.0, 1.0, default=0.0, symbol="g_s",
                               doc="structural damping coefficient"),
}
_STATIC: dict[str, Any] = {"rigid_angle": _Num(-30.0, 30.0, default=1.0, unit="degree",
                                               symbol="θ_0", doc="rigid angle of attack of "
                                               "Eq. 19")}
_SOLVER: dict[str, Any] = {"terms": _Num(1, 30, integer=True, default=7, symbol="n",
                                         doc="Galerkin trial functions per field")}

_SECTIONS: dict[str, Any] = {
    "wing": _WING,
    "stores": [_STORE],
    "tip_store": _TIP_STORE,
    "flow": _FLOW,
    "aero": _AERO,
    "static": _STATIC,
    "solver": _SOLVER,
}
_OPTIONAL_SECTIONS = {"stores", "tip_store", "flow", "aero", "static", "solver"}


def _fmt(x: float) -> str:
    return f"{x:g}"


_REPR = reprlib.Repr()  # a bounded repr: a huge value (YAML aliases of aliases) stays quick
_REPR.maxlevel, _REPR.maxlist, _REPR.maxdict, _REPR.maxstring = 3, 8, 8, 80


def _show(value: Any, limit: int = 60) -> str:
    """A value as it goes into a one-line message: repr, escaped, shortened."""
    text = (repr(value) if isinstance(value, str | numbers.Number | type(None)) else
            _REPR.repr(value)).encode("ascii", "backslashreplace").decode("ascii")
    return text if len(text) <= limit else text[: limit - 3] + "..."


def did_you_mean(word: Any, allowed: Iterable[str]) -> str:
    """`` (did you mean 'x'?)`` for the closest allowed word, or nothing."""
    hint = difflib.get_close_matches(str(word), list(allowed), n=1)
    return f" (did you mean {hint[0]!r}?)" if hint else ""


def _unknown(path: str, key: Any, allowed: Mapping[str, Any]) -> CaseError:
    name = _show(key)[1:-1] if isinstance(key, str) else _show(key)
    where = f"{path}.{name}" if path else name
    return CaseError(f"{where}: unknown key{did_you_mean(key, allowed)}; "
                     f"allowed: {', '.join(allowed)}")


def _check_mapping(path: str, raw: Any, spec: Mapping[str, Any]) -> dict[str, Any]:
    if not isinstance(raw, Mapping):
        raise CaseError(f"{path} = {_show(raw)}: must be a mapping with keys {', '.join(spec)}")
    for key in raw:
        if key not in spec:
            raise _unknown(path, key, spec)
    out = {}
    for key, rule in spec.items():
        sub = f"{path}.{key}"
        if key in raw and raw[key] is not None:
            out[key] = rule.check(sub, raw[key])
        elif rule.default is None:
            raise CaseError(f"{sub}: required key is missing; must be {rule.describe()}")
        else:
            out[key] = rule.default
    return out


#: Most boxes of the half wing's doublet lattice (aero.panels_chordwise x
#: aero.panels_spanwise): a planform's table of 20 complex n x n matrices (dlm.K_GRID)
#: is 16 n^2 bytes each, 335 MB at this limit; its kernel pairs grow as 2 n N_s
#: (dlm._symmetric_aic).  The time and memory measured up to 768 boxes: docs/scaling.md.
MAX_BOXES = 1024

#: Default top of the speed range searched for flutter, m/s (wingstore.flutter and the
#: analyses' max_speed option; here, with the input's limits, so that checking a config
#: does not import the solvers).
DEFAULT_MAX_SPEED = 500.0

#: Smallest positive R = E/G'.  Below R (t/c)^2 = 1e-8 the stiffness matrix loses
#: digits (the Goland first frequency jitters by 1e-6 there, and modes() fails near
#: 1e-14); with R >= 0.01 and t/c >= 0.01 it stays >= 1e-6.  R = 0.01 already differs
#: from R = 0 by only 2e-6 in the Goland frequencies.
MIN_SHEAR_RATIO = 0.01


# ------------------------------------------------------------ typed case
@dataclass(frozen=True)
class Wing:
    """Beam data of the clean wing (SI units; angles in degrees)."""

    semispan: float
    chord: float
    elastic_axis: float
    mass_axis: float
    mass: float
    pitch_inertia: float
    bending_stiffness: float
    torsion_stiffness: float
    shear_ratio: float = 0.0
    warping: bool = False
    warping_stiffness: WarpingStiffness | float = "box"
    sweep: float = 0.0
    store_pitch: StorePitch = "consistent"
    plate_thickness_ratio: float = 0.1
    poisson_ratio: float = 0.3

    @property
    def mass_offset(self) -> float:
        """Centre of mass aft of the elastic axis, m."""
        return (self.mass_axis - self.elastic_axis) * self.chord

    @property
    def aspect_ratio(self) -> float:
        """AR = 2 l / c, as in the paper's Eq. (18)."""
        return 2.0 * self.semispan / self.chord

    @property
    def omega_alpha(self) -> float:
        """Reference torsion frequency of lambda = V / (b w_alpha), rad/s: the uncoupled
        1st torsion frequency of the clean cantilever, (pi / 2 l) sqrt(GJ / I_alpha)
        (docs/theory.md section 10; the paper does not define w_alpha)."""
        return math.pi / (2.0 * self.semispan) * math.sqrt(self.torsion_stiffness
                                                          / self.pitch_inertia)


@dataclass(frozen=True)
class Store:
    """A rigid store attached at the elastic axis (``position`` = 1 for the tip store)."""

    mass_ratio: float  # mu = store mass / (wing mass per length * semispan)
    position: float  # eta = x2 / l
    offset: float = 0.0  # xi = E / c, centre of gravity aft of the elastic axis
    gyration: float = 0.0  # K / c about the store's own centre of gravity


@dataclass(frozen=True)
class Flow:
    density: float = 1.225
    gravity: float = 9.80665
    mach: float = 0.0


@dataclass(frozen=True)
class Aero:
    unsteady: Unsteady = "strip"
    lift_slope: LiftSlope | float = "finite-span"
    aerodynamic_centre: float = 0.25
    theodorsen: TheodorsenKind = "exact"
    strip_theory: StripTheory = "bcg"
    structural_damping: float = 0.0
    panels_chordwise: int = 8
    panels_spanwise: int = 24


@dataclass(frozen=True)
class Static:
    rigid_angle: float = 1.0  # theta_0, deg


@dataclass(frozen=True)
class Solver:
    terms: int = 7


@dataclass(frozen=True)
class Case:
    """A validated wing/store configuration.  Build it with :func:`load_case`."""

    wing: Wing
    stores: tuple[Store, ...] = ()
    tip_store: Store | None = None
    flow: Flow = field(default_factory=Flow)
    aero: Aero = field(default_factory=Aero)
    static: Static = field(default_factory=Static)
    solver: Solver = field(default_factory=Solver)

    @property
    def all_stores(self) -> tuple[Store, ...]:
        """Wing stores followed by the tip store (if any), the tip store at eta = 1."""
        return self.stores + ((self.tip_store,) if self.tip_store else ())

    def to_dict(self) -> dict[str, Any]:
        """The case as a plain nested dict (the YAML form, defaults filled in)."""
        out = asdict(self)
        out["stores"] = [asdict(s) for s in self.stores]
        if self.tip_store is None:
            out.pop("tip_store")
        else:
            out["tip_store"].pop("position")
        return out

    def replace(self, path: str, value: Any) -> Case:
        """A new validated case with the key at ``path`` (e.g. ``stores[0].position``) set.

        Examples
        --------
        >>> from wingstore import load_case, goland_case
        >>> goland_case().replace("wing.sweep", 20).wing.sweep
        20.0
        """
        return load_case(set_path(self.to_dict(), path, value))


def resolve_path(raw: Mapping[str, Any], path: str) -> tuple[list[str | int], Any]:
    """The canonical parts of key path ``path`` in case dict ``raw`` and its spec rule.

    Store indices are counted from 0 (``stores[-1]`` of a two-store case is
    ``stores[1]``), so two spellings of one key resolve alike.  Raises
    :class:`CaseError` when the path does not name a value of the case.

    Examples
    --------
    >>> resolve_path({"stores": [{}, {}]}, "stores[-1].position")[0]
    ['stores', 1, 'position']
    """
    node: Any = raw
    spec: Any = _SECTIONS
    parts = _split_path(path)
    for i, part in enumerate(parts):
        where = _join_path(parts[: i + 1])
        if isinstance(part, int):
            if not isinstance(spec, list):
                raise CaseError(f"{where}: {_join_path(parts[:i]) or 'the case'} is not a list")
            if not isinstance(node, list) or not -len(node) <= part < len(node):
                size = len(node) if isinstance(node, list) else 0
                raise CaseError(f"{where}: no such store; the case has {size} store(s)")
            parts[i] = part % len(node)
            spec, node = spec[0], node[part]
        else:
            if isinstance(spec, list):
                raise CaseError(f"{_join_path(parts[:i])}: is a list; name an item, "
                                f"e.g. {_join_path(parts[:i])}[0].{part}")
            if part not in spec:
                raise _unknown(_join_path(parts[:i]), part, spec)
            spec = spec[part]
            node = node.get(part) if isinstance(node, Mapping) else None
            node = ([] if isinstance(spec, list) else {}) if node is None else node
    if isinstance(spec, Mapping | list):
        raise CaseError(f"{_join_path(parts)}: names a section, not a value")
    return parts, spec


def set_path(raw: Mapping[str, Any], path: str, value: Any) -> dict[str, Any]:
    """Copy of a case dict with ``path`` (``wing.sweep``, ``stores[1].offset``) set to ``value``.

    Only the sections and lists on the path are copied (``raw`` is left as it was, and
    shares the others with the copy): a study builds every point's case so
    (:func:`put_path`), and a deep copy was most of the time of checking its points.
    Raises :class:`CaseError` when the path does not name a key of the case.

    Examples
    --------
    >>> raw = {"wing": {"sweep": 0.0}, "stores": [{"position": 0.5}]}
    >>> out = set_path(raw, "stores[0].position", 0.8)
    >>> out["stores"], raw["stores"], out["wing"] is raw["wing"]
    ([{'position': 0.8}], [{'position': 0.5}], True)
    """
    parts, _ = resolve_path(raw, path)
    return put_path(raw, parts, value)


def put_path(raw: Mapping[str, Any], parts: Sequence[str | int], value: Any) -> dict[str, Any]:
    """:func:`set_path` with the canonical parts of a path (:func:`resolve_path`'s),
    unchecked: a study resolves each axis' key once for all its points."""
    out = dict(raw)
    node: Any = out
    for part in parts[:-1]:
        child = node.get(part) if isinstance(part, str) else node[part]
        node[part] = child = {} if child is None else (
            list(child) if isinstance(child, list) else dict(child))
        node = child
    node[parts[-1]] = value
    return out


def join_path(parts: list[str | int]) -> str:
    """``['stores', 0, 'position']`` -> ``stores[0].position``."""
    return _join_path(parts)


def _split_path(path: str) -> list[str | int]:
    parts: list[str | int] = []
    for token in str(path).split("."):
        name, _, rest = token.partition("[")
        if not name:
            raise CaseError(f"{_show(str(path))}: malformed key path (an empty name)")
        parts.append(name)
        while rest:
            index, _, rest = rest.partition("]")
            try:
                parts.append(int(index))
            except ValueError:
                raise CaseError(f"{path}: malformed key path (index {index!r})") from None
            rest = rest.lstrip("[")
    return parts


def _join_path(parts: list[str | int]) -> str:
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else p)
    return out


def _validate(raw: Any) -> Case:
    if not isinstance(raw, Mapping):
        kind = "nothing (empty file)" if raw is None else type(raw).__name__
        raise CaseError(f"case = {kind}: must be a mapping with sections "
                        f"{', '.join(_SECTIONS)}")
    for key in raw:
        if key not in _SECTIONS:
            raise _unknown("", key, _SECTIONS)
    if "wing" not in raw:
        raise CaseError("wing: required section is missing")
    wing = Wing(**_check_mapping("wing", raw["wing"], _WING))
    if 0.0 < wing.shear_ratio < MIN_SHEAR_RATIO:
        raise CaseError(f"wing.shear_ratio = {_fmt(wing.shear_ratio)}: must be 0 (Kirchhoff, "
                        f"rigid in shear) or a number in [{MIN_SHEAR_RATIO:g}, 1e+04]")
    inertia_floor = wing.mass * wing.mass_offset**2
    if wing.pitch_inertia <= inertia_floor:
        raise CaseError(
            f"wing.pitch_inertia = {_fmt(wing.pitch_inertia)}: must exceed mass * "
            f"((mass_axis - elastic_axis) * chord)^2 = {_fmt(inertia_floor)} kg m^2/m"
        )
    stores_raw = [] if raw.get("stores") is None else raw["stores"]
    if not isinstance(stores_raw, list):
        raise CaseError(f"stores = {_show(stores_raw)}: must be a list of stores")
    stores = tuple(
        Store(**_check_mapping(f"stores[{i}]", s, _STORE)) for i, s in enumerate(stores_raw)
    )
    tip_raw = raw.get("tip_store")
    tip = None
    if tip_raw is not None:
        tip = Store(position=1.0, **_check_mapping("tip_store", tip_raw, _TIP_STORE))

    def section(name: str, cls: Callable[..., Any]) -> Any:
        given = raw.get(name)
        return cls(**_check_mapping(name, {} if given is None else given, _SECTIONS[name]))

    static = section("static", Static)
    if static.rigid_angle == 0.0:
        raise CaseError("static.rigid_angle = 0: must be a nonzero number in [-30, 30] "
                        "(theta_eff/theta_0 divides by it)")
    flow, aero = section("flow", Flow), section("aero", Aero)
    if aero.unsteady == "strip" and flow.mach != 0.0:
        raise CaseError(f"flow.mach = {_fmt(flow.mach)}: strip theory is incompressible; "
                        "must be 0 unless aero.unsteady is dlm")
    boxes = aero.panels_chordwise * aero.panels_spanwise
    if boxes > MAX_BOXES:
        raise CaseError(f"aero.panels_chordwise x aero.panels_spanwise = "
                        f"{aero.panels_chordwise} x {aero.panels_spanwise}: must be at most "
                        f"{MAX_BOXES} boxes on the half wing")
    return Case(
        wing=wing,
        stores=stores,
        tip_store=tip,
        flow=flow,
        aero=aero,
        static=static,
        solver=section("solver", Solver),
    )


class _SafeLoader(yaml.SafeLoader):
    """``yaml.SafeLoader`` that also reads YAML 1.2 floats such as ``9.77e6`` as numbers."""


def _mapping_without_duplicates(loader: yaml.SafeLoader, node: yaml.MappingNode) -> dict:
    seen = set()
    for key_node, _ in node.value:
        if key_node.tag == _MERGE_TAG:  # "<<: *anchor" merges a mapping; explicit keys win
            continue
        key = loader.construct_object(key_node)
        try:
            duplicate = key in seen
        except TypeError:  # a list as a key: construct_mapping refuses it (ConstructorError)
            continue
        if duplicate:
            raise CaseError(f"line {key_node.start_mark.line + 1}: duplicate key {_show(key)}")
        seen.add(key)
    return loader.construct_mapping(node)


_MERGE_TAG = "tag:yaml.org,2002:merge"


def _no_duplicates(node: yaml.Node, path: str, seen: set[int] | None = None) -> None:
    """Refuse a key given twice in one mapping, naming its key path (``wing.sweep``).

    Each node is walked once, at its first path: an alias (``*anchor``) repeats a node
    already checked, so neither a self-referring alias nor a chain of aliases (the
    "billion laughs") makes the walk loop or blow up.
    """
    seen = set() if seen is None else seen
    if id(node) in seen:
        return
    seen.add(id(node))
    if isinstance(node, yaml.MappingNode):
        keys: set[tuple[str, str]] = set()
        for key_node, value_node in node.value:
            if key_node.tag == _MERGE_TAG:
                continue
            name = key_node.value if isinstance(key_node, yaml.ScalarNode) else None
            where = f"{path}.{name}" if path else str(name)
            if name is not None:
                if (key_node.tag, name) in keys:
                    raise CaseError(f"line {key_node.start_mark.line + 1}: duplicate key "
                                    f"{_show(name)} at {_show(where)[1:-1]}; give each key once")
                keys.add((key_node.tag, name))
            _no_duplicates(value_node, where, seen)
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            _no_duplicates(item, f"{path}[{i}]", seen)


_SafeLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG,
                            _mapping_without_duplicates)
_SafeLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$"),
    list("-+0123456789."),
)


def load_case(source: str | Path | Mapping[str, Any] | Case) -> Case:
    """Load and validate a case from a YAML file path or a nested dict.

    Parameters
    ----------
    source
        Path of a YAML file, a dict with the case's sections, or a :class:`Case`.

    Returns
    -------
    Case
        The validated case with every default filled in.

    Raises
    ------
    CaseError
        One line naming the offending key path, its value and the allowed range.

    Examples
    --------
    >>> from wingstore import load_case, goland_case
    >>> raw = goland_case().to_dict()
    >>> raw["stores"] = [{"mass_ratio": 0.7, "position": 0.5}]
    >>> load_case(raw).stores[0].position
    0.5
    """
    if isinstance(source, Case):
        return source
    if isinstance(source, str | Path):
        path = Path(source)
        source = read_yaml(path, "case file")
        try:
            return _validate(source)
        except CaseError as exc:  # name the file in front of the key path
            raise CaseError(f"{path}: {exc}") from None
    return _validate(source)


#: A YAML file larger than this is refused before it is read (a case is a few hundred
#: bytes, the paper's pipeline config 20 kB).
MAX_YAML_BYTES = 2_000_000
#: Deeper nesting than this is refused (a case nests 3 levels, a config 6).
MAX_YAML_DEPTH = 50


def read_yaml(path: str | Path, what: str = "file") -> Any:
    """The content of a YAML file, read safely; problems raise a one-line :class:`CaseError`.

    The message starts with the path: a file that is not a regular file (a FIFO, a
    device), larger than MAX_YAML_BYTES, cannot be read, is not UTF-8, holds control
    characters, is not valid YAML (with the line and the parser's reason), nests deeper
    than MAX_YAML_DEPTH or gives a key twice in one mapping (with the key path).  Tags
    such as ``!!python/object`` are refused, never run.
    """
    path = Path(path)
    try:
        info = os.stat(path)
        if not stat.S_ISREG(info.st_mode):
            raise CaseError(f"{path}: not a regular file; give a YAML {what}")
        with open(path, "rb") as f:  # read no more than the limit (a file may grow)
            data = f.read(MAX_YAML_BYTES + 1)
        size = max(info.st_size, len(data))
        if size > MAX_YAML_BYTES:
            raise CaseError(f"{path}: {size} bytes; a {what} may have at most "
                            f"{MAX_YAML_BYTES}")
        text = data.decode("utf-8")
    except OSError as exc:
        raise CaseError(f"{path}: cannot read {what} ({exc.strerror})") from None
    except UnicodeDecodeError:
        raise CaseError(f"{path}: {what} is not UTF-8 text") from None
    loader = None
    try:
        loader = _SafeLoader(text)  # refuses control characters at once (ReaderError)
        node = loader.get_single_node()
        if node is not None:
            _check_depth(node, path)
            _no_duplicates(node, "")
        return None if node is None else loader.construct_document(node)
    except CaseError as exc:  # a duplicate key, too deep
        raise CaseError(f"{path}: {exc}") from None
    except yaml.YAMLError as exc:
        where = getattr(exc, "problem_mark", None)
        line = f" at line {where.line + 1}" if where else ""
        reason = ": ".join(filter(None, (getattr(exc, "context", None),
                                          getattr(exc, "problem", None))))
        if isinstance(exc, yaml.reader.ReaderError):
            char = chr(exc.character) if isinstance(exc.character, int) else exc.character
            reason = (f"the control character {char!r} at character {exc.position}; a "
                      "YAML file holds printable text only")
        reason = " ".join(reason.encode("ascii", "backslashreplace").decode("ascii").split())
        reason = f" ({reason[:157] + '...' if len(reason) > 160 else reason})" if reason else ""
        raise CaseError(f"{path}: not valid YAML{line}{reason}") from None
    except RecursionError:
        raise CaseError(f"{path}: nested too deeply; at most {MAX_YAML_DEPTH} levels") from None
    except ValueError as exc:  # a scalar the loader cannot convert: date 2024-13-01, 10**5000
        reason = " ".join(str(exc).encode("ascii", "backslashreplace").decode("ascii").split())
        raise CaseError(f"{path}: not valid YAML (a value it cannot read: {reason[:160]})"
                        ) from None
    finally:
        if loader is not None:
            loader.dispose()


def _check_depth(root: yaml.Node, path: Path) -> None:
    """Refuse nesting deeper than MAX_YAML_DEPTH, walking without recursion (each node
    once: aliases repeat nodes)."""
    stack, seen = [(root, 1)], set()
    while stack:
        node, depth = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if depth > MAX_YAML_DEPTH:
            raise CaseError(f"nested more than {MAX_YAML_DEPTH} levels deep at line "
                            f"{node.start_mark.line + 1}")
        if isinstance(node, yaml.MappingNode):
            stack += [(n, depth + 1) for pair in node.value for n in pair]
        elif isinstance(node, yaml.SequenceNode):
            stack += [(n, depth + 1) for n in node.value]


def spec_table(section: str) -> str:
    """The markdown table of a section's keys (docs/case.md is written from these): key,
    meaning, unit, default and what is allowed, each from the spec above.

    Examples
    --------
    >>> spec_table("static").splitlines()[2]
    '| `rigid_angle` | rigid angle of attack of Eq. 19 | degree | 1 | a number in [-30, 30] |'
    """
    spec = {"stores": _STORE}.get(section, _SECTIONS[section])
    rows = ["| key | meaning | unit | default | allowed |", "|---|---|---|---|---|"]
    for key, rule in spec.items():
        default = "required" if rule.default is None else (
            f"`{rule.default}`" if isinstance(rule.default, str)
            else str(rule.default).lower() if isinstance(rule.default, bool)
            else _fmt(rule.default))
        rows.append(f"| `{key}` | {rule.doc} | {rule.unit} | {default} | "
                    f"{rule.describe()} |")
    return "\n".join(rows)


#: The sections of docs/case.md's generated tables, in order.
SPEC_SECTIONS = ("wing", "stores", "tip_store", "flow", "aero", "static", "solver")

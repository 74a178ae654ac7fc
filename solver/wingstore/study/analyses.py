"""The analyses a study can run, each declared once: its options (default, check,
meaning), its outputs (dimensions, units, long name) and the function that evaluates one
point.  The study machinery, the NaN row of a failed point, the data's attributes, the
config schema's enum and docs/config tables are all derived from :data:`ANALYSES`.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from importlib import import_module
from types import ModuleType
from typing import Any

import numpy as np

from ..case import DEFAULT_MAX_SPEED, Case, CaseError

__all__ = ["ANALYSES", "DIMS", "STATUS", "Analysis", "Option", "Output", "axis_values"]

#: Values of every dataset's ``status`` variable (CF flag_values / flag_meanings).
#: ``failed``: the solver raised at that point; its values are NaN and the reason is in
#: the log.  ``not_found``: the quantity sought does not exist in the range searched
#: (no divergence, no meeting, fewer modes or roots than asked for: those are NaN).
STATUS = {
    "converged": 0,
    "no_instability_below_max_speed": 1,
    "diverged_first": 2,
    "not_converged": 3,
    "failed": 4,
    "not_found": 5,
}

#: Largest number of values of a ``{start, stop, num}`` or list axis, and of the speeds.
MAX_AXIS_VALUES = 100_000


def axis_values(where: str, spec: Any) -> np.ndarray:
    """The values of an axis (or of the vg speeds): a list, or ``{start, stop, num}``."""
    if isinstance(spec, Mapping):
        if set(spec) != {"start", "stop", "num"}:
            raise CaseError(f"{where} = {dict(spec)!r}: a range needs exactly start, stop, num")
        num = spec["num"]
        if not (isinstance(num, int) and not isinstance(num, bool)
                and 1 <= num <= MAX_AXIS_VALUES):
            raise CaseError(f"{where}.num = {num!r}: must be an integer in "
                            f"[1, {MAX_AXIS_VALUES}]")
        start, stop = spec["start"], spec["stop"]
        for end in ("start", "stop"):
            if not _is_number(spec[end]):
                raise CaseError(f"{where}.{end} = {spec[end]!r}: must be a finite number")
        return np.linspace(float(start), float(stop), num)
    if isinstance(spec, list | tuple):
        if len(spec) == 0:
            raise CaseError(f"{where} = []: an axis needs at least one value")
        if len(spec) > MAX_AXIS_VALUES:
            raise CaseError(f"{where}: {len(spec)} values; an axis takes at most "
                            f"{MAX_AXIS_VALUES}")
        kinds = {bool if isinstance(v, bool) else float if isinstance(v, int | float)
                 else type(v) for v in spec}
        # mixed kinds stay as given, so the case check names the odd value, not str(0)
        return np.asarray(spec) if len(kinds) == 1 else np.array(spec, dtype=object)
    raise CaseError(f"{where} = {spec!r}: must be a list of values or {{start, stop, num}}")


def _is_number(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


# ------------------------------------------------------------------ options
@dataclass(frozen=True)
class Option:
    """An analysis option: its default, what it means, and its check (which raises a
    one-line CaseError naming ``where`` or returns the value to use)."""

    default: Any
    doc: str
    check: Callable[[str, Any], Any]


def _integer(lo: int, hi: int) -> Callable[[str, Any], int]:
    def check(where: str, value: Any) -> int:
        if not (isinstance(value, int) and not isinstance(value, bool) and lo <= value <= hi):
            raise CaseError(f"{where} = {value!r}: must be an integer in [{lo}, {hi}]")
        return value
    return check


def _speed(where: str, value: Any) -> float:
    if not (_is_number(value) and 0 < value <= 1e4):
        raise CaseError(f"{where} = {value!r}: must be a number in (0, 10000] (m/s)")
    return float(value)


def _pressure_ratio(where: str, value: Any) -> float:
    if not (_is_number(value) and 0 <= value < 1):
        raise CaseError(f"{where} = {value!r}: must be a number in [0, 1)")
    return float(value)


def _speeds(where: str, value: Any) -> Any:
    """Ascending speeds; returned in a canonical form (floats), so that equal speeds
    written differently define the same study."""
    speeds = axis_values(where, value)
    if not (all(_is_number(v) and 0 < v <= 1e4 for v in speeds.tolist())
            and np.all(np.diff(speeds.astype(float)) > 0)):
        raise CaseError(f"{where} = {value!r}: must be ascending speeds in (0, 10000] (m/s)")
    if isinstance(value, Mapping):
        return {"start": float(value["start"]), "stop": float(value["stop"]),
                "num": value["num"]}
    return [float(v) for v in value]


def _choice(*words: str) -> Callable[[str, Any], str]:
    def check(where: str, value: Any) -> str:
        if value not in words:
            raise CaseError(f"{where} = {value!r}: must be one of {', '.join(words)}")
        return value
    return check


def _sweep_range(where: str, value: Any) -> list[float]:
    if not (isinstance(value, list | tuple) and len(value) == 2
            and all(_is_number(v) for v in value) and -90 < value[0] < value[1] < 90):
        raise CaseError(f"{where} = {value!r}: must be [lo, hi] with -90 < lo < hi < 90 (deg)")
    return [float(v) for v in value]


# ------------------------------------------------------------------ outputs
@dataclass(frozen=True)
class Output:
    """A result variable: its extra dimensions (beyond the study's axes), units (None for
    text) and long name."""

    dims: tuple[str, ...]
    units: str | None
    long_name: str
    symbol: str = ""
    none: str = ""  # what NaN means where a point has none of it (else NaN is a failure)

    @property
    def text(self) -> bool:
        return self.units is None


#: Output dimensions: their coordinate values (from the options) and attributes.
DIMS: dict[str, tuple[Callable[[Mapping[str, Any]], np.ndarray], dict[str, str]]] = {
    "mode": (lambda o: np.arange(1, o["count"] + 1),
             {"units": "1", "long_name": "natural mode number, ascending in frequency"}),
    "span": (lambda o: _physics("vibration").SHAPE_ETA,
             {"units": "1", "long_name": "span station x2/l of the mode shapes"}),
    "eta": (lambda o: _physics("static").RESPONSE_ETA,
            {"units": "1", "long_name": "span station x2/l"}),
    "speed": (lambda o: axis_values("options.speeds", o["speeds"]),
              {"units": "m s-1", "long_name": "flight speed V"}),
    "root": (lambda o: np.arange(1, o["roots"] + 1),
             {"units": "1", "long_name": "p-k root, numbered by the natural mode it starts "
              "from"}),
}


#: The case keys that set a point's doublet-lattice tables (dlm.Planform.of and
#: dlm.Mesh.of; tests/test_dlm.py): points that differ only in others share them.
LATTICE_KEYS = ("wing.semispan", "wing.chord", "wing.sweep", "aero.panels_chordwise",
                "aero.panels_spanwise", "flow.mach")


@dataclass(frozen=True)
class Analysis:
    """One analysis: options, outputs and ``evaluate(case, options) -> (values, status)``."""

    doc: str
    options: Mapping[str, Option]
    outputs: Mapping[str, Output]
    evaluate: Callable[[Case, Mapping[str, Any]], tuple[dict[str, Any], str]]
    #: Many points at once (the batched solvers), the same answers as ``evaluate`` each.
    evaluate_many: Callable[[Sequence[Case], Mapping[str, Any]],
                            list[tuple[dict[str, Any], str]]] | None = None
    #: Solve time of one point on one core, s, by ``aero.unsteady``: in a batch, the
    #: doublet lattice's tables shared with other points; and of the tables of one
    #: lattice planform (LATTICE_KEYS) that the doublet-lattice points share; measured,
    #: docs/scaling.md.  From them Study.work, which orders the jobs and decides the
    #: studies of one chunk that are solved in Snakemake's own process
    #: (workflow/rules/solve.smk).
    point_seconds: Mapping[str, float] = field(kw_only=True)
    planform_seconds: float = field(default=0.0, kw_only=True)
    defaults: dict[str, Any] = field(init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "defaults", {k: o.default for k, o in self.options.items()})

    def sizes(self, options: Mapping[str, Any]) -> dict[str, int]:
        dims = {d for out in self.outputs.values() for d in out.dims}
        return {d: DIMS[d][0](options).size for d in sorted(dims)}

    def failed(self, options: Mapping[str, Any]) -> dict[str, np.ndarray]:
        """The values of a point whose solver raised: NaN, or "" for text."""
        sizes = self.sizes(options)
        return {name: np.full(tuple(sizes[d] for d in out.dims), "" if out.text else np.nan,
                              dtype=object if out.text else float)
                for name, out in self.outputs.items()}

    def run(self, case: Case, options: Mapping[str, Any]) -> tuple[dict[str, np.ndarray], str]:
        """One point, every output in its declared shape (the analysis' own function)."""
        return self.shaped(*self.evaluate(case, options), options)

    def run_many(self, cases: Sequence[Case], options: Mapping[str, Any]
                 ) -> list[tuple[dict[str, np.ndarray], str]]:
        """Many points: solved together where the analysis can, else one by one."""
        if self.evaluate_many is None:
            return [self.run(case, options) for case in cases]
        return [self.shaped(*row, options) for row in self.evaluate_many(cases, options)]

    def shaped(self, values: dict[str, Any], status: str, options: Mapping[str, Any]
               ) -> tuple[dict[str, np.ndarray], str]:
        """Every output as an array of its declared shape."""
        sizes = self.sizes(options)
        out = {}
        for name, spec in self.outputs.items():
            shape = tuple(sizes[d] for d in spec.dims)
            value = np.asarray(values[name], dtype=object if spec.text else float)
            if value.shape != shape:
                raise ValueError(f"output {name}: shape {value.shape}, declared {shape}")
            # NaN is how a point says "none" (status not_found, no instability, ...); a
            # converged point with a NaN value is a solver failure, never data.
            if (status == "converged" and not spec.text and not spec.none
                    and not np.isfinite(value).all()):
                raise ArithmeticError(f"output {name} is not finite at a converged point")
            out[name] = value
        return out, status


def _none(value: float | None) -> float:
    return np.nan if value is None else value


def _physics(module: str) -> ModuleType:
    """A solver module of the package, imported when a point is solved: checking a config
    (the Snakefile's part in every run) needs none of them, nor scipy."""
    return import_module(f"..{module}", __package__)


def _padded(values: Any, size: int, fill: Any) -> np.ndarray:
    """The first ``size`` rows of ``values``, padded with ``fill`` to ``size`` rows."""
    values = np.asarray(values, dtype=object if isinstance(fill, str) else float)[:size]
    out = np.full((size, *values.shape[1:]), fill, dtype=values.dtype)
    out[: len(values)] = values
    return out


def _modes(case: Case, options: Mapping[str, Any]) -> tuple[dict[str, Any], str]:
    count = options["count"]
    m = _physics("vibration").modes(case, count=count)
    shape = np.full((count, _physics("vibration").SHAPE_ETA.size), np.nan)
    shape[: m.heave.shape[0]] = m.heave / (0.5 * case.wing.chord)
    return {"frequency": _padded(m.frequencies_hz, count, np.nan),
            "mode_label": _padded(m.labels, count, ""),
            "bending_share": _padded(m.bending_share, count, np.nan),
            "heave_shape": shape}, "converged" if m.frequencies_hz.size >= count else "not_found"


def _divergence(case: Case, options: Mapping[str, Any]) -> tuple[dict[str, Any], str]:
    d = _physics("static").divergence(case)
    return ({"divergence_pressure": _none(d.pressure_pa), "divergence_speed": _none(d.speed_m_s)},
            "not_found" if d.pressure_pa is None else "converged")


def _static(case: Case, options: Mapping[str, Any]) -> tuple[dict[str, Any], str]:
    r = _physics("static").static_response(case, pressure_ratio=options["pressure_ratio"])
    return {"theta_eff_ratio": r.theta_eff_ratio, "pressure": r.pressure_pa}, "converged"


def _flutter_values(f: Any) -> dict[str, Any]:
    return {"flutter_speed": _none(f.flutter_speed_m_s),
            "flutter_frequency": _none(f.flutter_frequency_hz),
            "reduced_frequency": _none(f.reduced_frequency),
            "flutter_mode": f.flutter_mode or "",
            "flutter_character": f.flutter_character or "",
            "flutter_bending_share": _none(f.flutter_bending_share)}


def _flutter(case: Case, options: Mapping[str, Any]) -> tuple[dict[str, Any], str]:
    solution = _physics("flutter_solver").flutter(case, max_speed=options["max_speed"])
    return _flutter_row(case, solution)


def _flutter_many(cases: Sequence[Case], options: Mapping[str, Any]
                  ) -> list[tuple[dict[str, Any], str]]:
    solutions = _physics("flutter_solver").flutter_batch(cases, options["max_speed"])
    return [_flutter_row(c, f) for c, f in zip(cases, solutions, strict=True)]


def _flutter_row(case: Case, f: Any) -> tuple[dict[str, Any], str]:
    status = "no_instability_below_max_speed" if f.flutter_speed_m_s is None else "converged"
    if f.divergence_speed_m_s is not None and (f.flutter_speed_m_s is None
                                               or f.divergence_speed_m_s < f.flutter_speed_m_s):
        status = "diverged_first"
    if not f.converged:
        status = "not_converged"
    return {**_flutter_values(f), "divergence_speed": _none(f.divergence_speed_m_s),
            "static_divergence_speed": _none(f.static_divergence_speed_m_s),
            "flutter_speed_parameter": _none(f.flutter_speed_m_s) / _b_omega_alpha(case)
            }, status


def _b_omega_alpha(case: Case) -> float:
    """b w_alpha of lambda = V / (b w_alpha), m/s (docs/theory.md section 10)."""
    return 0.5 * case.wing.chord * case.wing.omega_alpha


def _vg(case: Case, options: Mapping[str, Any]) -> tuple[dict[str, Any], str]:
    speeds = axis_values("options.speeds", options["speeds"])
    return _vg_row(case, _physics("flutter_solver").vg(case, speeds), options)


def _vg_many(cases: Sequence[Case], options: Mapping[str, Any]
             ) -> list[tuple[dict[str, Any], str]]:
    speeds = axis_values("options.speeds", options["speeds"])
    return [_vg_row(c, d, options) for c, d in
            zip(cases, _physics("flutter_solver").vg_batch(cases, speeds), strict=True)]


def _vg_row(case: Case, data: Any, options: Mapping[str, Any]) -> tuple[dict[str, Any], str]:
    roots = options["roots"]  # a basis with fewer roots leaves NaN columns
    converged = data.converged[:, :roots]
    return {"frequency": _padded(data.frequency_hz.T, roots, np.nan).T,
            "damping": _padded(data.damping.T, roots, np.nan).T,
            "root_label": _padded(data.labels, roots, ""),
            "root_converged": _padded(converged.T.astype(float), roots, np.nan).T,
            "speed_parameter": data.speeds_m_s / _b_omega_alpha(case)}, (
        "not_found" if data.frequency_hz.shape[1] < roots
        else "converged" if converged.all() else "not_converged")


def _meeting(case: Case, options: Mapping[str, Any]) -> tuple[dict[str, Any], str]:
    return _meeting_many([case], options)[0]


def _meeting_many(cases: Sequence[Case], options: Mapping[str, Any]
                  ) -> list[tuple[dict[str, Any], str]]:
    found = _physics("meeting").meeting_batch(cases, options["divergence"],
                                              tuple(options["sweep_range"]),
                                              options["max_speed"])
    return [_meeting_row(m) for m in found]


def _meeting_row(m: Any) -> tuple[dict[str, Any], str]:
    if m.sweep_deg is None:
        return {"meeting_sweep": np.nan, "meeting_speed": np.nan, "meeting_gap": np.nan,
                **_flutter_values(_NO_FLUTTER)}, "not_found"
    status = "converged" if m.gap <= 1e-3 and m.flutter.converged else "not_converged"
    return {"meeting_sweep": m.sweep_deg, "meeting_speed": _none(m.speed_m_s),
            "meeting_gap": m.gap, **_flutter_values(m.flutter)}, status


@dataclass(frozen=True)
class _NoFlutter:
    flutter_speed_m_s: None = None
    flutter_frequency_hz: None = None
    reduced_frequency: None = None
    flutter_mode: None = None
    flutter_character: None = None
    flutter_bending_share: None = None


_NO_FLUTTER = _NoFlutter()

_HZ, _MS = "Hz", "m s-1"
_FLUTTER_OUTPUTS = {
    "flutter_speed": Output((), _MS, "flutter speed V_F (lowest onset)", "V_F"),
    "flutter_frequency": Output((), _HZ, "flutter frequency f_F", "f_F"),
    "reduced_frequency": Output((), "1", "reduced frequency at flutter k = w b / (V cos L)", "k_F"),
    "flutter_mode": Output((), None, "natural mode the flutter root starts from"),
    "flutter_character": Output((), None, "flutter root by its strain energy at V_F: "
                                "bending (share >= 0.5) or torsion"),
    "flutter_bending_share": Output((), "1", "share of bending in the flutter root's "
                                    "strain energy at V_F"),
}
_MAX_SPEED = Option(DEFAULT_MAX_SPEED, "top of the speed range searched, m/s", _speed)

#: Every analysis a study can run.
ANALYSES: dict[str, Analysis] = {
    "modes": Analysis(
        "natural frequencies, labels and mode shapes (wingstore.modes)",
        {"count": Option(6, "number of modes kept", _integer(1, 100))},
        {"frequency": Output(("mode",), _HZ, "natural frequency", "f"),
         "mode_label": Output(("mode",), None, "mode label by strain-energy share"),
         "bending_share": Output(("mode",), "1", "share of bending in the strain energy"),
         "heave_shape": Output(("mode", "span"), "1", "mode shape: heave h/b of the elastic "
                               "axis, the larger of max abs(h)/b and max abs(theta) scaled "
                               "to 1", "h/b")},
        _modes, point_seconds={"strip": 0.0025, "dlm": 0.0025}),
    "static": Analysis(
        "static aeroelastic response theta_eff/theta_0 (wingstore.static_response)",
        {"pressure_ratio": Option(0.7, "q_n / (q_n)_div", _pressure_ratio)},
        {"theta_eff_ratio": Output(("eta",), "1", "effective over rigid angle of attack "
                                   "theta_eff/theta_0", "θ_eff/θ_0"),
         "pressure": Output((), "Pa", "normal dynamic pressure q_n of the response", "q_n")},
        _static, point_seconds={"strip": 0.011, "dlm": 0.02}),
    "divergence": Analysis(
        "static divergence of Eq. 18, or of the vortex lattice with aero.unsteady: dlm "
        "(wingstore.divergence)", {},
        {"divergence_pressure": Output((), "Pa", "divergence pressure q_n (normal to the "
                                       "reference axis), Eq. 18", "(q_n)_div"),
         "divergence_speed": Output((), _MS, "static divergence speed, Eq. 18", "V_D")},
        _divergence, point_seconds={"strip": 0.006, "dlm": 0.012}),
    "flutter": Analysis(
        "p-k flutter and the divergence speeds (wingstore.flutter)",
        {"max_speed": _MAX_SPEED},
        {**_FLUTTER_OUTPUTS,
         "divergence_speed": Output((), _MS, "divergence speed of the dynamic system "
                                    "(p = 0; strip theory: lift slope 2 pi)", "V_D, dynamic",
                                    "no divergence below max_speed"),
         "static_divergence_speed": Output((), _MS, "static divergence speed (strip theory: "
                                           "Eq. 18, the case's lift slope)", "V_D, static",
                                           "no static divergence (e.g. swept back)"),
         "flutter_speed_parameter": Output((), "1", "flutter speed parameter, w_alpha the "
                                           "uncoupled torsion frequency (docs/theory.md "
                                           "section 10)", "λ_F = V_F/(b ω_α)")},
        _flutter, _flutter_many, point_seconds={"strip": 0.005, "dlm": 0.02},
        planform_seconds=0.25),
    "vg": Analysis(
        "frequency and damping of the p-k roots against speed (wingstore.vg)",
        {"speeds": Option({"start": 5.0, "stop": 400.0, "num": 80}, "flight speeds, m/s: "
                          "a list or {start, stop, num}", _speeds),
         "roots": Option(4, "number of roots kept (lowest natural modes first)",
                         _integer(1, 100))},
        {"frequency": Output(("speed", "root"), _HZ, "frequency of the p-k root", "f"),
         "damping": Output(("speed", "root"), "1", "damping g = 2 Re(p) / abs(p)", "g"),
         "root_label": Output(("root",), None, "natural mode the root starts from"),
         "root_converged": Output(("speed", "root"), "1", "1 where the p-k iteration of the "
                                  "root converged, else 0"),
         "speed_parameter": Output(("speed",), "1", "speed parameter, w_alpha the uncoupled "
                                   "torsion frequency (docs/theory.md section 10)",
                                   "λ = V/(b ω_α)")},
        _vg, _vg_many, point_seconds={"strip": 0.005, "dlm": 0.02}, planform_seconds=0.25),
    "meeting": Analysis(
        "sweep at which flutter meets divergence (wingstore.meeting.meeting)",
        {"divergence": Option("dynamic", "the divergence speed met: 'dynamic' (p = 0) or "
                              "'static' (Eq. 18)", _choice("dynamic", "static")),
         "sweep_range": Option([-70.0, 0.0], "[lo, hi] sweeps searched, deg", _sweep_range),
         "max_speed": Option(1000.0, "top of the flutter speed range, m/s", _speed)},
        {"meeting_sweep": Output((), "degree", "sweep at which flutter meets divergence",
                                 "Λ at V_F = V_D"),
         "meeting_speed": Output((), _MS, "divergence speed at the meeting", "V_F = V_D"),
         "meeting_gap": Output((), "1", "|V_F - V_D| / V_D at the meeting (0: they meet)"),
         **_FLUTTER_OUTPUTS},
        _meeting, _meeting_many, point_seconds={"strip": 0.08, "dlm": 3.0}),
}


def markdown() -> str:
    """The analyses, their options and outputs as markdown (config/README.md is written
    from this, so the registry stays the one place they are stated)."""
    out = []
    for name, spec in ANALYSES.items():
        out += [f"### `{name}`", "", f"{spec.doc[0].upper()}{spec.doc[1:]}.", ""]
        if spec.options:
            out += ["| option | default | meaning |", "|---|---|---|"]
            out += [f"| `{k}` | `{json.dumps(o.default)}` | {o.doc} |"
                    for k, o in spec.options.items()]
            out.append("")
        out += ["| output | dimensions | units | meaning |", "|---|---|---|---|"]
        out += [f"| `{k}` | {', '.join(o.dims) or '-'} | {o.units or 'text'} | {o.long_name} |"
                for k, o in spec.outputs.items()]
        out.append("")
    out += ["Every dataset also has `status` (one flag per point: "
            + ", ".join(f"{v} `{k}`" for k, v in STATUS.items()) + ")."]
    return "\n".join(out)

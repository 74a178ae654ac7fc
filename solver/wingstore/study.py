"""Parametric studies: a base case, an analysis and sweep axes, run point by point.

A study is declarative (the pipeline reads it from ``config/config.yaml``):

.. code-block:: yaml

    analysis: flutter               # modes | static | divergence | flutter | vg
    base: {wing: {...}, stores: [...]}
    axes:                           # any case key path; a list or {start, stop, num}
      wing.sweep: {start: -60, stop: 60, num: 25}
      stores[0].mass_ratio: [0.0, 0.7]
    options: {max_speed: 500}
    chunk_size: 20                  # points per pipeline job (default: the config's)

Every point is validated before anything runs (:meth:`Study.cases`); a
point that fails at run time is flagged in the ``status`` variable, never
left as a silent NaN.
"""

from __future__ import annotations

import json
import logging
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import xarray as xr

from . import __version__
from .case import Case, CaseError, load_case, set_path
from .flutter_solver import DEFAULT_MAX_SPEED, flutter, vg
from .static import RESPONSE_ETA, divergence, static_response
from .vibration import modes

__all__ = ["STATUS", "Study", "gather", "mode_branch"]

_LOG = logging.getLogger(__name__)

#: Values of the ``status`` variable (CF flag_values / flag_meanings).  ``failed``: the
#: solver raised at that point; its values are NaN and the reason is in the log.
STATUS = {
    "converged": 0,
    "no_instability_below_max_speed": 1,
    "diverged_first": 2,
    "not_converged": 3,
    "failed": 4,
}
_OPTIONS: dict[str, dict[str, Any]] = {
    "modes": {"count": 6},
    "divergence": {},
    "static": {"pressure_ratio": 0.7},
    "flutter": {"max_speed": DEFAULT_MAX_SPEED},
    "vg": {"speeds": {"start": 5.0, "stop": 400.0, "num": 80}, "roots": 4},
}
#: Units and long names of the axes that have them (other axes: dimensionless).
_AXIS_ATTRS = {
    "wing.sweep": ("degree", "sweep angle Lambda"),
    "wing.shear_ratio": ("1", "transverse shear flexibility R = E/G'"),
    "mass_ratio": ("1", "store mass ratio mu"),
    "position": ("1", "store position eta = x2/l"),
    "offset": ("1", "store c.g. offset xi = E/c, aft of the elastic axis"),
    "gyration": ("1", "store radius of gyration K/c"),
}


def _axis_values(where: str, spec: Any) -> np.ndarray:
    if isinstance(spec, Mapping):
        keys = set(spec)
        if keys != {"start", "stop", "num"}:
            raise CaseError(f"{where} = {dict(spec)!r}: a range needs exactly start, stop, num")
        num = spec["num"]
        if not (isinstance(num, int) and not isinstance(num, bool) and 1 <= num <= 100000):
            raise CaseError(f"{where}.num = {num!r}: must be an integer in [1, 100000]")
        try:
            start, stop = float(spec["start"]), float(spec["stop"])
        except (TypeError, ValueError):
            raise CaseError(f"{where}: start and stop must be numbers") from None
        return np.linspace(start, stop, num)
    if isinstance(spec, Sequence) and not isinstance(spec, str):
        if len(spec) == 0:
            raise CaseError(f"{where} = []: an axis needs at least one value")
        kinds = {bool if isinstance(v, bool) else float if isinstance(v, int | float)
                 else type(v) for v in spec}
        # mixed kinds stay as given, so the case check names the odd value, not str(0)
        return np.asarray(spec) if len(kinds) == 1 else np.array(spec, dtype=object)
    raise CaseError(f"{where} = {spec!r}: must be a list of values or {{start, stop, num}}")


def _check_option(where: str, key: str, value: Any) -> None:
    """The allowed values of each option (those the analysis functions accept)."""
    def number(v: Any) -> bool:
        return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)

    if key in ("count", "roots"):
        if not (isinstance(value, int) and not isinstance(value, bool) and 1 <= value <= 100):
            raise CaseError(f"{where} = {value!r}: must be an integer in [1, 100]")
    elif key == "max_speed":
        if not (number(value) and 0 < value <= 1e4):
            raise CaseError(f"{where} = {value!r}: must be a number in (0, 10000] (m/s)")
    elif key == "pressure_ratio":
        if not (number(value) and 0 <= value < 1):
            raise CaseError(f"{where} = {value!r}: must be a number in [0, 1)")
    elif key == "speeds":
        speeds = _axis_values(where, value)
        if not (all(number(v) and 0 < v <= 1e4 for v in speeds.tolist())
                and np.all(np.diff(speeds.astype(float)) > 0)):
            raise CaseError(f"{where} = {value!r}: must be ascending speeds in (0, 10000] (m/s)")


@dataclass(frozen=True)
class Study:
    """A validated parametric study; build it with :meth:`from_config`.

    Examples
    --------
    >>> from wingstore import goland_case
    >>> s = Study.from_config("demo", {"analysis": "divergence",
    ...                                "base": goland_case().to_dict(),
    ...                                "axes": {"wing.sweep": [-20, 0]}})
    >>> s.shape, s.run().sizes["point"]
    ((2,), 2)
    """

    name: str
    analysis: str
    base: dict[str, Any]
    axes: tuple[tuple[str, np.ndarray], ...]
    options: dict[str, Any] = field(default_factory=dict)
    #: Points per pipeline job, if not the config's ``chunk_size`` (cheap analyses take
    #: a few ms a point, so job start-up would dominate small chunks).
    chunk_size: int | None = None

    @classmethod
    def from_config(cls, name: str, config: Mapping[str, Any],
                    check_points: bool = True) -> Study:
        """Check a study's configuration; errors name ``studies.<name>.<key>``.

        ``check_points=False`` skips the point-by-point check (about 0.1 ms a point), for
        a cluster job step whose main process has already made it.
        """
        where = f"studies.{name}"
        if not isinstance(config, Mapping):
            raise CaseError(f"{where}: must be a mapping with analysis, base, axes, options")
        unknown = set(config) - {"analysis", "base", "axes", "options", "chunk_size"}
        if unknown:
            raise CaseError(f"{where}.{sorted(unknown)[0]}: unknown key; "
                            "allowed: analysis, base, axes, options, chunk_size")
        chunk = config.get("chunk_size")
        if chunk is not None and not (isinstance(chunk, int) and not isinstance(chunk, bool)
                                      and 1 <= chunk <= 1_000_000):
            raise CaseError(f"{where}.chunk_size = {chunk!r}: must be an integer in "
                            "[1, 1000000]")
        analysis = config.get("analysis")
        if analysis not in _OPTIONS:
            raise CaseError(f"{where}.analysis = {analysis!r}: must be one of "
                            f"{', '.join(_OPTIONS)}")
        try:
            base = load_case(config.get("base") or {}).to_dict()
        except CaseError as exc:
            raise CaseError(f"{where}.base.{exc}") from None
        axes_raw = config.get("axes") or {}
        if not isinstance(axes_raw, Mapping):
            raise CaseError(f"{where}.axes: must be a mapping of case key -> values")
        axes = tuple((key, _axis_values(f"{where}.axes.{key}", spec))
                     for key, spec in axes_raw.items())
        options = dict(_OPTIONS[analysis])
        for key, value in (config.get("options") or {}).items():
            if key not in options:
                raise CaseError(f"{where}.options.{key}: unknown option for {analysis}; "
                                f"allowed: {', '.join(options) or 'none'}")
            _check_option(f"{where}.options.{key}", key, value)
            options[key] = value
        study = cls(name, analysis, base, axes, options, chunk)
        if check_points:
            study.cases()  # every point valid before anything runs
        return study

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(len(values) for _, values in self.axes)

    @property
    def size(self) -> int:
        return math.prod(self.shape)

    def case(self, index: int) -> Case:
        """The validated case of point ``index`` (C order over the axes)."""
        raw = self.base
        for (key, values), i in zip(self.axes, np.unravel_index(index, self.shape), strict=True):
            value = values[i].item() if isinstance(values[i], np.generic) else values[i]
            raw = set_path(raw, key, value)
        return load_case(raw)

    def cases(self) -> list[Case]:
        """Every point's case; a bad point raises naming the axis values."""
        out = []
        for index in range(self.size):
            try:
                out.append(self.case(index))
            except CaseError as exc:
                raise CaseError(f"studies.{self.name} at {self.describe(index)}: {exc}") from None
        return out

    def _point(self, index: int) -> dict[str, tuple]:
        try:
            row = _evaluate(self.analysis, self.case(index), self.options)
        # A sweep of hours must survive one bad point: any solver error is flagged.
        except Exception as exc:
            _LOG.warning("studies.%s point %d (%s): failed: %s: %s", self.name, index,
                         self.describe(index), type(exc).__name__, exc)
            row = _failed_row(self.analysis, self.options)
        if row["status"][1] == STATUS["not_converged"]:
            _LOG.warning("studies.%s point %d (%s): not converged", self.name, index,
                         self.describe(index))
        return row

    def describe(self, index: int) -> str:
        """Point ``index`` as ``key = value, ...`` over the axes (for messages)."""
        return ", ".join(f"{k} = {v[i]}" for (k, v), i in
                         zip(self.axes, np.unravel_index(index, self.shape), strict=True))

    def run(self, start: int = 0, stop: int | None = None) -> xr.Dataset:
        """Results of points ``start`` to ``stop`` along a ``point`` dimension.

        A point whose solver raises does not stop the others: it gets the status
        ``failed`` and NaN values, and a warning with the reason goes to the log, as
        does every ``not_converged`` point.
        """
        stop = self.size if stop is None else stop
        rows = [self._point(i) for i in range(start, stop)]
        data = {name: (("point", *dims), np.stack([r[name][1] for r in rows]))
                for name, (dims, _) in rows[0].items()}
        ds = xr.Dataset(data, coords={"point": np.arange(start, stop)})
        return _annotate(ds, self)


def _failed_row(analysis: str, options: dict[str, Any]) -> dict[str, tuple]:
    """The row of a point whose solver raised: the names and shapes of
    :func:`_evaluate`, NaN values, empty labels, status ``failed``."""
    def nan(*dims: str, shape: tuple[int, ...] = ()) -> tuple:
        return dims, np.full(shape, np.nan)

    if analysis == "modes":
        n = options["count"]
        row = {"frequency": nan("mode", shape=(n,)), "mode_label": (("mode",), np.array([""] * n))}
    elif analysis == "divergence":
        row = {"divergence_pressure": nan(), "divergence_speed": nan()}
    elif analysis == "static":
        row = {"theta_eff_ratio": nan("eta", shape=RESPONSE_ETA.shape)}
    elif analysis == "vg":
        shape = (_axis_values("options.speeds", options["speeds"]).size, options["roots"])
        row = {"frequency": nan("speed", "root", shape=shape),
               "damping": nan("speed", "root", shape=shape),
               "root_label": (("root",), np.array([""] * options["roots"]))}
    else:
        row = {name: nan() for name in ("flutter_speed", "flutter_frequency",
                                        "reduced_frequency")}
        row.update(flutter_mode=((), ""), divergence_speed=nan())
    row["status"] = ((), STATUS["failed"])
    return row


def _evaluate(analysis: str, case: Case, options: dict[str, Any]) -> dict[str, tuple]:
    """One point: name -> (extra dims, values), always the same names and shapes."""
    if analysis == "modes":
        m = modes(case, count=options["count"])
        freq = np.full(options["count"], np.nan)
        freq[: m.frequencies_hz.size] = m.frequencies_hz
        labels = np.array(list(m.labels) + [""] * (options["count"] - len(m.labels)))
        return {"frequency": (("mode",), freq), "mode_label": (("mode",), labels),
                "status": ((), STATUS["converged"])}
    if analysis == "divergence":
        d = divergence(case)
        none = d.pressure_pa is None
        return {"divergence_pressure": ((), np.nan if none else d.pressure_pa),
                "divergence_speed": ((), np.nan if none else d.speed_m_s),
                "status": ((), STATUS["no_instability_below_max_speed" if none
                                      else "converged"])}
    if analysis == "static":
        r = static_response(case, pressure_ratio=options["pressure_ratio"])
        return {"theta_eff_ratio": (("eta",), r.theta_eff_ratio),
                "status": ((), STATUS["converged"])}
    if analysis == "vg":
        data = vg(case, _axis_values("options.speeds", options["speeds"]))
        keep = slice(0, options["roots"])
        return {"frequency": (("speed", "root"), data.frequency_hz[:, keep]),
                "damping": (("speed", "root"), data.damping[:, keep]),
                "root_label": (("root",), np.array(data.labels[keep])),
                "status": ((), STATUS["converged" if data.converged[:, keep].all()
                                      else "not_converged"])}
    f = flutter(case, max_speed=options["max_speed"])
    nan = np.nan
    status = ("no_instability_below_max_speed" if f.flutter_speed_m_s is None
              else "converged")
    if f.divergence_speed_m_s is not None and (f.flutter_speed_m_s is None
                                               or f.divergence_speed_m_s < f.flutter_speed_m_s):
        status = "diverged_first"
    if not f.converged:
        status = "not_converged"
    return {
        "flutter_speed": ((), nan if f.flutter_speed_m_s is None else f.flutter_speed_m_s),
        "flutter_frequency": ((), nan if f.flutter_frequency_hz is None
                              else f.flutter_frequency_hz),
        "reduced_frequency": ((), nan if f.reduced_frequency is None else f.reduced_frequency),
        "flutter_mode": ((), f.flutter_mode or ""),
        "divergence_speed": ((), nan if f.divergence_speed_m_s is None
                             else f.divergence_speed_m_s),
        "status": ((), STATUS[status]),
    }


_VARIABLE_ATTRS = {
    "frequency": ("Hz", "natural frequency"),
    "divergence_pressure": ("Pa", "divergence pressure q_n (normal to the reference axis)"),
    "divergence_speed": ("m s-1", "divergence speed"),
    "theta_eff_ratio": ("1", "effective over rigid angle of attack theta_eff/theta_0"),
    "flutter_speed": ("m s-1", "flutter speed V_F (lowest onset)"),
    "flutter_frequency": ("Hz", "flutter frequency f_F"),
    "reduced_frequency": ("1", "reduced frequency at flutter k = w b / (V cos L)"),
}


def _annotate(ds: xr.Dataset, study: Study) -> xr.Dataset:
    for name, (units, long_name) in _VARIABLE_ATTRS.items():
        if name in ds:
            ds[name].attrs.update(units=units, long_name=long_name)
    ds["status"].attrs.update(flag_values=np.array(list(STATUS.values()), dtype=np.int8),
                              flag_meanings=" ".join(STATUS), long_name="point status")
    ds["status"] = ds["status"].astype(np.int8)
    if "speed" in ds.dims:
        speeds = _axis_values("options.speeds", study.options["speeds"])
        ds = ds.assign_coords(speed=("speed", speeds, {"units": "m s-1",
                                                       "long_name": "flight speed V"}))
        ds["damping"].attrs.update(units="1", long_name="damping g = 2 Re(p) / abs(p)")
        ds["frequency"].attrs.update(long_name="frequency of the p-k root")
    if "eta" in ds.dims:
        ds = ds.assign_coords(eta=("eta", RESPONSE_ETA, {"units": "1",
                                                         "long_name": "span station x2/l"}))
    ds.attrs.update(title=f"wingstore study {study.name}", Conventions="CF-1.8",
                    source=f"wingstore {__version__}", analysis=study.analysis,
                    study=json.dumps({"base": study.base, "options": study.options,
                                      "axes": {k: v.tolist() for k, v in study.axes}},
                                     sort_keys=True))
    return ds


def gather(study: Study, chunks: Sequence[xr.Dataset]) -> xr.Dataset:
    """Combine chunk results into one Dataset with a dimension per sweep axis.

    The point index runs in C order over the axes (:meth:`Study.case`), so each
    variable is reshaped from (point, ...) to (axis 1, axis 2, ..., ...).
    """
    ds = xr.concat(chunks, dim="point").sortby("point")
    if not np.array_equal(ds["point"], np.arange(study.size)):
        raise CaseError(f"studies.{study.name}: the chunks do not cover every point once")
    keys = [key for key, _ in study.axes]
    coords = {}
    for key, values in study.axes:
        units, long_name = next(((u, n) for k, (u, n) in _AXIS_ATTRS.items()
                                 if key == k or key.endswith("." + k)), ("1", key))
        coords[key] = (key, values, {"units": units, "long_name": long_name})
    coords.update({name: c for name, c in ds.coords.items() if name != "point"})
    data = {name: ((*keys, *var.dims[1:]), var.values.reshape(*study.shape, *var.shape[1:]),
                   var.attrs) for name, var in ds.data_vars.items()}
    return xr.Dataset(data, coords=coords, attrs=ds.attrs)


def mode_branch(ds: xr.Dataset, x: str, label: str) -> xr.DataArray:
    """Of a gathered ``modes`` study: the ascending-order frequency branch that is the
    mode ``label`` ("1st bending", ...) at the first value of axis ``x``, along ``x``.

    Following a branch rather than a label keeps curves continuous where modes veer and
    exchange character (their strain-energy labels then swap between branches).  NaN
    where no mode has that label at the first ``x``.

    Examples
    --------
    >>> ds = xr.Dataset({"frequency": (("R", "mode"), [[1.0, 2.0], [1.5, 1.8]]),
    ...                  "mode_label": (("R", "mode"), [["a", "b"], ["b", "a"]])})
    >>> mode_branch(ds, "R", "b").values.tolist()
    [2.0, 1.8]
    """
    first = ds["mode_label"].isel({x: 0}, drop=True) == label
    return ds["frequency"].isel(mode=first.argmax("mode")).where(first.any("mode"))

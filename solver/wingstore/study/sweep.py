"""Parametric studies: a base case, an analysis and sweep axes, run point by point.

A study is declarative (the pipeline reads it from ``config/config.yaml``;
config/README.md documents every key):

.. code-block:: yaml

    analysis: flutter               # a key of wingstore.study.ANALYSES
    base: {wing: {...}, stores: [...]}
    axes:                           # any case key path; a list or {start, stop, num}
      wing.sweep: {start: -60, stop: 60, num: 25}
      stores[0].mass_ratio: [0.0, 0.7]
    options: {max_speed: 500}
    chunk_size: 20                  # points per pipeline job (default: the config's)

Every point is validated before anything runs (:meth:`Study.check_points`); a point that
fails at run time is flagged in the ``status`` variable, never left as a silent NaN.  A
gathered dataset has one dimension per axis, named by an identifier (``sweep``,
``shear_ratio``, ``store0_position``; :func:`dim_name`) that carries its case key path,
units and long name, so ``ds.sel(sweep=-30)`` works.
"""

from __future__ import annotations

import hashlib
import json
import logging
import math
import re
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:  # imported where datasets are made: checking a config needs no xarray
    import xarray as xr

from .. import __version__
from ..case import Case, CaseError, did_you_mean, join_path, load_case, put_path, resolve_path
from .analyses import ANALYSES, DIMS, LATTICE_KEYS, STATUS, axis_values
from .files import cf_attrs

__all__ = ["IN_PROCESS_SECONDS", "MAX_POINTS", "NAME_PATTERN", "Study", "dim_name", "gather",
           "mode_branch"]

_LOG = logging.getLogger("wingstore.study")

#: A study of one chunk whose estimated work (Study.work) is at most this is solved in
#: Snakemake's own process (rule solve_quick), not in a job of its own: about what such a
#: job costs beyond its work, a forked process's first use of the solvers' caches locally
#: (0.1-0.3 s), a cluster job's start-up (3-4 s) on a cluster; but the quick studies run
#: one at a time, so that 1 s put too much work in one line: make figures 16.2-16.6 s with
#: 0.5, 17.9-19.2 s with 1 (alternating runs, docs/scaling.md).
IN_PROCESS_SECONDS = 0.5

#: Largest number of points of one study (the product of its axes' lengths), checked
#: before any case is built.  Checking the points is linear in them (docs/scaling.md, "How
#: each part grows": most of a minute for a million before the first job); split larger
#: maps into several studies.
MAX_POINTS = 1_000_000


def _source_digest() -> str:
    """SHA-256 of the package's source that results depend on: every module, Python or C,
    but the reporting (figures and the report read results, they do not make them)."""
    root = Path(__file__).resolve().parents[1]
    sha = hashlib.sha256(__version__.encode())
    for path in sorted([*root.rglob("*.py"), *root.rglob("*.c"), *root.rglob("*.h")]):
        if "report" not in path.relative_to(root).parts:
            sha.update(path.relative_to(root).as_posix().encode() + path.read_bytes())
    return sha.hexdigest()


#: The digest of the solver's source, part of every study's digest.
SOURCE_DIGEST = _source_digest()
#: A study name: it names the files results/<name>.nc and results/<name>/.
NAME_PATTERN = r"[A-Za-z][A-Za-z0-9_-]{0,63}"
#: The study's keys (config/README.md).
STUDY_KEYS = ("analysis", "base", "axes", "options", "chunk_size")


def dim_name(parts: Sequence[str | int]) -> str:
    """The identifier of the dimension of a case key: the key without its section
    (``wing.sweep`` -> ``sweep``), ``store<i>_`` before a store's key and ``tip_store_``
    before the tip store's.

    Examples
    --------
    >>> dim_name(["stores", 0, "position"]), dim_name(["wing", "sweep"])
    ('store0_position', 'sweep')
    >>> dim_name(["tip_store", "mass_ratio"])
    'tip_store_mass_ratio'
    """
    section, *rest = parts
    if section == "stores":
        index, *rest = rest
        return f"store{index}_" + "_".join(map(str, rest))
    prefix = "tip_store_" if section == "tip_store" else ""
    return prefix + "_".join(map(str, rest))


@dataclass(frozen=True)
class Axis:
    """A sweep axis: the canonical parts of its key path (``resolve_path``), its values
    and spec rule; the key and the dimension's name follow from the parts."""

    parts: tuple[str | int, ...]
    values: np.ndarray
    rule: Any

    @property
    def key(self) -> str:
        return join_path(list(self.parts))

    @property
    def dim(self) -> str:
        return dim_name(self.parts)

    @property
    def coordinate(self) -> np.ndarray:
        """The values as a NetCDF coordinate: mixed words and numbers become text."""
        if self.values.dtype == object:
            return np.array([str(v) for v in self.values.tolist()])
        return self.values

    @property
    def symbol(self) -> str:
        """The figures' symbol: the paper's subscripts w (wing store) and T (tip store)."""
        symbol = self.rule.symbol
        if symbol and self.key.startswith("stores["):
            index = int(self.key[7:self.key.index("]")])
            symbol += "_w" + (str(index) if index else "")
        elif symbol and self.key.startswith("tip_store."):
            symbol += "_T"
        return symbol

    @property
    def attrs(self) -> dict[str, str]:
        return {"units": self.rule.unit, "long_name": self.rule.doc or self.key,
                "case_key": self.key, **({"symbol": self.symbol} if self.symbol else {})}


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
    axes: tuple[Axis, ...]
    options: dict[str, Any] = field(default_factory=dict)
    #: Points per pipeline job, if not the config's ``chunk_size`` (cheap analyses take
    #: a few ms a point, so job start-up would dominate small chunks).
    chunk_size: int | None = None

    @classmethod
    def from_config(cls, name: Any, config: Any, check_points: bool = True) -> Study:
        """Check a study's configuration; errors name ``studies.<name>.<key>``.

        ``check_points=False`` skips the point-by-point check (docs/scaling.md), for a
        cluster job step whose main process has already made it.
        """
        if not (isinstance(name, str) and re.fullmatch(NAME_PATTERN, name)):
            raise CaseError(f"studies.{_show_name(name)}: not a valid study name; a name "
                            "starts with a letter and has at most 64 letters, digits, '_' "
                            "or '-' (it names results/<name>.nc)")
        where = f"studies.{name}"
        if not isinstance(config, Mapping):
            raise CaseError(f"{where}: must be a mapping with keys {', '.join(STUDY_KEYS)}")
        unknown = sorted(map(str, set(config) - set(STUDY_KEYS)))
        if unknown:
            raise CaseError(f"{where}.{unknown[0]}: unknown key"
                            f"{did_you_mean(unknown[0], STUDY_KEYS)}; allowed: "
                            f"{', '.join(STUDY_KEYS)}")
        chunk = config.get("chunk_size")
        if chunk is not None and not (isinstance(chunk, int) and not isinstance(chunk, bool)
                                      and 1 <= chunk <= MAX_POINTS):
            raise CaseError(f"{where}.chunk_size = {chunk!r}: must be an integer in "
                            f"[1, {MAX_POINTS}]")
        analysis = config.get("analysis")
        if analysis not in ANALYSES:
            raise CaseError(f"{where}.analysis = {analysis!r}: must be one of "
                            f"{', '.join(ANALYSES)}")
        try:
            base = load_case(config.get("base") or {}).to_dict()
        except CaseError as exc:
            raise CaseError(f"{where}.base.{exc}") from None
        axes = _axes(where, base, config.get("axes") or {})
        size = math.prod(len(a.values) for a in axes)
        if size > MAX_POINTS:
            raise CaseError(f"{where}.axes: {size} points; a study takes at most "
                            f"{MAX_POINTS} (split it into several studies)")
        spec = ANALYSES[analysis]
        options = dict(spec.defaults)
        given = config.get("options") or {}
        if not isinstance(given, Mapping):
            raise CaseError(f"{where}.options: must be a mapping of option -> value")
        for key, value in given.items():
            if key not in spec.options:
                raise CaseError(f"{where}.options.{key}: unknown option for {analysis}; "
                                f"allowed: {', '.join(spec.options) or 'none'}")
            options[key] = spec.options[key].check(f"{where}.options.{key}", value)
        study = cls(name, analysis, base, axes, options, chunk)
        if check_points:
            study.check_points()
        return study

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(len(a.values) for a in self.axes)

    @property
    def size(self) -> int:
        return math.prod(self.shape)

    @property
    def dims(self) -> tuple[str, ...]:
        return tuple(a.dim for a in self.axes)

    @property
    def work(self) -> float:
        """Estimated solve time of every point on one core, s: the analysis'
        point_seconds by each point's ``aero.unsteady``, and its planform_seconds for each
        lattice planform of the doublet-lattice points (the values of the axes of
        LATTICE_KEYS: the points of one planform share its tables)."""
        analysis = ANALYSES[self.analysis]
        family = next((a for a in self.axes if a.key == "aero.unsteady"), None)
        models = family.values.tolist() if family else [self.base["aero"]["unsteady"]]
        planforms = math.prod(len(a.values) for a in self.axes if a.key in LATTICE_KEYS)
        return sum(self.size / len(models) * analysis.point_seconds[model]
                   + (planforms * analysis.planform_seconds if model == "dlm" else 0.0)
                   for model in models)

    def case(self, index: int) -> Case:
        """The validated case of point ``index`` (C order over the axes)."""
        raw = self.base
        for axis, i in zip(self.axes, np.unravel_index(index, self.shape), strict=True):
            value = axis.values[i]
            raw = put_path(raw, axis.parts, value.item() if isinstance(value, np.generic)
                           else value)
        return load_case(raw)

    def cases(self, start: int = 0, stop: int | None = None) -> Iterator[Case]:
        """The cases of points ``start`` to ``stop``, one at a time (never all in memory)."""
        for index in range(start, self.size if stop is None else stop):
            yield self.case(index)

    def check_points(self) -> None:
        """Every point's case is valid; a bad point raises naming the axis values."""
        for index in range(self.size):
            try:
                self.case(index)
            except CaseError as exc:
                raise CaseError(f"studies.{self.name} at {self.describe(index)}: {exc}") from None

    def describe(self, index: int) -> str:
        """Point ``index`` as ``key = value, ...`` over the axes (for messages)."""
        return ", ".join(f"{a.key} = {a.values[i]}" for a, i in
                         zip(self.axes, np.unravel_index(index, self.shape), strict=True))

    def definition(self) -> dict[str, Any]:
        """The study's canonical definition: what its results depend on, nothing else
        (not its name, not its chunk size), with every default filled in."""
        return {"analysis": self.analysis, "base": self.base, "options": self.options,
                "axes": [[a.key, a.values.tolist()] for a in self.axes]}  # in their order

    @property
    def digest(self) -> str:
        """SHA-256 of the canonical definition and of the solver's source (SOURCE_DIGEST):
        equal digests, equal results; a changed solver makes every result stale."""
        text = json.dumps(self.definition(), sort_keys=True, allow_nan=False)
        return hashlib.sha256(f"{SOURCE_DIGEST}\n{text}".encode()).hexdigest()

    def _point(self, index: int) -> tuple[dict[str, np.ndarray], str]:
        spec = ANALYSES[self.analysis]
        try:
            values, status = spec.run(self.case(index), self.options)
        # A sweep of hours must survive one bad point: any solver error is flagged.
        except Exception as exc:
            _LOG.warning("studies.%s point %d (%s): failed: %s: %s", self.name, index,
                         self.describe(index), type(exc).__name__, exc)
            values, status = spec.failed(self.options), "failed"
        return values, status

    def _points(self, start: int, stop: int) -> list[tuple[dict[str, np.ndarray], str]]:
        """Points ``start`` to ``stop``: solved together (the batched solvers) if the
        analysis can; if any of them fails, one by one, so the others still come out."""
        spec = ANALYSES[self.analysis]
        try:
            rows = spec.run_many(list(self.cases(start, stop)), self.options)
        except Exception:
            rows = [self._point(i) for i in range(start, stop)]
        for index, (_, status) in zip(range(start, stop), rows, strict=True):
            if status == "not_converged":
                _LOG.warning("studies.%s point %d (%s): not converged", self.name, index,
                             self.describe(index))
        return rows

    def run(self, start: int = 0, stop: int | None = None) -> xr.Dataset:
        """Results of points ``start`` to ``stop`` along a ``point`` dimension.

        A point whose solver raises does not stop the others: it gets the status
        ``failed`` and NaN values, and a warning with the reason goes to the log, as
        does every ``not_converged`` point.
        """
        stop = self.size if stop is None else stop
        rows = self._points(start, stop)
        spec = ANALYSES[self.analysis]
        data = {}
        for name, out in spec.outputs.items():
            stacked = np.stack([values[name] for values, _ in rows])
            data[name] = (("point", *out.dims), stacked.astype(str) if out.text
                          else stacked.astype(float), _attrs(out))
        data["status"] = ("point", np.array([STATUS[s] for _, s in rows], dtype=np.int8),
                          _status_attrs())
        import xarray as xr

        ds = xr.Dataset(data, coords={"point": np.arange(start, stop)})
        return _annotate(ds, self)


def _show_name(name: Any) -> str:
    text = name if isinstance(name, str) and name.isprintable() else repr(name)
    text = text.encode("ascii", "backslashreplace").decode("ascii")
    return text if len(text) <= 40 else text[:37] + "..."


def _axes(where: str, base: dict[str, Any], raw: Any) -> tuple[Axis, ...]:
    """The axes of a config (a mapping key -> values) or of a definition (the same as a
    list of [key, values] pairs, which keeps the order through sorted JSON)."""
    if isinstance(raw, list) and all(isinstance(p, list) and len(p) == 2 for p in raw):
        raw = dict(raw)
    if not isinstance(raw, Mapping):
        raise CaseError(f"{where}.axes: must be a mapping of case key -> values")
    axes: list[Axis] = []
    for key, spec in raw.items():
        try:
            parts, rule = resolve_path(base, key)
        except CaseError as exc:
            raise CaseError(f"{where}.axes.{_show_name(key)}: {exc}") from None
        canonical = join_path(parts)
        values = axis_values(f"{where}.axes.{key}", spec)
        if _is_float_key(rule) and values.dtype.kind in "iu":
            values = values.astype(float)  # 10 and 10.0 are one value (and one study)
        if len({v if isinstance(v, str | bool) else float(v) for v in values.tolist()}
               ) != len(values):
            raise CaseError(f"{where}.axes.{key}: a value is given twice; give each once")
        for other in axes:
            if other.key == canonical:
                raise CaseError(f"{where}.axes.{key}: sets {canonical}, as the axis "
                                f"{other.key} does; give each key one axis")
        axes.append(Axis(tuple(parts), values, rule))
    return tuple(axes)


def _is_float_key(rule: Any) -> bool:
    return not getattr(rule, "integer", True)


def _attrs(out: Any) -> dict[str, str]:
    return ({"long_name": out.long_name} | ({} if out.text else {"units": out.units})
            | ({"symbol": out.symbol} if out.symbol else {})
            | ({"comment": f"NaN: {out.none}"} if out.none else {}))


def _status_attrs() -> dict[str, Any]:
    return {"flag_values": np.array(list(STATUS.values()), dtype=np.int8),
            "flag_meanings": " ".join(STATUS), "long_name": "point status"}


def _annotate(ds: xr.Dataset, study: Study) -> xr.Dataset:
    """Output coordinates and the CF global attributes, with the study's definition."""
    spec = ANALYSES[study.analysis]
    dims = {d for out in spec.outputs.values() for d in out.dims}
    ds = ds.assign_coords({d: (d, DIMS[d][0](study.options), DIMS[d][1]) for d in sorted(dims)})
    ds.attrs.update(
        **cf_attrs(f"wingstore study {study.name}: {spec.doc}",
                   "the study's definition is in the attribute study (JSON)"),
        analysis=study.analysis,
        study_name=study.name,
        study_digest=study.digest,
        study=json.dumps(study.definition(), sort_keys=True, allow_nan=False),
    )
    return ds


def gather(study: Study, chunks: Sequence[xr.Dataset]) -> xr.Dataset:
    """Combine chunk results into one Dataset with a dimension per sweep axis.

    Each chunk must carry this study's digest (a chunk of another study, or of an
    earlier definition of this one, is refused); the point index runs in C order over
    the axes (:meth:`Study.case`), so each variable is reshaped from (point, ...) to
    (axis 1, axis 2, ..., ...).
    """
    for chunk in chunks:
        if chunk.attrs.get("study_digest") != study.digest:
            raise CaseError(f"studies.{study.name}: a chunk was computed for "
                            f"{chunk.attrs.get('study_name', 'another study')!r} with another "
                            "definition; delete results/" + study.name + "/ and run again")
    import xarray as xr

    ds = xr.concat(chunks, dim="point", data_vars="all", coords="minimal",
                   compat="override", combine_attrs="override").sortby("point")
    if not np.array_equal(ds["point"], np.arange(study.size)):
        raise CaseError(f"studies.{study.name}: the chunks do not cover every point once")
    coords = {a.dim: (a.dim, a.coordinate, a.attrs) for a in study.axes}
    coords.update({name: c for name, c in ds.coords.items() if name != "point"})
    data = {name: ((*study.dims, *var.dims[1:]),
                   var.values.reshape(*study.shape, *var.shape[1:]), var.attrs)
            for name, var in ds.data_vars.items()}
    return xr.Dataset(data, coords=coords, attrs=ds.attrs)


def mode_branch(ds: xr.Dataset, x: str, label: str) -> xr.DataArray:
    """Of a gathered ``modes`` study: the ascending-order frequency branch that is the
    mode ``label`` ("1st bending", ...) at the first value of axis ``x``, along ``x``.

    Following a branch rather than a label keeps curves continuous where modes veer and
    exchange character (their strain-energy labels then swap between branches).  NaN
    where no mode has that label at the first ``x``.

    Examples
    --------
    >>> import xarray as xr
    >>> ds = xr.Dataset({"frequency": (("R", "mode"), [[1.0, 2.0], [1.5, 1.8]]),
    ...                  "mode_label": (("R", "mode"), [["a", "b"], ["b", "a"]])})
    >>> mode_branch(ds, "R", "b").values.tolist()
    [2.0, 1.8]
    """
    first = ds["mode_label"].isel({x: 0}, drop=True) == label
    return ds["frequency"].isel(mode=first.argmax("mode")).where(first.any("mode"))

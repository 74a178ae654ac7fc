"""Declarative figures: the ``plots:`` section of the pipeline config, drawn from gathered
study datasets with xarray and matplotlib (config/README.md documents every key).

A plot is a list of *layers*, each one variable of one study against a dimension (or
another variable), one curve per combination of the ``lines`` dimensions; or a ``map``
(filled contours of a variable over two dimensions).  Units and axis labels come from the
data's attributes.  Curves differ in colour (Okabe & Ito's colour-blind-safe palette) and
in line style, so that no two curves of a figure look alike; legends sit outside the
axes; points that did not converge are ringed and failed points crossed.  Figures that
need more than this (mode-branch following, V-g diagrams) are the ``kind``s of
:mod:`wingstore.report.figures`, registered in :data:`KINDS`.

:func:`check_plot` checks a plot against the studies it reads (every study, dimension
and variable exists) before any job runs.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..case import CaseError
from ..study import STATUS

if TYPE_CHECKING:  # drawing imports them (pyplot()); checking a config needs neither
    import matplotlib.pyplot as plt
    import xarray as xr

__all__ = ["KINDS", "PALETTE", "check_plot", "pyplot", "render", "save"]

Datasets = Mapping[str, "xr.Dataset"]


def pyplot():
    """matplotlib's pyplot on the Agg backend (files only, no display), imported when a
    figure is drawn: the config checks of every run import this module, not matplotlib."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot

    return matplotlib.pyplot


#: Okabe & Ito (2008), "Color universal design", without its yellow (too pale on white).
PALETTE = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000")
LINESTYLES = ("-", "--", ":", "-.")
MARKERS = ("o", "s", "^", "v", "D", "P", "X", "*")

#: The keys of a plot and what each means (config/README.md is written from these).
PLOT_KEYS = {
    "title": "the title drawn over the figure (default: the plot's name)",
    "caption": "required: the caption, printed beside the figure in the report and kept in "
               "the PNG and PDF metadata; state every choice the figure rests on",
    "kind": "line (default), map (filled contours of z over x and y), branches (natural "
            "frequency branches followed through veering, from a modes study) or vg "
            "(frequency and damping of the p-k roots, from a vg study)",
    "layers": "required: the list of layers (below), drawn in order",
    "panels": "a dimension: one panel per value, side by side",
    "xlabel": "the x axis label (default: the variable's symbol, long name and units)",
    "ylabel": "the y axis label (default: from the first layer's y)",
    "xlim": "[lo, hi] of the x axis", "ylim": "[lo, hi] of the y axis",
    "xscale": "linear, log or symlog", "yscale": "linear, log or symlog",
}
#: The keys of a layer.
LAYER_KEYS = {
    "study": "required: the study whose gathered dataset the layer draws",
    "x": "the dimension (or variable) along the x axis",
    "y": "the variable on the y axis (line, map)",
    "z": "the variable of a map's contours",
    "lines": "the dimensions of which every combination of values is one curve (default: "
             "every dimension but x); the first sets the colour, the second the line style, "
             "the third the marker",
    "select": "{dimension: value or [values]}: the part of the study drawn",
    "where": "all (default) or critical: only the points whose status is converged or "
             "not_converged (not diverged first)",
    "label": "a prefix of the layer's legend entries",
    "color": "a fixed colour for the layer (its first lines dimension then sets the style)",
    "linestyle": "a fixed line style (-, --, :, -.)",
    "scale": "a factor on the drawn values (e.g. 1.0e-5)",
    "points": "true: markers only, no line (for points such as meetings): coloured by the "
              "first lines dimension, open or filled by the second",
    "marker": "the marker of a points layer (o, s, ^, v, D, ...)",
    "end_at": "a meeting study: each curve is continued to its meeting with divergence, "
              "found directly (Fig. 11)",
    "labels": "branches plots: the natural-mode labels whose branches are drawn",
}
WHERE = ("all", "critical")
#: The layer keys each kind of plot needs.
REQUIRED = {"line": ("x", "y"), "map": ("x", "y", "z"), "branches": ("x", "labels"),
            "vg": ("x",)}
SCALES = ("linear", "log", "symlog")


# ------------------------------------------------------------------ checking
def _fail(where: str, message: str) -> CaseError:
    return CaseError(f"{where}: {message}")


def check_plot(name: str, spec: Any, studies: Mapping[str, Any]) -> None:
    """Raise a one-line CaseError for anything in plot ``name`` that cannot be drawn from
    ``studies`` ({name: Study}): before any job, not after the solves."""
    from . import figures  # the coded kinds check their own layers

    where = f"plots.{name}"
    if not isinstance(spec, Mapping):
        raise _fail(where, "must be a mapping with keys " + ", ".join(PLOT_KEYS))
    for key in spec:
        if key not in PLOT_KEYS:
            raise _fail(f"{where}.{key}", f"unknown key; allowed: {', '.join(PLOT_KEYS)}")
    if not isinstance(spec.get("caption"), str) or not spec["caption"].strip():
        raise _fail(f"{where}.caption", "required: a non-empty string (the caption that "
                    "states the choices the figure rests on)")
    kind = spec.get("kind", "line")
    if kind not in KINDS:
        raise _fail(f"{where}.kind", f"{kind!r}: must be one of {', '.join(KINDS)}")
    for key in ("xscale", "yscale"):
        if key in spec and spec[key] not in SCALES:
            raise _fail(f"{where}.{key}", f"{spec[key]!r}: must be one of {', '.join(SCALES)}")
    for key in ("xlim", "ylim"):
        lim = spec.get(key)
        if lim is not None and not (isinstance(lim, list) and len(lim) == 2 and all(
                isinstance(v, int | float) and not isinstance(v, bool) for v in lim)
                and lim[0] < lim[1]):
            raise _fail(f"{where}.{key}", f"{lim!r}: must be [lo, hi] with lo < hi")
    layers = spec.get("layers")
    if not isinstance(layers, list) or not layers:
        raise _fail(f"{where}.layers", "required: a non-empty list of layers")
    for i, layer in enumerate(layers):
        _check_layer(f"{where}.layers[{i}]", layer, studies, kind, spec.get("panels"))
    if kind in figures.CODED:
        figures.CODED[kind].check(where, spec, studies)


def _study_names(study: Any) -> tuple[set[str], set[str]]:
    """The dimensions and the variables a study's gathered dataset will have."""
    from ..study import ANALYSES

    analysis = ANALYSES[study.analysis]
    dims = set(study.dims) | {d for out in analysis.outputs.values() for d in out.dims}
    return dims, set(analysis.outputs) | {"status"}


def _check_layer(where: str, layer: Any, studies: Mapping[str, Any], kind: str,
                 panels: Any) -> None:
    if not isinstance(layer, Mapping):
        raise _fail(where, "must be a mapping with keys " + ", ".join(LAYER_KEYS))
    for key in layer:
        if key not in LAYER_KEYS:
            raise _fail(f"{where}.{key}", f"unknown key; allowed: {', '.join(LAYER_KEYS)}")
    name = layer.get("study")
    if name not in studies:
        raise _fail(f"{where}.study", f"{name!r}: no such study; configured: "
                    f"{', '.join(studies)}")
    dims, variables = _study_names(studies[name])
    need = {"x": dims | variables, "y": variables | dims, "z": variables}
    for key in REQUIRED[kind]:
        if key not in layer:
            raise _fail(f"{where}.{key}", f"required for a {kind} plot")
    for key, allowed in need.items():
        if key in layer and layer[key] not in allowed:
            raise _fail(f"{where}.{key}", f"{layer[key]!r}: study {name} has no such "
                        f"{'variable' if key == 'z' else 'dimension or variable'}; it has "
                        f"{', '.join(sorted(allowed))}")
    for dim in _as_list(layer.get("lines", [])) + ([panels] if panels else []):
        if dim not in dims:
            raise _fail(f"{where}.lines", f"{dim!r}: study {name} has no such dimension; "
                        f"it has {', '.join(sorted(dims))}")
    select = layer.get("select", {})
    if not isinstance(select, Mapping):
        raise _fail(f"{where}.select", "must be a mapping of dimension -> value")
    for dim in select:
        if dim not in dims:
            raise _fail(f"{where}.select.{dim}", f"study {name} has no such dimension; it "
                        f"has {', '.join(sorted(dims))}")
        axis = next((a for a in studies[name].axes if a.dim == dim), None)
        wanted = select[dim] if isinstance(select[dim], list) else [select[dim]]
        for value in wanted if axis is not None else ():
            if value not in axis.values.tolist():
                raise _fail(f"{where}.select.{dim}", f"{value!r} is not a value of the "
                            f"axis; its values: {', '.join(map(str, axis.values.tolist()))}")
    if layer.get("where", "all") not in WHERE:
        raise _fail(f"{where}.where", f"{layer['where']!r}: must be one of {', '.join(WHERE)}")
    if "linestyle" in layer and layer["linestyle"] not in LINESTYLES:
        raise _fail(f"{where}.linestyle", f"{layer['linestyle']!r}: must be one of "
                    f"{', '.join(LINESTYLES)}")
    if "marker" in layer and layer["marker"] not in MARKERS:
        raise _fail(f"{where}.marker", f"{layer['marker']!r}: must be one of "
                    f"{', '.join(MARKERS)}")
    if "end_at" in layer:
        other = layer["end_at"]
        if other not in studies or studies[other].analysis != "meeting":
            raise _fail(f"{where}.end_at", f"{other!r}: must name a study of analysis "
                        "'meeting'")


def _as_list(value: Any) -> list[str]:
    return [value] if isinstance(value, str) else list(value)


# ------------------------------------------------------------------ drawing
@dataclass
class _Legend:
    """Legend entries of a figure, each once, in drawing order."""

    handles: dict[str, Any]

    def add(self, label: str, handle: Any) -> None:
        self.handles.setdefault(label, handle)


def axis_label(da: xr.DataArray | xr.Variable, fallback: str) -> str:
    """``symbol, long name [units]`` from a variable's attributes (the long name cut to
    fit an axis)."""
    attrs = da.attrs
    units = attrs.get("units", "")
    name = attrs.get("long_name") or fallback
    name = name if len(name) <= 48 else name[:45].rsplit(" ", 1)[0] + "..."
    text = f"{attrs['symbol']}, {name}" if attrs.get("symbol") else name
    shown = {"1": "", "degree": "deg", "m s-1": "m/s"}.get(units, units)
    return f"{text} [{shown}]" if shown else text


def value_label(ds: xr.Dataset, dim: str, value: Any) -> str:
    """``R = 100``, ``Λ = -30°``, ``R → 0`` for one value of a dimension."""
    attrs = ds[dim].attrs if dim in ds else {}
    symbol = attrs.get("symbol") or dim
    if isinstance(value, np.generic):
        value = value.item()
    if attrs.get("bare"):  # the values name themselves (mode-branch labels)
        return str(value)
    if dim == "shear_ratio" and value == 0:
        return "R → 0"
    text = f"{value:g}" if isinstance(value, float) else str(value)
    return f"{symbol} = {text}" + ("°" if attrs.get("units") == "degree" else "")


def _selected(ds: xr.Dataset, layer: Mapping[str, Any]) -> xr.Dataset:
    return ds.sel(layer.get("select", {})) if layer.get("select") else ds


def _masked(ds: xr.Dataset, var: str, where: str) -> xr.DataArray:
    """``var`` where it can be drawn: everywhere, or (``critical``) where the point's
    instability is the one plotted (converged or not converged, not diverged first)."""
    da = ds[var]
    if where == "critical":
        da = da.where(ds["status"].isin([STATUS["converged"], STATUS["not_converged"]]))
    return da


def _style(index: tuple[int, ...], sizes: tuple[int, ...], fixed_color: str | None,
           fixed_style: str | None) -> dict[str, Any]:
    """Colour by the first lines dimension, line style by the second, marker by the
    third; a layer's fixed colour or line style shifts the others up one place, and a
    dimension with more values than colours moves on to the next line style."""
    slots, counts = list(index), list(sizes)
    overflow, per_style = 0, 1
    if fixed_color:
        color = fixed_color
    else:
        i, n = (slots.pop(0), counts.pop(0)) if slots else (0, 1)
        color, overflow, per_style = (PALETTE[i % len(PALETTE)], i // len(PALETTE),
                                      -(-n // len(PALETTE)))
    j = 0 if fixed_style or not slots else slots.pop(0)
    style = fixed_style or LINESTYLES[(j * per_style + overflow) % len(LINESTYLES)]
    marker = MARKERS[(slots.pop(0) if slots else 0) % len(MARKERS)]
    return {"color": color, "linestyle": style, "marker": marker}


def _combos(ds: xr.Dataset, dims: Sequence[str]) -> list[tuple[dict[str, Any], tuple]]:
    values = [ds[d].values for d in dims]
    out = []
    for index in itertools.product(*(range(len(v)) for v in values)):
        out.append(({d: v[i] for d, v, i in zip(dims, values, index, strict=True)}, index))
    return out


def _line_layer(ax: Any, ds: xr.Dataset, layer: Mapping[str, Any], legend: _Legend,
                data: Datasets) -> None:
    ds = _selected(ds, layer)
    x, y = layer["x"], layer["y"]
    scale = float(layer.get("scale", 1.0))
    da = _masked(ds, y, layer.get("where", "all")) * scale
    along = [d for d in (x,) if d in da.dims]
    lines = _as_list(layer.get("lines", [d for d in da.dims if d not in along]))
    prefix = layer.get("label", "")
    for sel, index in _combos(ds, lines):
        one = da.sel(sel)
        xs = (ds[x].sel(sel) if x in ds.data_vars else ds[x]).values * 1.0
        ys = one.values * 1.0
        if layer.get("end_at"):
            xs, ys = _extended(xs, ys, data[layer["end_at"]], sel, scale)
        style = _style(index, tuple(ds.sizes[d] for d in lines), layer.get("color"),
                       layer.get("linestyle"))
        label = ", ".join([prefix] * bool(prefix) + [value_label(ds, d, v)
                                                    for d, v in sel.items()])
        if layer.get("points"):
            filled = len(index) > 1 and index[1] % 2 == 1
            handle = ax.plot(xs, ys, linestyle="none", marker=layer.get("marker", "o"),
                             color=style["color"], markersize=8,
                             markerfacecolor=style["color"] if filled else "none")[0]
        else:
            handle = ax.plot(xs, ys, color=style["color"], linestyle=style["linestyle"],
                             marker=style["marker"], markersize=3, linewidth=1.4)[0]
        legend.add(label or y, handle)
        _status_marks(ax, ds, sel, x, xs, ys, legend)


def _extended(xs: np.ndarray, ys: np.ndarray, meeting: xr.Dataset, sel: Mapping[str, Any],
              scale: float) -> tuple[np.ndarray, np.ndarray]:
    """A flutter curve continued to its meeting with divergence (found directly, not on the
    grid): the grid points on the flutter-critical side, then the meeting point."""
    shared = {d: v for d, v in sel.items() if d in meeting.dims}
    point = meeting.sel(shared)
    x_m, y_m = float(point["meeting_sweep"]), float(point["meeting_speed"]) * scale
    if not np.isfinite(x_m):
        return xs, ys
    keep = xs > x_m
    order = np.argsort(np.append(xs[keep], x_m))
    return np.append(xs[keep], x_m)[order], np.append(ys[keep], y_m)[order]


def _status_marks(ax: Any, ds: xr.Dataset, sel: Mapping[str, Any], x: str, xs: np.ndarray,
                  ys: np.ndarray, legend: _Legend) -> None:
    """Ring the points that did not converge; cross the failed ones on the x axis."""
    if "status" not in ds or x not in ds.dims:
        return
    status = ds["status"].sel({d: v for d, v in sel.items() if d in ds["status"].dims})
    if status.dims != (x,):
        return
    flags = status.values
    xs = ds[x].values
    ys = ys[: xs.size] if ys.size >= xs.size else np.full(xs.size, np.nan)
    loose = flags == STATUS["not_converged"]
    if loose.any():
        legend.add("not converged", ax.plot(xs[loose], ys[loose], linestyle="none",
                                            marker="o", markersize=9, markerfacecolor="none",
                                            markeredgecolor="black")[0])
    failed = flags == STATUS["failed"]
    if failed.any():
        legend.add("failed (see logs/solve/)", ax.plot(
            xs[failed], np.zeros(failed.sum()), linestyle="none", marker="x", color="red",
            markersize=9, transform=ax.get_xaxis_transform(), clip_on=False)[0])


def _map_layer(ax: Any, ds: xr.Dataset, layer: Mapping[str, Any], legend: _Legend,
               data: Datasets) -> None:
    ds = _selected(ds, layer)
    z = _masked(ds, layer["z"], layer.get("where", "all")) * float(layer.get("scale", 1.0))
    z = z.transpose(layer["y"], layer["x"])
    mesh = ax.contourf(ds[layer["x"]].values, ds[layer["y"]].values, z.values, levels=12,
                       cmap="viridis")
    lines = ax.contour(ds[layer["x"]].values, ds[layer["y"]].values, z.values, levels=12,
                       colors="white", linewidths=0.5)
    ax.clabel(lines, fontsize="x-small", fmt="%.0f")
    bar = ax.figure.colorbar(mesh, ax=ax)
    bar.set_label(axis_label(ds[layer["z"]], layer["z"]))


_LAYER_DRAW: dict[str, Callable[..., None]] = {"line": _line_layer, "map": _map_layer}


def _default_labels(ax: Any, spec: Mapping[str, Any], data: Datasets) -> None:
    first = spec["layers"][0]
    ds = data[first["study"]]
    if "xlabel" in spec or first["x"] in ds.variables:
        ax.set_xlabel(spec.get("xlabel") or axis_label(ds[first["x"]], first["x"]))
    y = first.get("y")
    if "ylabel" in spec or (y in ds.variables):
        ax.set_ylabel(spec.get("ylabel") or axis_label(ds[y], y))


def render(name: str, spec: Mapping[str, Any], data: Datasets) -> plt.Figure:
    """Draw plot ``name`` of the config from the gathered studies ``data``."""
    from .figures import CODED

    kind = spec.get("kind", "line")
    return CODED[kind].render(name, spec, data) if kind in CODED else render_lines(
        name, spec, data)


def render_lines(name: str, spec: Mapping[str, Any], data: Datasets) -> plt.Figure:
    """A ``line`` or ``map`` plot: every layer on each panel, one legend outside."""
    kind = spec.get("kind", "line")
    panels = spec.get("panels")
    first = data[spec["layers"][0]["study"]]
    values = first[panels].values if panels else [None]
    fig, axes = pyplot().subplots(1, len(values), figsize=(4.2 * len(values) + 3.2, 4.6),
                                  squeeze=False, layout="constrained")
    legend = _Legend({})
    for ax, value in zip(axes[0], values, strict=True):
        for layer in spec["layers"]:
            ds = data[layer["study"]]
            if value is not None:
                ds = ds.sel({panels: value})
            _LAYER_DRAW[kind](ax, ds, layer, legend, data)
        if value is not None:
            ax.set_title(value_label(first, panels, value), fontsize="medium")
        _default_labels(ax, spec, data)
        ax.set(xscale=spec.get("xscale", "linear"), yscale=spec.get("yscale", "linear"))
        if spec.get("xlim"):
            ax.set_xlim(spec["xlim"])
        if spec.get("ylim"):
            ax.set_ylim(spec["ylim"])
        ax.grid(True, linewidth=0.3)
    if legend.handles:
        fig.legend(list(legend.handles.values()), list(legend.handles),
                   loc="outside right center", fontsize="small", frameon=False)
    fig.suptitle(spec.get("title", name), fontsize="medium")
    return fig


def save(fig: plt.Figure, stem: str | Path, caption: str = "") -> None:
    """PNG and PDF with fixed metadata (no dates, no version strings): reproducible files.
    The caption travels in the files' metadata; the report prints it beside the figure."""
    fig.savefig(f"{stem}.png", dpi=110, metadata={"Software": None, "Description": caption})
    # the PDF keeps the layout just computed for the PNG: with any layout engine, even
    # "none" (a placeholder engine), savefig draws the whole figure once more before
    # drawing it (to lay it out); None removes the engine (a third of the PDF's time)
    fig.set_layout_engine(None)
    fig.savefig(f"{stem}.pdf", metadata={"Creator": None, "Producer": None,
                                         "CreationDate": None, "Subject": caption})
    pyplot().close(fig)


#: Every kind of plot: the layer drawers here, and the coded figures.
KINDS = ("line", "map", "branches", "vg")


def keys_markdown() -> str:
    """The plot and layer keys as markdown tables (config/README.md is written from this)."""
    rows = ["| plot key | meaning |", "|---|---|"]
    rows += [f"| `{k}` | {v} |" for k, v in PLOT_KEYS.items()]
    rows += ["", "| layer key | meaning |", "|---|---|"]
    rows += [f"| `{k}` | {v} |" for k, v in LAYER_KEYS.items()]
    return "\n".join(rows)

"""The figure kinds that need code beyond :mod:`wingstore.report.plots`: natural-frequency
branches followed through veering (``branches``) and V-f / V-g diagrams (``vg``).

Each kind checks its layers (``check``) and draws a whole figure (``render``) with the
styles, legends and status marks of :mod:`wingstore.report.plots`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from ..case import CaseError
from ..study import mode_branch
from . import plots

if TYPE_CHECKING:
    import matplotlib.pyplot as plt

__all__ = ["CODED"]


def _check_branches(where: str, spec: Mapping[str, Any], studies: Mapping[str, Any]) -> None:
    for i, layer in enumerate(spec["layers"]):
        if studies[layer["study"]].analysis != "modes":
            raise CaseError(f"{where}.layers[{i}].study: a branches plot draws a study of "
                            f"analysis 'modes', not {studies[layer['study']].analysis!r}")
        labels = layer["labels"]
        if not (isinstance(labels, list) and labels and all(isinstance(s, str) for s in labels)):
            raise CaseError(f"{where}.layers[{i}].labels: must be a list of mode labels "
                            "such as '1st bending'")


def _branches(name: str, spec: Mapping[str, Any], data: plots.Datasets) -> plt.Figure:
    """Frequency branches named by their character at the first x (study.mode_branch),
    drawn as a line plot with a ``branch`` dimension."""
    import xarray as xr

    virtual: dict[str, xr.Dataset] = {}
    layers = []
    for i, layer in enumerate(spec["layers"]):
        ds = data[layer["study"]]
        branch = xr.concat([mode_branch(ds, layer["x"], label) for label in layer["labels"]],
                           dim=xr.DataArray(layer["labels"], dims="branch"))
        branch.attrs = ds["frequency"].attrs
        key = f"{layer['study']}#{i}"
        virtual[key] = xr.Dataset({"frequency": branch, "status": ds["status"]},
                                  attrs=ds.attrs)
        virtual[key]["branch"].attrs.update(bare="true", long_name="mode branch")
        layers.append({**{k: v for k, v in layer.items() if k != "labels"}, "study": key,
                       "y": "frequency", "lines": ["branch", *plots._as_list(
                           layer.get("lines", []))]})
    return plots.render_lines(name, {**spec, "kind": "line", "layers": layers},
                              {**data, **virtual})


def _check_vg(where: str, spec: Mapping[str, Any], studies: Mapping[str, Any]) -> None:
    for i, layer in enumerate(spec["layers"]):
        if studies[layer["study"]].analysis != "vg":
            raise CaseError(f"{where}.layers[{i}].study: a vg plot draws a study of "
                            f"analysis 'vg', not {studies[layer['study']].analysis!r}")
        if layer["x"] not in ("speed", "speed_parameter"):
            raise CaseError(f"{where}.layers[{i}].x = {layer['x']!r}: must be speed or "
                            "speed_parameter")


def _vg(name: str, spec: Mapping[str, Any], data: plots.Datasets) -> plt.Figure:
    """Frequency (top) and damping (bottom) of each root against speed; roots differ in
    colour, the values of the ``lines`` dimensions in line style; roots that did not
    converge at a speed are ringed."""
    fig, (ax_f, ax_g) = plots.pyplot().subplots(2, 1, sharex=True, figsize=(8.4, 6.6),
                                                layout="constrained")
    legend = plots._Legend({})
    curve = 0  # every (layer, lines value) gets a line style of its own; roots a colour
    for layer in spec["layers"]:
        ds = plots._selected(data[layer["study"]], layer)
        lines = plots._as_list(layer.get("lines", []))
        for sel, _ in plots._combos(ds, lines):
            one = ds.sel(sel)
            xs = one[layer["x"]].values if layer["x"] in one.data_vars else one["speed"].values
            for j in range(one.sizes["root"]):
                root = one.isel(root=j)
                style = plots._style((j, curve), (one.sizes["root"], 1), None, None)
                label = ", ".join([str(root["root_label"].values)]
                                  + ([layer["label"]] if layer.get("label") else [])
                                  + [plots.value_label(ds, d, v) for d, v in sel.items()])
                for ax, var in ((ax_f, "frequency"), (ax_g, "damping")):
                    handle = ax.plot(xs, root[var].values, color=style["color"],
                                     linestyle=style["linestyle"], linewidth=1.3)[0]
                    loose = root["root_converged"].values == 0
                    if loose.any():
                        legend.add("root not converged", ax.plot(
                            xs[loose], root[var].values[loose], linestyle="none", marker="o",
                            markersize=8, markerfacecolor="none", markeredgecolor="black")[0])
                legend.add(label, handle)
            curve += 1
    first = data[spec["layers"][0]["study"]]
    x = spec["layers"][0]["x"]
    ax_g.axhline(0.0, color="black", linewidth=0.8)
    ax_f.set_ylabel(plots.axis_label(first["frequency"], "frequency"))
    ax_g.set_ylabel(plots.axis_label(first["damping"], "damping g"))
    ax_g.set_xlabel(spec.get("xlabel") or plots.axis_label(first[x], x))
    for ax in (ax_f, ax_g):
        ax.grid(True, linewidth=0.3)
    if spec.get("xlim"):
        ax_g.set_xlim(spec["xlim"])
    if spec.get("ylim"):
        ax_g.set_ylim(spec["ylim"])
    fig.legend(list(legend.handles.values()), list(legend.handles), loc="outside right center",
               fontsize="small", frameon=False)
    fig.suptitle(spec.get("title", name), fontsize="medium")
    return fig


@dataclass(frozen=True)
class Coded:
    """A coded figure kind: its extra checks and its renderer."""

    check: Callable[[str, Mapping[str, Any], Mapping[str, Any]], None]
    render: Callable[[str, Mapping[str, Any], plots.Datasets], plt.Figure]


CODED: dict[str, Coded] = {"branches": Coded(_check_branches, _branches),
                           "vg": Coded(_check_vg, _vg)}

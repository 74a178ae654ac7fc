"""The paper's figures, drawn from gathered study datasets (see config/config.yaml).

Each figure function takes ``{study name: Dataset}`` and returns a matplotlib
Figure; :func:`save` writes PNG and PDF with fixed metadata so that the files
are reproducible byte for byte.
"""

from __future__ import annotations

import itertools
import json
from collections.abc import Callable, Mapping
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import xarray as xr

from .case import load_case
from .study import STATUS, mode_branch

__all__ = ["FIGURES", "STUDY_ANALYSES", "render", "save"]

Datasets = Mapping[str, xr.Dataset]


def _label(dim: str, value: float) -> str:
    short = {"wing.sweep": "Λ", "wing.shear_ratio": "R", "tip_store.mass_ratio": "μ_T",
             "tip_store.offset": "ξ_T", "stores[0].position": "η_w",
             "stores[0].mass_ratio": "μ_w"}.get(dim, dim)
    if dim == "wing.shear_ratio" and value == 0:
        return "R → 0"
    return f"{short} = {value:g}" + ("°" if dim == "wing.sweep" else "")


def _curves(ax, da: xr.DataArray, x: str, style: dict[str, float] | None = None,
            prefix: str = "", **plot) -> None:
    """One line of ``da`` against ``x`` for every combination of its other dimensions."""
    others = [d for d in da.dims if d != x]
    for combo in itertools.product(*(da[d].values for d in others)):
        sel = dict(zip(others, combo, strict=True))
        label = ", ".join(_label(d, v) for d, v in sel.items())
        ax.plot(da[x].values, da.sel(sel).values, label=prefix + label, **plot)


def _lambda(ds: xr.Dataset) -> float:
    """b w_alpha of a study's base wing (docs/theory.md section 10), m/s."""
    wing = load_case(json.loads(ds.attrs["study"])["base"]).wing
    return 0.5 * wing.chord * wing.omega_alpha


def fig02(data: Datasets) -> plt.Figure:
    fig, ax = plt.subplots()
    for name, tag in (("fig02_goland", "AR 6.67 "), ("fig02_tip_weight_stand_in",
                                                      "AR 6.16 stand-in ")):
        _curves(ax, data[name]["divergence_pressure"] / 1e5, "wing.sweep", prefix=tag)
    ax.set(xlabel="sweep angle Λ [deg]", ylabel="(q_n)_div [10^5 N/m^2]", ylim=(0, 2.5))
    return fig


def _static(study: str) -> Callable[[Datasets], plt.Figure]:
    def draw(data: Datasets) -> plt.Figure:
        fig, ax = plt.subplots()
        _curves(ax, data[study]["theta_eff_ratio"], "eta")
        ax.set(xlabel="dimensionless wing span η", ylabel="θ_eff / θ_0")
        return fig
    return draw


def _frequencies(study: str, x: str, labels: tuple[str, ...] | int, xlabel: str
                 ) -> Callable[[Datasets], plt.Figure]:
    """Mode branches named ``labels`` at the first ``x`` (:func:`mode_branch`), or the
    ``labels`` lowest modes by number, where the first ``x`` is itself store-coupled."""
    def draw(data: Datasets) -> plt.Figure:
        ds = data[study]
        fig, ax = plt.subplots()
        if isinstance(labels, int):
            for k in range(labels):
                _curves(ax, ds["frequency"].isel(mode=k), x, prefix=f"mode {k + 1}: ")
        for label in () if isinstance(labels, int) else labels:
            _curves(ax, mode_branch(ds, x, label), x, prefix=f"{label}: ")
        ax.set(xlabel=xlabel, ylabel="frequency f [Hz]")
        return fig
    return draw


def _flutter(study: str, x: str, var: str, xlabel: str, ylabel: str,
             divergence: bool = False, as_lambda: bool = False
             ) -> Callable[[Datasets], plt.Figure]:
    """``as_lambda``: plot ``var`` / (b w_alpha), the paper's lambda_F."""
    def draw(data: Datasets) -> plt.Figure:
        ds = data[study]
        fig, ax = plt.subplots()
        scale = _lambda(ds) if as_lambda else 1.0
        # flutter is drawn where it is the critical instability, as in the paper's Fig. 11
        _curves(ax, ds[var].where(ds["status"] != STATUS["diverged_first"]) / scale, x)
        if divergence:  # stores do not change it: one curve per R
            div = ds["divergence_speed"].isel({d: 0 for d in ds["divergence_speed"].dims
                                               if d not in (x, "wing.shear_ratio")})
            _curves(ax, div, x, prefix="divergence, ", linestyle="--", color="black")
        ax.set(xlabel=xlabel, ylabel=ylabel)
        return fig
    return draw


def fig09(data: Datasets) -> plt.Figure:
    ds = data["fig09_vg_tip_weight"]
    lam = ds["speed"] / _lambda(ds)
    fig, (ax_f, ax_g) = plt.subplots(2, 1, sharex=True)
    for r in ds["wing.shear_ratio"].values:
        one = ds.sel({"wing.shear_ratio": r})
        style = "-" if r == 0 else "--"
        for j in range(one.sizes["root"]):
            label = f"{one['root_label'].values[j]}, {_label('wing.shear_ratio', r)}"
            ax_f.plot(lam, one["frequency"].isel(root=j), style, label=label)
            ax_g.plot(lam, one["damping"].isel(root=j), style)
    ax_g.axhline(0.0, color="black", linewidth=0.8)
    ax_f.set(ylabel="frequency f [Hz]")
    ax_g.set(xlabel="λ = V / (b ω_α)", ylabel="damping g",  # noqa: RUF001
             ylim=(-1.0, 0.5))
    return fig


BENDING = ("1st bending", "2nd bending")
FOUR = ("1st bending", "2nd bending", "1st torsion", "2nd torsion")

#: Figure id -> (studies it reads, function drawing it).
FIGURES: dict[str, tuple[tuple[str, ...], Callable[[Datasets], plt.Figure]]] = {
    "fig02": (("fig02_goland", "fig02_tip_weight_stand_in"), fig02),
    "fig03": (("fig03_tip_store_mass",), _static("fig03_tip_store_mass")),
    "fig04": (("fig04_tip_store_offset",), _static("fig04_tip_store_offset")),
    "fig05": (("fig05_wing_store_position",), _static("fig05_wing_store_position")),
    "fig06": (("fig06_shear_flexibility",), _frequencies(
        "fig06_shear_flexibility", "wing.shear_ratio", 4, "R = E / G'")),
    "fig07": (("fig07_store_mass",), _frequencies(
        "fig07_store_mass", "stores[0].mass_ratio", FOUR, "store mass ratio μ_w")),
    "fig08": (("fig08_tip_mass_and_store_position",), _frequencies(
        "fig08_tip_mass_and_store_position", "stores[0].position", BENDING,
        "wing store position η_w")),
    "fig09": (("fig09_vg_tip_weight",), fig09),
    "fig10": (("fig10_tip_weight_offset",), _flutter(
        "fig10_tip_weight_offset", "tip_store.offset", "flutter_speed",
        "tip-weight c.g. offset e_T = ξ_T", "λ_F = V_F / (b ω_α)",  # noqa: RUF001
        as_lambda=True)),
    "fig11": (("fig11_12_sweep",), _flutter("fig11_12_sweep", "wing.sweep", "flutter_speed",
                                            "sweep angle Λ [deg]", "V_F [m/s]",
                                            divergence=True)),
    "fig12": (("fig11_12_sweep",), _flutter("fig11_12_sweep", "wing.sweep", "flutter_frequency",
                                            "sweep angle Λ [deg]", "f_F [Hz]")),
    "fig13": (("fig13_14_store_position",), _flutter(
        "fig13_14_store_position", "stores[0].position", "flutter_speed",
        "wing store position η_w", "V_F [m/s]")),
    "fig14": (("fig13_14_store_position",), _flutter(
        "fig13_14_store_position", "stores[0].position", "flutter_frequency",
        "wing store position η_w", "f_F [Hz]")),
}


#: The analysis each study that a figure reads must have (checked before any job runs).
STUDY_ANALYSES = {
    "fig02_goland": "divergence", "fig02_tip_weight_stand_in": "divergence",
    "fig03_tip_store_mass": "static", "fig04_tip_store_offset": "static",
    "fig05_wing_store_position": "static", "fig06_shear_flexibility": "modes",
    "fig07_store_mass": "modes", "fig08_tip_mass_and_store_position": "modes",
    "fig09_vg_tip_weight": "vg", "fig10_tip_weight_offset": "flutter",
    "fig11_12_sweep": "flutter", "fig13_14_store_position": "flutter",
}


def render(figure: str, data: Datasets, caption: str) -> plt.Figure:
    """Draw ``figure`` (a key of FIGURES) with its caption under the axes."""
    fig = FIGURES[figure][1](data)
    ax = fig.axes[0]
    ax.grid(True, linewidth=0.3)
    ax.legend(fontsize="x-small", loc="best")
    fig.set_size_inches(6.4, 5.6)
    fig.text(0.02, 0.01, caption, fontsize="x-small", wrap=True, va="bottom")
    fig.subplots_adjust(bottom=0.3)
    return fig


def save(fig: plt.Figure, stem: str | Path) -> None:
    """PNG and PDF with fixed metadata (no dates, no version strings): reproducible files."""
    fig.savefig(f"{stem}.png", dpi=120, metadata={"Software": None})
    fig.savefig(f"{stem}.pdf", metadata={"Creator": None, "Producer": None,
                                         "CreationDate": None})
    plt.close(fig)

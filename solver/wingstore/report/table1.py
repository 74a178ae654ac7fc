"""The paper's Table 1: Goland-wing flutter, and the tip-weight wing beside its stand-in.

The published rows are those of the paper's Table 1 (Gern & Librescu 1998, p. 1127; the
exact rows from Goland 1945 and Goland & Luke 1948); docs/validation.md section 2 lists
them with their sources.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import asdict
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # checking a config imports this module; only the tables read data
    import xarray as xr

from ..case import Aero, CaseError, Flow

__all__ = ["DEFAULT_STUDIES", "check", "table1_markdown"]

#: Table 1's roles and the studies the config gives them by default (config key table1).
DEFAULT_STUDIES = {"goland": "table1_goland", "stand_in": "table1_stand_in"}
#: What each role's study must have: its analysis, dimensions, and the values the table
#: prints (the stand-in's e_T of cases I and II).  The Goland study may also have an axis
#: ``unsteady`` (aero.unsteady) with "strip" among its values; its "dlm" points are
#: printed as rows of their own, with the lattice (docs/theory.md section 7b).
NEEDS: dict[str, tuple[str, tuple[str, ...], dict[str, tuple[Any, ...]]]] = {
    "goland": ("flutter", ("terms",), {}),
    "stand_in": ("flutter", ("tip_store_offset", "terms"), {"tip_store_offset": (0.0, 0.1)}),
}
#: The lattice's dimensions (aero.panels_chordwise, aero.panels_spanwise, as axes).
LATTICE = ("panels_chordwise", "panels_spanwise")

#: Published rows, the paper's Table 1: (source, km/h, Hz).
GOLAND_ROWS = [
    ("Goland & Luke (1948), exact", 494.0, 11.25),
    ("paper, extended Galerkin n = 4", 492.3, 12.06),
    ("paper, extended Galerkin n = 7", 493.6, 12.02),
    ("COMBOF, 25 finite-difference stations", 483.1, 11.27),
]
TIP_WEIGHT_ROWS = {
    0.0: [("Goland & Luke (1948) case I, exact", 1054.0, 3.05),
          ("paper case I, n = 7", 1055.1, 3.46)],
    0.1: [("Goland & Luke (1948) case II, exact", 826.0, 3.05),
          ("paper case II, n = 7", 835.8, 3.26)],
}


def check(roles: Any, studies: Mapping[str, Any]) -> dict[str, str]:
    """The ``table1`` config key ({role: study}) checked against the studies, before any
    job: every role given, its study configured with the analysis, dimensions and values
    the table reads."""
    if not isinstance(roles, Mapping) or set(roles) != set(NEEDS):
        raise CaseError(f"table1 = {roles!r}: must map {', '.join(NEEDS)} to study names")
    for role, name in roles.items():
        analysis, dims, values = NEEDS[role]
        if name not in studies:
            raise CaseError(f"table1.{role}: needs the study {name!r} (analysis {analysis}); "
                            f"configured: {', '.join(studies)}")
        study = studies[name]
        if study.analysis != analysis:
            raise CaseError(f"studies.{name}.analysis = {study.analysis!r}: Table 1 reads it, "
                            f"so it must be {analysis!r}")
        for dim in dims:
            if dim not in study.dims:
                raise CaseError(f"studies.{name}.axes: Table 1 needs an axis {dim} "
                                f"(it has {', '.join(study.dims) or 'none'})")
        if role == "goland":
            values = {"unsteady": ("strip",)} if "unsteady" in study.dims else values
            extra = set(study.dims) - {"terms", "unsteady", *LATTICE}
            lattices = [a for a in study.axes if a.dim in LATTICE and len(a.values) > 1]
            if extra or lattices:
                what = sorted(extra) or [lattices[0].dim]
                raise CaseError(f"studies.{name}.axes: Table 1's Goland rows take only the "
                                "axes terms, aero.unsteady and one lattice (one value of "
                                f"aero.panels_chordwise, aero.panels_spanwise), not {what[0]}")
        for dim, wanted in values.items():
            axis = next(a for a in study.axes if a.dim == dim)
            missing = [v for v in wanted if v not in axis.values.tolist()]
            if missing:
                raise CaseError(f"studies.{name}.axes.{axis.key}: Table 1 needs the values "
                                f"{', '.join(map(str, wanted))}")
    return dict(roles)


def _row(source: str, speed_kmh: float, freq_hz: float, extra: str = "") -> str:
    return f"| {source} | {speed_kmh:.1f} | {freq_hz:.2f} | {extra} |"


def _variants(ds: xr.Dataset) -> list[dict[str, Any]]:
    """The points of the dimensions beyond the table's own (R, t/c): R -> 0 once."""
    extra = [d for d in ("shear_ratio", "plate_thickness_ratio") if d in ds.dims]
    points = [{}]
    for dim in extra:
        points = [{**p, dim: v} for p in points for v in ds[dim].values.tolist()]
    seen, out = set(), []
    for p in points:
        key = (p.get("shear_ratio", 0.0), 0.0 if p.get("shear_ratio", 0.0) == 0
               else p.get("plate_thickness_ratio", 0.0))
        if key not in seen:
            seen.add(key)
            out.append(p)
    return out


def _label(point: Mapping[str, Any]) -> str:
    r = point.get("shear_ratio", 0.0)
    if r == 0:
        return "R → 0"
    return f"R = {r:g}, t/c = {point.get('plate_thickness_ratio', 0.1):g}"


def table1_markdown(goland: xr.Dataset, stand_in: xr.Dataset) -> str:
    """Markdown of Table 1 from the flutter studies of the roles ``goland`` (axis terms)
    and ``stand_in`` (axes tip_store_offset, terms; optionally shear_ratio and
    plate_thickness_ratio, shown as extra rows)."""
    lines = ["# Table 1: flutter speeds", "",
             "Goland wing (AR 6.67), R -> 0, warping off, sea level.  This project's rows "
             "use the paper's strip theory; the doublet-lattice rows (where the study has "
             "them) the lifting-surface aerodynamics of docs/theory.md section 7b.", "",
             "| source | flutter speed, km/h | flutter frequency, Hz | flutter root |",
             "|---|---|---|---|"]
    lines += [_row(*r) for r in GOLAND_ROWS]
    goland = goland.isel({d: 0 for d in LATTICE if d in goland.dims})
    models = goland["unsteady"].values.tolist() if "unsteady" in goland.dims else ["strip"]
    for model in sorted(models, key=lambda m: m != "strip"):  # the paper's strip theory first
        one = goland.sel(unsteady=model) if "unsteady" in goland.dims else goland
        who = "**this project**" if model == "strip" else (
            f"**this project, doublet lattice** ({_lattice(one)})")
        for n in one["terms"].values:
            point = one.sel(terms=n)
            lines.append(_row(f"{who}, n = {int(n)}", 3.6 * float(point.flutter_speed),
                              float(point.flutter_frequency), _root(point)))
    lines += ["", "Tip-weight wing (AR 6.16).  Goland & Luke's wing and tip-weight data are "
              "not public (docs/validation.md section 2): the rows of this project are for a "
              "**stand-in** (Goland wing, semispan 5.633 m, tip store 0.2 wing masses, "
              "K = 0.1 c, c.g. offset e_T as given, warping restraint on with the closed-box "
              "warping stiffness) and are not comparable number for number.  R enters as "
              "R (t/c)^2: t/c = 0.29 is where R = 100 lowers the stand-in's V_F by the "
              "paper's 12 %.", "",
              "| source | flutter speed, km/h | flutter frequency, Hz | flutter root |",
              "|---|---|---|---|"]
    for offset, rows in TIP_WEIGHT_ROWS.items():
        lines += [_row(*r) for r in rows]
        for variant in _variants(stand_in):
            for n in stand_in["terms"].values:
                point = stand_in.sel({"tip_store_offset": offset, "terms": n, **variant})
                lines.append(_row(f"**stand-in**, e_T = {offset:g}, {_label(variant)}, "
                                  f"n = {int(n)}", 3.6 * float(point.flutter_speed),
                                  float(point.flutter_frequency), _root(point)))
    return "\n".join(lines) + "\n"


def _lattice(ds: xr.Dataset) -> str:
    """``8 x 24 boxes, Mach 0``: the lattice of a doublet-lattice row, from its axes or the
    study's base case (the defaults where neither gives it)."""
    base = json.loads(ds.attrs.get("study", "{}")).get("base", {})
    aero = {**asdict(Aero()), **base.get("aero", {})}
    size = [int(ds[d]) if d in ds.coords else aero[d] for d in LATTICE]
    mach = base.get("flow", {}).get("mach", Flow().mach)
    return f"{size[0]} x {size[1]} boxes, Mach {mach:g}"


def _root(point: xr.Dataset) -> str:
    """The flutter root: its character at V_F (bending share) and its natural mode."""
    return (f"{point.flutter_character.item()} ({float(point.flutter_bending_share):.2f} "
            f"bending), from the {point.flutter_mode.item()} mode")

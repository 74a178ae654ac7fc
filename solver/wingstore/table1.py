"""The paper's Table 1: Goland-wing flutter, and the tip-weight wing beside its stand-in."""

from __future__ import annotations

import xarray as xr

__all__ = ["STUDY_ANALYSES", "table1_markdown"]

#: The studies Table 1 reads and the analysis each must have.
STUDY_ANALYSES = {"table1_goland": "flutter", "table1_stand_in": "flutter"}

#: Published rows (../shared/reference/benchmarks.md, sections 1 and 2): (source, km/h, Hz).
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


def _row(source: str, speed_kmh: float, freq_hz: float) -> str:
    return f"| {source} | {speed_kmh:.1f} | {freq_hz:.2f} |"


def table1_markdown(goland: xr.Dataset, stand_in: xr.Dataset) -> str:
    """Markdown of Table 1 from the flutter studies ``table1_goland`` (axis solver.terms)
    and ``table1_stand_in`` (axes tip_store.offset, solver.terms)."""
    lines = ["# Table 1: flutter speeds", "",
             "Goland wing (AR 6.67), R -> 0, warping off, sea level.", "",
             "| source | flutter speed, km/h | flutter frequency, Hz |", "|---|---|---|"]
    lines += [_row(*r) for r in GOLAND_ROWS]
    for n in goland["solver.terms"].values:
        point = goland.sel({"solver.terms": n})
        lines.append(_row(f"**this project**, n = {int(n)}", 3.6 * float(point.flutter_speed),
                          float(point.flutter_frequency)))
    lines += ["", "Tip-weight wing (AR 6.16).  Goland & Luke's wing and tip-weight data are "
              "not public (benchmarks.md section 2): the rows of this project are for a "
              "**stand-in** (Goland wing, semispan 5.633 m, tip store 0.2 wing masses, "
              "K = 0.1 c, c.g. offset e_T as given, warping restraint on) and are not "
              "comparable number for number.", "",
              "| source | flutter speed, km/h | flutter frequency, Hz |", "|---|---|---|"]
    for offset, rows in TIP_WEIGHT_ROWS.items():
        lines += [_row(*r) for r in rows]
        for n in stand_in["solver.terms"].values:
            point = stand_in.sel({"tip_store.offset": offset, "solver.terms": n})
            lines.append(_row(f"**stand-in**, e_T = {offset:g}, n = {int(n)}",
                              3.6 * float(point.flutter_speed),
                              float(point.flutter_frequency)))
    return "\n".join(lines) + "\n"

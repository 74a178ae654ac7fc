"""The paper's stated behaviours (figures.md items 1-9), checked on the gathered studies.

Each check reads the studies of ``config/config.yaml`` (or the coarse ``config/ci.yaml``),
states what the paper says, what the data give (with numbers) and whether they agree.
Where they differ, :data:`EXPLANATIONS` says why, as far as we know (docs/validation.md
section 8); a difference without an explanation is reported as such, as a bug to find.
The report (:mod:`wingstore.report`) prints the result beside the figures.

Examples
--------
>>> import numpy as np, xarray as xr
>>> ds = xr.Dataset({"flutter_mode": ("solver.terms", np.array(["1st torsion"]))},
...                 coords={"solver.terms": [7]})
>>> check_all({"table1_goland": ds})[0].agrees
True
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np
import xarray as xr

from .study import STATUS, mode_branch

__all__ = ["CHECKS", "EXPLANATIONS", "Check", "check_all"]

Datasets = Mapping[str, xr.Dataset]
R = "wing.shear_ratio"


@dataclass(frozen=True)
class Check:
    """One stated behaviour: the paper's words, our numbers, and whether they agree."""

    item: str
    figures: str
    paper: str
    ours: str
    agrees: bool

    @property
    def explanation(self) -> str:
        if self.agrees:
            return ""
        return EXPLANATIONS.get(self.item, "not explained: a difference to investigate")


#: Why a behaviour differs, where we know (docs/validation.md section 8).
EXPLANATIONS = {
    "2b": "The size of the R effect is set by the equivalent-plate thickness behind G' "
          "(t/c = 0.10, chosen: the paper does not give it); it grows like (t/c)^2 "
          "(docs/validation_tables.md, table f). The stand-in is not the real tip-weight "
          "wing either (benchmarks.md section 2). We do not tune t/c to meet 12 %.",
    "5c": "Near mu_T = 0.05 the Goland wing's 2nd bending and 2nd torsion modes veer "
          "(tests/test_trends_static_vibration.py, item 5), so at mu_T = 0 the branch that "
          "is 2nd bending with the store at the root is not the one it is for mu_T >= 0.1; "
          "the peak moves outboard over mu_T >= 0.1 on this 0.05-wide grid.",
    "8a": "The paper does not give the store's chordwise c.g. or inertia; whether a store "
          "raises or lowers V_F depends on them (Runyan & Sewall, NACA TN-1594). With our "
          "choice (c.g. 0.3 c aft of the elastic axis, K = 0.1 c) the store lowers V_F at "
          "forward and moderate aft sweep but raises it at large aft sweep.",
    "8b": "Our flutter branch stays the 1st-torsion coalescence until the divergence speed "
          "falls below it, so the two meet where the curves cross; with Theodorsen strip "
          "theory (BAH swept variant, 2 pi) that is 10-15 deg further aft than the paper's "
          "-51 deg. The strip-theory variant and the lift slope move this point "
          "(docs/validation_tables.md, table e).",
    "8c": "See 8b: the flutter root does not merge with the divergence root, so its "
          "frequency stays near the unswept value.",
}


def _never_rises(da: xr.DataArray, dim: str) -> bool:
    """No step along ``dim`` rises by more than roundoff (1e-9 of the largest value)."""
    return bool((da.diff(dim) <= 1e-9 * da.max()).all())


def _critical(ds: xr.Dataset, var: str) -> xr.DataArray:
    """``var`` where flutter is the critical instability and the point converged."""
    return ds[var].where(ds["status"] == STATUS["converged"])


def _item1(data: Datasets) -> tuple[str, bool]:
    spreads = []
    for name, store_axes in (("fig11_12_sweep", ["stores[0].mass_ratio"]),
                             ("fig13_14_store_position",
                              ["stores[0].mass_ratio", "stores[0].position"])):
        v = data[name]["divergence_speed"]
        spreads.append(float(((v.max(store_axes) - v.min(store_axes)) / v.mean(store_axes))
                             .max()))
    spread = max(spreads)
    return (f"the divergence speed varies by at most {spread:.1e} (relative) over store mass "
            "and position (Figs. 11, 13)"), spread < 1e-9


def _lower_with_r(da: xr.DataArray) -> tuple[float, float]:
    """Range of the relative change from R -> 0 to the largest R, in %."""
    change = 100.0 * (da.isel({R: -1}) / da.sel({R: 0.0}) - 1.0)
    return float(change.min()), float(change.max())


def _item2a(data: Datasets) -> tuple[str, bool]:
    parts, ok = [], True
    for what, da in (("q_div", data["fig02_goland"]["divergence_pressure"]),
                     ("frequencies", data["fig06_shear_flexibility"]["frequency"]),
                     ("V_F (Fig. 13)", _critical(data["fig13_14_store_position"],
                                                 "flutter_speed")),
                     ("V_F (Fig. 11)", _critical(data["fig11_12_sweep"], "flutter_speed"))):
        lo, hi = _lower_with_r(da)
        ok &= hi < 0.0
        parts.append(f"{what} {lo:+.1f} % to {hi:+.1f} %")
    return "largest R against R -> 0: " + "; ".join(parts), ok


def _item2b(data: Datasets) -> tuple[str, bool]:
    ds = data["fig10_tip_weight_offset"]
    v = _critical(ds, "flutter_speed").sel({"tip_store.offset": 0.0}, method="nearest")
    drop = 100.0 * (1.0 - float(v.isel({R: -1}) / v.sel({R: 0.0})))
    return (f"stand-in tip-weight wing (e_T = 0): R = {float(ds[R][-1]):g} lowers V_F by "
            f"{drop:.1f} %"), drop > 12.0


def _item3(data: Datasets) -> tuple[str, bool]:
    q = data["fig02_goland"]["divergence_pressure"].sel({R: 0.0}).dropna("wing.sweep")
    monotone = bool((q.diff("wing.sweep") > 0).all())
    ratio = float(q.isel({"wing.sweep": 0}) / q.sel({"wing.sweep": 0.0}, method="nearest"))
    return (f"Goland, R -> 0: q_div rises monotonically with Lambda = {float(q['wing.sweep'][0]):g}"
            f"..{float(q['wing.sweep'][-1]):g} deg: {monotone}; at {float(q['wing.sweep'][0]):g}"
            f" deg it is {ratio:.2f} of the unswept value"), monotone and ratio < 0.5


def _item4(data: Datasets) -> tuple[str, bool]:
    # The weight bends the wing down, which twists a forward-swept wing nose down and an
    # aft-swept one nose up (Eq. 19): theta_eff/theta_0 falls at forward, rises at aft sweep.
    tip = data["fig03_tip_store_mass"]["theta_eff_ratio"].isel(eta=-1)
    parts, ok = [], True
    for sweep, sign in ((float(tip["wing.sweep"].min()), -1.0),
                        (float(tip["wing.sweep"].max()), 1.0)):
        one = tip.sel({"wing.sweep": sweep})
        ok &= bool((sign * one.diff("tip_store.mass_ratio") > 0).all())
        parts.append(f"Lambda = {sweep:g} deg: tip theta_eff/theta_0 = "
                     + ", ".join(f"{float(v):.3f}" for v in one))
    masses = ", ".join(f"{float(m):g}" for m in tip["tip_store.mass_ratio"])
    return (f"for mu_T = {masses}: " + "; ".join(parts)
            + " (should fall at forward and rise at aft sweep)"), ok


def _item5a(data: Datasets) -> tuple[str, bool]:
    ds = data["fig07_store_mass"]
    f = ds["frequency"].isel(mode=slice(0, 4))
    falls = _never_rises(f, "stores[0].mass_ratio")
    drop = 100.0 * float((1.0 - f.isel({"stores[0].mass_ratio": -1})
                          / f.isel({"stores[0].mass_ratio": 0})).max())
    return (f"Fig. 7: the four lowest frequencies never rise with mu_w: {falls} (largest drop "
            f"{drop:.0f} % at mu_w = {float(ds['stores[0].mass_ratio'][-1]):g})"), falls


def _item5b(data: Datasets) -> tuple[str, bool]:
    ds = data["fig08_tip_mass_and_store_position"]
    f1 = ds["frequency"].isel(mode=0)
    falls = _never_rises(f1, "stores[0].position")
    return f"Fig. 8: the 1st frequency never rises as the store moves outboard: {falls}", falls


def _last_interior_peak(f: np.ndarray, eta: np.ndarray) -> float:
    """Outermost local maximum of ``f`` strictly inside the outer half-span (NaN: none)."""
    i = np.arange(1, f.size - 1)
    peak = i[(f[i] > f[i - 1]) & (f[i] >= f[i + 1]) & (eta[i] > 0.5)]
    return float(eta[peak[-1]]) if peak.size else np.nan


def _item5c(data: Datasets) -> tuple[str, bool]:
    ds = data["fig08_tip_mass_and_store_position"]
    eta = ds["stores[0].position"].values
    f2 = mode_branch(ds, "stores[0].position", "2nd bending").transpose(
        "tip_store.mass_ratio", "stores[0].position").values
    peaks = np.array([_last_interior_peak(f, eta) for f in f2])
    ok = bool(np.isfinite(peaks).all() and (np.diff(peaks) >= 0).all())
    return ("Fig. 8: the 2nd-bending branch has its outboard local maximum (the store at "
            "the node line) at eta_w = " + ", ".join(f"{p:g}" for p in peaks)
            + " for mu_T = " + ", ".join(f"{float(m):g}" for m in ds["tip_store.mass_ratio"])
            ), ok


def _item6(data: Datasets) -> tuple[str, bool]:
    ds = data["fig10_tip_weight_offset"].sel({R: 0.0})
    v, f = _critical(ds, "flutter_speed"), _critical(ds, "flutter_frequency")
    falls = bool((v.diff("tip_store.offset") < 0).all())
    spread = [float((a.max() - a.min()) / a.mean()) for a in (v, f)]
    return (f"stand-in, R -> 0: V_F falls monotonically as e_T moves aft: {falls}; over "
            f"e_T = {float(ds['tip_store.offset'][0]):g}..{float(ds['tip_store.offset'][-1]):g}"
            f" V_F spans {100 * spread[0]:.0f} % of its mean, f_F {100 * spread[1]:.0f} %"
            ), falls and spread[1] < spread[0]


def _item7(data: Datasets) -> tuple[str, bool]:
    mode = str(data["table1_goland"]["flutter_mode"].isel({"solver.terms": -1}).values)
    return f"Goland flutter root (Table 1, largest n): {mode}", mode == "1st torsion"


def _item8a(data: Datasets) -> tuple[str, bool]:
    v = _critical(data["fig11_12_sweep"], "flutter_speed")
    change = 100.0 * (v.sel({"stores[0].mass_ratio": 0.7}) / v.sel({"stores[0].mass_ratio": 0.0})
                      - 1.0)
    raised = change["wing.sweep"].where((change > 0).any(R)).dropna("wing.sweep")
    where = (f"; it raises V_F at Lambda = {float(raised.min()):g} deg and beyond"
             if raised.size else "")
    return (f"mu_w = 0.7 at mid-span changes V_F by {float(change.min()):+.0f} % to "
            f"{float(change.max()):+.0f} % over the sweeps where flutter is critical"
            + where), raised.size == 0


def _meeting(ds: xr.Dataset) -> list[tuple[float, float]]:
    """Per mass ratio (R -> 0): the sweep bracket where divergence becomes critical."""
    out = []
    for mu in ds["stores[0].mass_ratio"].values:
        one = ds.sel({"stores[0].mass_ratio": mu, R: 0.0})
        sweep = one["wing.sweep"].values
        div = one["status"].values == STATUS["diverged_first"]
        last = int(np.flatnonzero(div).max()) if div.any() else -1
        out.append((float(sweep[last]) if last >= 0 else np.nan,
                    float(sweep[min(last + 1, sweep.size - 1)])))
    return out


def _item8b(data: Datasets) -> tuple[str, bool]:
    brackets = _meeting(data["fig11_12_sweep"])
    mid = [0.5 * (a + b) for a, b in brackets]
    return ("R -> 0: divergence is critical up to Lambda = "
            + ", ".join(f"{a:g} deg, flutter from {b:g} deg" for a, b in brackets)
            + " (mu_w = 0, 0.7)"), all(abs(m + 51.0) <= 5.0 for m in mid)


def _item8c(data: Datasets) -> tuple[str, bool]:
    ds = data["fig11_12_sweep"].sel({R: 0.0, "stores[0].mass_ratio": 0.0})
    f = _critical(ds, "flutter_frequency").dropna("wing.sweep")
    ratio = float(f.isel({"wing.sweep": 0}) / f.sel({"wing.sweep": 0.0}, method="nearest"))
    return (f"clean wing, R -> 0: f_F at Lambda = {float(f['wing.sweep'][0]):g} deg (the most "
            f"forward flutter-critical sweep) is {ratio:.2f} of the unswept f_F"), ratio < 0.5


def _item9a(data: Datasets) -> tuple[str, bool]:
    v = data["fig13_14_store_position"]["flutter_speed"].sel({R: 0.0})
    pos = "stores[0].position"
    parts, ok = [], True
    for mu in v["stores[0].mass_ratio"].values:
        one = v.sel({"stores[0].mass_ratio": mu})
        at = float(one.idxmin(pos))
        ok &= 0.0 < at < 1.0
        root, tip = float(one.isel({pos: 0})), float(one.isel({pos: -1}))
        parts.append(f"mu_w = {mu:g}: minimum {float(one.min()):.1f} m/s at eta_w = {at:g} "
                     f"(root {root:.1f}, tip {tip:.1f})")
    return "R -> 0: " + "; ".join(parts), ok


def _item9b(data: Datasets) -> tuple[str, bool]:
    v = data["fig13_14_store_position"]["flutter_speed"].sel({R: 0.0})
    light = v.isel({"stores[0].mass_ratio": 0})
    drop = 100.0 * float(1.0 - light.min() / light.isel({"stores[0].position": 0}))
    mu = float(v["stores[0].mass_ratio"][0])
    return (f"the lightest store (mu_w = {mu:g}) lowers V_F by up to {drop:.1f} % "
            "(taken as strong above 5 %)"), drop > 5.0


def _item9c(data: Datasets) -> tuple[str, bool]:
    f = data["fig13_14_store_position"]["flutter_frequency"]
    falls = _never_rises(f, "stores[0].position")
    tip = 100.0 * float((1.0 - f.isel({"stores[0].position": -1})
                         / f.isel({"stores[0].position": 0})).min())
    return (f"f_F never rises as the store moves outboard: {falls} (at the tip it is at least "
            f"{tip:.0f} % below the root value)"), falls


_S2, _S3, _S6, _S7 = ("fig02_goland", "fig03_tip_store_mass", "fig06_shear_flexibility",
                      "fig07_store_mass")
_S8, _S10, _S11, _S13 = ("fig08_tip_mass_and_store_position", "fig10_tip_weight_offset",
                         "fig11_12_sweep", "fig13_14_store_position")

#: item -> (studies read, figures, what the paper says (figures.md), the check).
CHECKS: dict[str, tuple[tuple[str, ...], str, str, Callable[[Datasets], tuple[str, bool]]]] = {
    "1": ((_S11, _S13), "2, 11, 13",
          "Stores do not change the divergence pressure at all.", _item1),
    "2a": ((_S2, _S6, _S13, _S11), "2, 6, 11, 13",
           "Shear flexibility (larger R) lowers the divergence pressure, the natural "
           "frequencies and the flutter speed.", _item2a),
    "2b": ((_S10,), "10",
           "For the tip-weight wing, R = 100 lowers the flutter speed by more than 12 %.",
           _item2b),
    "3": ((_S2,), "2", "The divergence pressure falls steeply with forward sweep.", _item3),
    "4": ((_S3,), "3", "A tip store's weight attenuates both wash-in (forward sweep) and "
          "wash-out (aft sweep).", _item4),
    "5a": ((_S7,), "7", "A store mass lowers the natural frequencies.", _item5a),
    "5b": ((_S8,), "8", "Moving a wing store outboard lowers them further.", _item5b),
    "5c": ((_S8,), "8", "A store near the node line of the 2nd bending mode raises that "
           "mode's frequency; a heavier tip store moves that node line outboard.", _item5c),
    "6": ((_S10,), "10", "Moving the tip weight's c.g. aft lowers the flutter speed sharply, "
          "forward raises it; the flutter frequency changes much less.", _item6),
    "7": (("table1_goland",), "9, Table 1",
          "Goland flutter is bending-torsion coalescence of the 1st torsion mode.", _item7),
    "8a": ((_S11,), "11",
           "A 0.7 store at mid-span lowers the flutter speed at all sweeps.", _item8a),
    "8b": ((_S11,), "11", "Flutter and divergence speeds meet near Lambda = -51 deg for "
           "mu_w = 0 and 0.7 (taken as within 5 deg).", _item8b),
    "8c": ((_S11,), "12", "The flutter frequency goes to zero as that sweep is approached "
           "(taken as below half the unswept value).", _item8c),
    "9a": ((_S13,), "13", "Moving a store from the root to mid-span lowers the flutter "
           "speed; further toward the tip raises it again.", _item9a),
    "9b": ((_S13,), "13", "Even small mu_w can lower it strongly.", _item9b),
    "9c": ((_S13,), "14", "The flutter frequency falls as the store moves outboard.", _item9c),
}


def check_all(data: Datasets) -> list[Check]:
    """Every check whose studies are all in ``data`` (``{study name: Dataset}``)."""
    out = []
    for item, (studies, figures, paper, check) in CHECKS.items():
        if all(study in data for study in studies):
            ours, agrees = check(data)
            out.append(Check(item, figures, paper, ours, bool(agrees)))
    return out

"""The paper's claims about its figures (docs/validation.md section 7, items 1-9), each
checked on the gathered studies, and, where it does not come out at the defaults, tried
against the parameters the paper leaves unstated (the ``claim_*`` studies of the config).

Every claim ends as one of :data:`VERDICTS`: it agrees at the defaults; it holds under a
stated, physically sensible choice of an unstated parameter (with the number); or it does
not hold for any choice tried, with the evidence.  Each reason is a sentence computed
from the data, never typed in.  The flutter claims are also checked, by the same checks,
on the doublet-lattice studies (:data:`DLM_STUDIES`; docs/theory.md section 7b): whether
they hold with lifting-surface aerodynamics too (:attr:`Claim.dlm`).  The report
(:mod:`wingstore.report.html`) prints them.

Examples
--------
>>> import numpy as np, xarray as xr
>>> ds = xr.Dataset({"flutter_mode": ("terms", np.array(["1st torsion"]))},
...                 coords={"terms": [7]})
>>> [c.verdict for c in check_all({"table1_goland": ds})]
['agrees']
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np
import xarray as xr

from ..study import STATUS, mode_branch
from .table1 import LATTICE

__all__ = ["CLAIMS", "DLM_CLAIMS", "DLM_STUDIES", "VERDICTS", "Claim", "check_all"]

Datasets = Mapping[str, xr.Dataset]
#: How a claim ends.
VERDICTS = ("agrees", "holds under a stated choice", "does not hold")
R = "shear_ratio"


@dataclass(frozen=True)
class Claim:
    """One claim: the paper's words, our numbers at the defaults, the verdict and why."""

    item: str
    figures: str
    paper: str
    ours: str
    verdict: str
    reason: str
    #: With the doublet lattice: "holds: ..." or "does not hold: ..." (the same check on
    #: the DLM studies), or "" where the config has none.
    dlm: str = ""

    @property
    def agrees(self) -> bool:
        return self.verdict == VERDICTS[0]


def _never_rises(da: xr.DataArray, dim: str) -> bool:
    """No step along ``dim`` rises by more than roundoff (1e-9 of the largest value)."""
    return bool((da.diff(dim) <= 1e-9 * da.max()).all())


def _critical(ds: xr.Dataset, var: str) -> xr.DataArray:
    """``var`` where flutter is the critical instability and the point converged."""
    return ds[var].where(ds["status"] == STATUS["converged"])


def _pct(x: float) -> str:
    return f"{100.0 * x:.1f} %"


# ------------------------------------------------------------------ the claims at the defaults
def _item1(data: Datasets) -> tuple[str, bool]:
    spreads = []
    for name, store_dims in (("fig11_12_sweep", ["store0_mass_ratio"]),
                             ("fig13_14_store_position",
                              ["store0_mass_ratio", "store0_position"])):
        v = data[name]["static_divergence_speed"]
        spreads.append(float(((v.max(store_dims) - v.min(store_dims)) / v.mean(store_dims))
                             .max()))
    spread = max(spreads)
    return (f"the divergence speed of Eq. 18 varies by at most {spread:.1e} (relative) over "
            "store mass and position (Figs. 11, 13)"), spread < 1e-9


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


def _stand_in_drop(ds: xr.Dataset, thickness: float = 0.1) -> float:
    v = _critical(ds, "flutter_speed").sel(tip_store_offset=0.0, method="nearest")
    if "plate_thickness_ratio" in v.dims:
        v = v.sel(plate_thickness_ratio=thickness)
    return 1.0 - float(v.sel({R: 100.0}) / v.sel({R: 0.0}))


def _item2b(data: Datasets) -> tuple[str, bool]:
    drop = _stand_in_drop(data["fig10_tip_weight_offset"])
    return (f"stand-in tip-weight wing (e_T = 0, closed-box warping, t/c = 0.10): R = 100 "
            f"lowers V_F by {_pct(drop)}"), drop > 0.12


def _item3(data: Datasets) -> tuple[str, bool]:
    q = data["fig02_goland"]["divergence_pressure"].sel({R: 0.0}).dropna("sweep")
    monotone = bool((q.diff("sweep") > 0).all())
    ratio = float(q.isel(sweep=0) / q.sel(sweep=0.0, method="nearest"))
    return (f"Goland, R -> 0: q_div rises monotonically with Lambda = {float(q.sweep[0]):g}"
            f"..{float(q.sweep[-1]):g} deg: {monotone}; at {float(q.sweep[0]):g} deg it is "
            f"{ratio:.2f} of the unswept value"), monotone and ratio < 0.5


def _item4(data: Datasets) -> tuple[str, bool]:
    # The weight bends the wing down, which twists a forward-swept wing nose down and an
    # aft-swept one nose up (Eq. 19): theta_eff/theta_0 falls at forward, rises at aft sweep.
    tip = data["fig03_tip_store_mass"]["theta_eff_ratio"].isel(eta=-1)
    parts, ok = [], True
    for sweep, sign in ((float(tip.sweep.min()), -1.0), (float(tip.sweep.max()), 1.0)):
        one = tip.sel(sweep=sweep)
        ok &= bool((sign * one.diff("tip_store_mass_ratio") > 0).all())
        parts.append(f"Lambda = {sweep:g} deg: tip theta_eff/theta_0 = "
                     + ", ".join(f"{float(v):.3f}" for v in one))
    masses = ", ".join(f"{float(m):g}" for m in tip.tip_store_mass_ratio)
    return (f"for mu_T = {masses}: " + "; ".join(parts)
            + " (should fall at forward and rise at aft sweep)"), ok


def _item5a(data: Datasets) -> tuple[str, bool]:
    f = data["fig07_store_mass"]["frequency"].sel(mode=[1, 2, 3, 4])
    falls = _never_rises(f, "store0_mass_ratio")
    drop = float((1.0 - f.isel(store0_mass_ratio=-1) / f.isel(store0_mass_ratio=0)).max())
    return (f"Fig. 7: the four lowest frequencies never rise with mu_w: {falls} (largest drop "
            f"{_pct(drop)} at mu_w = {float(f.store0_mass_ratio[-1]):g})"), falls


def _item5b(data: Datasets) -> tuple[str, bool]:
    f1 = data["fig08_tip_mass_and_store_position"]["frequency"].sel(mode=1)
    falls = _never_rises(f1, "store0_position")
    return f"Fig. 8: the 1st frequency never rises as the store moves outboard: {falls}", falls


def _node(shape: np.ndarray, span: np.ndarray) -> float:
    """The outermost interior zero crossing of a mode shape (linear interpolation)."""
    i = np.flatnonzero(np.sign(shape[1:-1]) != np.sign(shape[2:])) + 1
    i = i[shape[i] != shape[i + 1]]
    if not i.size:
        return np.nan
    j = i[-1]
    return float(span[j] - shape[j] * (span[j + 1] - span[j]) / (shape[j + 1] - shape[j]))


def _nodes_and_peaks(ds: xr.Dataset) -> tuple[np.ndarray, np.ndarray]:
    """Per tip-store mass: the 2nd bending mode's node line, read off its mode shape with
    the wing store at the root (where it is no store), and the outboard peak of the
    2nd-bending frequency branch over the wing store's position."""
    root = ds.isel(store0_position=0)
    eta = ds.store0_position.values
    branch = mode_branch(ds, "store0_position", "2nd bending")
    nodes, peaks = [], []
    for mu in ds.tip_store_mass_ratio.values:
        one = root.sel(tip_store_mass_ratio=mu)
        labels = list(one.mode_label.values)
        k = labels.index("2nd bending") if "2nd bending" in labels else None
        nodes.append(np.nan if k is None else _node(one.heave_shape.isel(mode=k).values,
                                                    one.span.values))
        f = branch.sel(tip_store_mass_ratio=mu).values
        i = np.arange(1, f.size - 1)
        peak = i[(f[i] > f[i - 1]) & (f[i] >= f[i + 1]) & (eta[i] > 0.5)]
        peaks.append(float(eta[peak[-1]]) if peak.size else np.nan)
    return np.array(nodes), np.array(peaks)


def _tracks(nodes: np.ndarray, peaks: np.ndarray, step: float) -> bool:
    """The node line moves outboard and the frequency peak sits at it (within 2 steps)."""
    return bool(np.isfinite(nodes).all() and (np.diff(nodes) > 0).all()
                and np.isfinite(peaks).all() and np.all(np.abs(peaks - nodes) <= 2 * step))


def _item5c(data: Datasets) -> tuple[str, bool]:
    ds = data["fig08_tip_mass_and_store_position"]
    nodes, peaks = _nodes_and_peaks(ds)
    step = float(np.diff(ds.store0_position.values).max())
    mus = ", ".join(f"{float(m):g}" for m in ds.tip_store_mass_ratio)
    return (f"for mu_T = {mus}: the 2nd bending mode's node line (from its mode shape) lies at "
            f"eta = {', '.join(f'{n:.3f}' for n in nodes)}; the 2nd-bending branch peaks "
            f"(the store at the node line) at eta_w = {', '.join(f'{p:g}' for p in peaks)} "
            f"(taken as agreeing within 2 grid steps, {2 * step:g})"), _tracks(nodes, peaks, step)


def _item6(data: Datasets) -> tuple[str, bool]:
    ds = data["fig10_tip_weight_offset"].sel({R: 0.0})
    if "plate_thickness_ratio" in ds.dims:
        ds = ds.isel(plate_thickness_ratio=0)
    v, f = _critical(ds, "flutter_speed"), _critical(ds, "flutter_frequency")
    falls = bool((v.diff("tip_store_offset") < 0).all())
    spread = [float((a.max() - a.min()) / a.mean()) for a in (v, f)]
    return (f"stand-in, R -> 0: V_F falls monotonically as e_T moves aft: {falls}; over "
            f"e_T = {float(ds.tip_store_offset[0]):g}..{float(ds.tip_store_offset[-1]):g} "
            f"V_F spans {_pct(spread[0])} of its mean, f_F {_pct(spread[1])}"
            ), falls and spread[1] < spread[0]


def _item7(data: Datasets) -> tuple[str, bool]:
    goland = data["table1_goland"].isel(terms=-1)
    parts = [f"Goland wing: the flutter root starts as {goland['flutter_mode'].item()}"
             + (f" ({goland['flutter_character'].item()} by strain energy at V_F, "
                f"{float(goland['flutter_bending_share']):.2f} bending)"
                if "flutter_character" in goland else "")]
    ok = goland["flutter_mode"].item() == "1st torsion"
    if "fig10_tip_weight_offset" in data:
        ds = data["fig10_tip_weight_offset"].sel({R: 0.0, "tip_store_offset": 0.0},
                                                 method="nearest")
        if "plate_thickness_ratio" in ds.dims:
            ds = ds.isel(plate_thickness_ratio=0)
        parts.append(f"tip-weight stand-in (e_T = 0): from {ds['flutter_mode'].item()} "
                     f"({ds['flutter_character'].item()}, "
                     f"{float(ds['flutter_bending_share']):.2f} bending)")
        ok &= ds["flutter_mode"].item() == "1st torsion"
    return "; ".join(parts), ok


def _store_change(ds: xr.Dataset, clean: xr.DataArray) -> xr.DataArray:
    return _critical(ds, "flutter_speed") / clean - 1.0


def _item8a(data: Datasets) -> tuple[str, bool]:
    v = _critical(data["fig11_12_sweep"], "flutter_speed")
    change = v.sel(store0_mass_ratio=0.7) / v.sel(store0_mass_ratio=0.0) - 1.0
    raised = change.sweep.where((change > 0).any(R)).dropna("sweep")
    where = (f"; it raises V_F at Lambda = {', '.join(f'{s:g}' for s in raised.values)} deg"
             if raised.size else "")
    return (f"mu_w = 0.7 at mid-span (c.g. 0.3 c aft) changes V_F by {_pct(float(change.min()))}"
            f" to {_pct(float(change.max()))} over the sweeps where flutter is critical"
            + where), raised.size == 0


def _meetings(ds: xr.Dataset) -> dict[float, float]:
    one = ds.sel({R: 0.0}) if R in ds.dims else ds
    return {float(mu): float(one["meeting_sweep"].sel(store0_mass_ratio=mu))
            for mu in one.store0_mass_ratio.values}


def _item8b(data: Datasets) -> tuple[str, bool]:
    parts, ok = [], True
    for name, what in (("fig11_meeting", "the dynamic system's divergence"),
                       ("fig11_meeting_static", "the static divergence of Eq. 18")):
        if name in data:
            m = _meetings(data[name])
            ok &= all(abs(s + 51.0) <= 5.0 for s in m.values())
            parts.append(f"with {what} at Lambda = "
                         + ", ".join(f"{s:.1f} deg (mu_w = {mu:g})" for mu, s in m.items()))
    return "R -> 0: flutter meets " + "; ".join(parts), ok


def _unswept_frequency(data: Datasets) -> float:
    ds = data["fig11_12_sweep"].sel({R: 0.0, "store0_mass_ratio": 0.0})
    return float(ds["flutter_frequency"].sel(sweep=0.0, method="nearest"))


def _item8c(data: Datasets) -> tuple[str, bool]:
    f0 = _unswept_frequency(data)
    one = data["fig11_meeting"].sel({R: 0.0, "store0_mass_ratio": 0.0})
    f = float(one["flutter_frequency"])
    return (f"clean wing, R -> 0: f_F at the meeting with divergence (Lambda = "
            f"{float(one['meeting_sweep']):.1f} deg) is {f:.2f} Hz, {f / f0:.2f} of the unswept "
            f"{f0:.2f} Hz; the flutter root there starts as {one['flutter_mode'].item()}"
            ), f / f0 < 0.5


def _item9a(data: Datasets) -> tuple[str, bool]:
    v = data["fig13_14_store_position"]["flutter_speed"].sel({R: 0.0})
    parts, ok = [], True
    for mu in v.store0_mass_ratio.values:
        one = v.sel(store0_mass_ratio=mu)
        at = float(one.idxmin("store0_position"))
        ok &= 0.0 < at < 1.0
        parts.append(f"mu_w = {mu:g}: minimum {float(one.min()):.1f} m/s at eta_w = {at:g} "
                     f"(root {float(one.isel(store0_position=0)):.1f}, tip "
                     f"{float(one.isel(store0_position=-1)):.1f})")
    return "R -> 0: " + "; ".join(parts), ok


def _item9b(data: Datasets) -> tuple[str, bool]:
    v = data["fig13_14_store_position"]["flutter_speed"].sel({R: 0.0})
    light = v.isel(store0_mass_ratio=0)
    drop = float(1.0 - light.min() / light.isel(store0_position=0))
    return (f"the lightest store (mu_w = {float(v.store0_mass_ratio[0]):g}) lowers V_F by up to "
            f"{_pct(drop)} (taken as strong above 5 %)"), drop > 0.05


def _item9c(data: Datasets) -> tuple[str, bool]:
    f = data["fig13_14_store_position"]["flutter_frequency"]
    falls = _never_rises(f, "store0_position")
    tip = float((1.0 - f.isel(store0_position=-1) / f.isel(store0_position=0)).min())
    return (f"f_F never rises as the store moves outboard: {falls} (at the tip it is at least "
            f"{_pct(tip)} below the root value)"), falls


# ------------------------------------------------------------------ the sensitivity studies
def _threshold(x: np.ndarray, y: np.ndarray, level: float) -> float | None:
    """The smallest x at which y (ascending in x) reaches ``level``, by linear interpolation."""
    above = np.flatnonzero(y >= level)
    if not above.size:
        return None
    i = above[0]
    if i == 0:
        return float(x[0])
    return float(x[i - 1] + (level - y[i - 1]) * (x[i] - x[i - 1]) / (y[i] - y[i - 1]))


def _why2b(data: Datasets) -> tuple[str, str]:
    """R enters only as R (t/c)^2: the R axis at t/c = 0.10 gives the t/c at R = 100."""
    parts, found = [], []
    studies = {"closed-box warping": ("claim_2b_warping", "box"),
               "solid-plate warping": ("claim_2b_warping", "plate"),
               "no warping restraint": ("claim_2b_no_warping", None)}
    for label, (name, stiffness) in studies.items():
        if name not in data:
            continue
        v = _critical(data[name], "flutter_speed")
        if stiffness is not None:
            v = v.sel(warping_stiffness=stiffness)
        drop = 1.0 - v / v.sel({R: 0.0})
        r_star = _threshold(v[R].values, drop.values, 0.12)
        if r_star is None:
            parts.append(f"{label}: not reached for R (t/c)^2 <= {0.01 * float(v[R].max()):g}")
            continue
        product = 0.01 * r_star  # R (t/c)^2 at t/c = 0.10
        thickness = float(np.sqrt(product / 100.0))
        found.append((label, thickness))
        parts.append(f"{label}: holds for R (t/c)^2 >= {product:.2f}, i.e. t/c >= "
                     f"{thickness:.3f} at R = 100")
    if not parts:
        return VERDICTS[2], "no claim_2b study in this config"
    verdict = VERDICTS[1] if found else VERDICTS[2]
    return verdict, ("R enters the model only as R (t/c)^2 (docs/theory.md sec. 3), and t/c "
                     "of the equivalent plate is not in the paper. " + "; ".join(parts)
                     + ". The stand-in is not Goland & Luke's wing either.")


def _why5c(data: Datasets) -> tuple[str, str]:
    if "claim_5c_store_cg" not in data:
        return VERDICTS[2], "no claim_5c study in this config"
    ds = data["claim_5c_store_cg"]
    step = float(np.diff(ds.store0_position.values).max())
    parts, holds = [], []
    for offset in ds.store0_offset.values:
        nodes, peaks = _nodes_and_peaks(ds.sel(store0_offset=offset))
        ok = _tracks(nodes, peaks, step)
        if ok:
            holds.append(f"{offset:g} c")
        parts.append(f"store c.g. {offset:g} c aft: node line at "
                     f"{', '.join(f'{n:.3f}' for n in nodes)}, frequency peak at "
                     f"{', '.join(f'{p:g}' for p in peaks)}")
    mus = ", ".join(f"{float(m):g}" for m in ds.tip_store_mass_ratio)
    return (VERDICTS[1] if holds else VERDICTS[2],
            "the wing store's c.g. is not in the paper. A heavier tip store moves the node "
            f"line outboard in every case (mu_T = {mus}); the 2nd-bending frequency peaks at "
            "it only when the store's inertia does not couple it to torsion: "
            + "; ".join(parts) + (f". The claim holds with the store c.g. at "
                                  f"{', '.join(holds)}" if holds else "") + ".")


def _why7(data: Datasets) -> tuple[str, str]:
    if "claim_7_tip_weight" not in data:
        return VERDICTS[2], "no claim_7 study in this config"
    ds = data["claim_7_tip_weight"]
    torsion = ds["flutter_mode"] == "1st torsion"
    rows = []
    for mu in ds.tip_store_mass_ratio.values:
        one = torsion.sel(tip_store_mass_ratio=mu)
        k = ds.tip_store_gyration.values[one.values]
        rows.append(f"mu_T = {mu:g}: " + (f"K_T >= {k.min():g} c" if k.size else "none"))
    base = ds.sel(tip_store_mass_ratio=0.2, tip_store_gyration=0.1, method="nearest")
    verdict = VERDICTS[1] if bool(torsion.any()) else VERDICTS[2]
    return verdict, ("the tip weight's inertia is not public. On the stand-in the flutter root "
                     "starts as 1st torsion (as the paper says of its wing) when the tip "
                     "weight's radius of gyration is large enough: " + "; ".join(rows)
                     + f". At the stand-in's mu_T = 0.2, K_T = 0.1 c it starts as "
                     f"{base['flutter_mode'].item()}. The Goland wing's flutter root starts "
                     "as 1st torsion, as the paper says.")


def _why8a(data: Datasets) -> tuple[str, str]:
    need = ("claim_8a_store_cg", "fig11_12_sweep")
    if not all(n in data for n in need):
        return VERDICTS[2], "no claim_8a study in this config"
    ds = data["claim_8a_store_cg"]
    clean = _critical(data["fig11_12_sweep"], "flutter_speed").sel(
        {R: 0.0, "store0_mass_ratio": 0.0}).sel(sweep=ds.sweep)
    change = _store_change(ds, clean)
    lowers_everywhere = (change < 0).all("sweep")
    parts = []
    for pitch in ds.store_pitch.values:
        ok = lowers_everywhere.sel(store_pitch=pitch)
        combos = [f"c.g. {float(o):+g} c, K {float(k):g} c" for o in ds.store0_offset
                  for k in ds.store0_gyration if bool(ok.sel(store0_offset=o,
                                                               store0_gyration=k))]
        top = float(ds.sweep.max())
        at_top = change.sel(store_pitch=pitch, sweep=top)
        parts.append(f"store kinematics '{pitch}': the store lowers V_F at every sweep "
                     f"({', '.join(f'{s:g}' for s in ds.sweep.values)} deg) for "
                     + (", ".join(combos) if combos else "no c.g. in "
                        f"[{float(ds.store0_offset.min()):g}, {float(ds.store0_offset.max()):g}] c"
                        f" and K in [{float(ds.store0_gyration.min()):g}, "
                        f"{float(ds.store0_gyration.max()):g}] c")
                     + f"; at {top:g} deg it changes V_F by {_pct(float(at_top.min()))} to "
                     f"{_pct(float(at_top.max()))}")
    strips = ""
    if "claim_8a_strip_theory" in data:
        st = data["claim_8a_strip_theory"]
        ch = (_critical(st, "flutter_speed").sel(store0_mass_ratio=0.7)
              / _critical(st, "flutter_speed").sel(store0_mass_ratio=0.0) - 1.0)
        top = float(st.sweep.max())
        strips = (f". With the default store (0.3 c aft) at {top:g} deg every strip-theory "
                  "form raises V_F: " + ", ".join(
                      f"{f} {_pct(float(ch.sel(strip_theory=f, sweep=top)))}"
                      for f in st.strip_theory.values))
    consistent_ok = bool(lowers_everywhere.sel(store_pitch="consistent").any())
    eq7_ok = bool(lowers_everywhere.sel(store_pitch="eq7").any()) if "eq7" in \
        ds.store_pitch.values else False
    verdict = VERDICTS[1] if (consistent_ok or eq7_ok) else VERDICTS[2]
    return verdict, ("the store's c.g. and inertia are not in the paper. " + "; ".join(parts)
                     + strips + ". 'eq7' is the sign of f2 sin L in the store's pitch as the "
                     "paper's Eq. 7c prints it, which contradicts its Eq. 19 (docs/theory.md "
                     "sec. 5); with it the store's pitch inertia couples to the wing as on an "
                     "unswept wing turned the other way.")


def _why8b(data: Datasets) -> tuple[str, str]:
    rows, near = [], []
    for name, what in (("claim_8b_dynamic", "dynamic divergence"),
                       ("claim_8b_static", "Eq. 18 divergence")):
        if name not in data:
            continue
        ds = data[name]
        extra = [d for d in ds["meeting_sweep"].dims if d not in ("strip_theory",
                                                                  "store0_mass_ratio")]
        for combo in _points(ds, extra):
            one = ds["meeting_sweep"].sel(combo)
            for form in ds.strip_theory.values:
                m = one.sel(strip_theory=form)
                text = ", ".join(f"{float(m.sel(store0_mass_ratio=mu)):.1f}"
                                 for mu in ds.store0_mass_ratio.values)
                label = ", ".join([what, form] + [f"{d} {v}" for d, v in combo.items()])
                rows.append(f"{label}: {text} deg")
                if all(abs(float(m.sel(store0_mass_ratio=mu)) + 51.0) <= 5.0
                       for mu in ds.store0_mass_ratio.values):
                    near.append(label)
    if not rows:
        return VERDICTS[2], "no claim_8b study in this config"
    verdict = VERDICTS[1] if near else VERDICTS[2]
    mus = "mu_w = " + ", ".join(f"{float(m):g}" for m in data[next(
        n for n in ("claim_8b_dynamic", "claim_8b_static") if n in data)].store0_mass_ratio)
    return verdict, ("where flutter meets divergence depends on which divergence speed is "
                     "meant and on the swept strip-theory form, and the store moves it "
                     f"forward. Meeting sweeps ({mus}): " + "; ".join(rows)
                     + (". Within 5 deg of -51 deg for both masses: " + "; ".join(near)
                        if near else ". None is within 5 deg of -51 deg for both masses."))


def _points(ds: xr.Dataset, dims: list[str]) -> list[dict]:
    points = [{}]
    for d in dims:
        points = [{**p, d: v} for p in points for v in ds[d].values.tolist()]
    return points


def _why8c(data: Datasets) -> tuple[str, str]:
    f0 = _unswept_frequency(data)
    ratios = []
    for name in ("claim_8b_dynamic", "claim_8b_static"):
        if name in data:
            ratios += (data[name]["flutter_frequency"] / f0).values.ravel().tolist()
    evidence = ""
    if "claim_8c_vg" in data:
        vg = data["claim_8c_vg"]
        parts = []
        for form in vg.strip_theory.values:
            one = vg.sel(strip_theory=form)
            low = one["frequency"].min("speed")
            j = int(np.argmin(low.values))
            parts.append(f"{form}: the root from {one.root_label.values[j]} reaches "
                         f"{float(low[j]):.2f} Hz, the others stay above "
                         f"{float(low.drop_isel(root=j).min()):.1f} Hz")
        sweep = json.loads(vg.attrs["study"])["base"]["wing"]["sweep"]
        evidence = (f" At Lambda = {sweep:g} deg the p-k roots "
                    "(Fig. claim_8c) show why: " + "; ".join(parts) + ".")
    if not ratios:
        return VERDICTS[2], "no claim_8b study in this config"
    ok = min(ratios) < 0.5
    return (VERDICTS[1] if ok else VERDICTS[2],
            f"over every meeting of claim 8b (both divergence speeds, every strip-theory form, "
            f"mu_w = 0 and 0.7) f_F at the meeting is {min(ratios):.2f} to {max(ratios):.2f} "
            f"of the unswept f_F: the flutter root keeps its frequency; the root whose "
            f"frequency goes to zero is the divergence root (p -> 0), which starts as 1st "
            f"bending." + evidence)


_S2, _S3, _S6, _S7 = ("fig02_goland", "fig03_tip_store_mass", "fig06_shear_flexibility",
                      "fig07_store_mass")
_S8, _S10, _S11, _S13 = ("fig08_tip_mass_and_store_position", "fig10_tip_weight_offset",
                         "fig11_12_sweep", "fig13_14_store_position")
Check = Callable[[Datasets], tuple[str, bool]]
Why = Callable[[Datasets], tuple[str, str]]

#: item -> (studies read, figures, what the paper says, the check, why it may differ).
CLAIMS: dict[str, tuple[tuple[str, ...], str, str, Check, Why | None]] = {
    "1": ((_S11, _S13), "2, 11, 13",
          "Stores do not change the divergence pressure at all.", _item1, None),
    "2a": ((_S2, _S6, _S13, _S11), "2, 6, 11, 13",
           "Shear flexibility (larger R) lowers the divergence pressure, the natural "
           "frequencies and the flutter speed.", _item2a, None),
    "2b": ((_S10,), "9, 10",
           "For the tip-weight wing, R = 100 lowers the flutter speed by more than 12 %.",
           _item2b, _why2b),
    "3": ((_S2,), "2", "The divergence pressure falls steeply with forward sweep.", _item3,
          None),
    "4": ((_S3,), "3", "A tip store's weight attenuates both wash-in (forward sweep) and "
          "wash-out (aft sweep).", _item4, None),
    "5a": ((_S7,), "7", "A store mass lowers the natural frequencies.", _item5a, None),
    "5b": ((_S8,), "8", "Moving a wing store outboard lowers them further.", _item5b, None),
    "5c": ((_S8,), "8", "A store near the node line of the 2nd bending mode raises that "
           "mode's frequency; a heavier tip store moves that node line outboard.", _item5c,
           _why5c),
    "6": ((_S10,), "10", "Moving the tip weight's c.g. aft lowers the flutter speed sharply, "
          "forward raises it; the flutter frequency changes much less.", _item6, None),
    "7": (("table1_goland",), "9, Table 1",
          "Flutter is bending-torsion coalescence of the 1st torsion mode (Goland wing; the "
          "tip-weight wing's case I).", _item7, _why7),
    "8a": ((_S11,), "11",
           "A 0.7 store at mid-span lowers the flutter speed at all sweeps.", _item8a, _why8a),
    "8b": (("fig11_meeting",), "11", "Flutter and divergence speeds meet near Lambda = -51 "
           "deg for mu_w = 0 and 0.7 (taken as within 5 deg).", _item8b, _why8b),
    "8c": ((_S11, "fig11_meeting"), "12", "The flutter frequency goes to zero as that sweep "
           "is approached (taken as below half the unswept value).", _item8c, _why8c),
    "9a": ((_S13,), "13", "Moving a store from the root to mid-span lowers the flutter "
           "speed; further toward the tip raises it again.", _item9a, None),
    "9b": ((_S13,), "13", "Even small mu_w can lower it strongly.", _item9b, None),
    "9c": ((_S13,), "14", "The flutter frequency falls as the store moves outboard.",
           _item9c, None),
}


# ------------------------------------------------------------------ the doublet lattice
#: The doublet-lattice studies that stand in for the strip-theory studies of the flutter
#: claims (Table 1's study holds both models, along its axis ``unsteady``).
DLM_STUDIES = {_S11: "fig11_12_sweep_dlm", _S13: "fig13_14_store_position_dlm",
               "table1_goland": "table1_goland"}


def _model(ds: xr.Dataset, model: str) -> xr.Dataset:
    """One aerodynamic model's points of a study (all of them without an axis
    ``unsteady``), the lattice's dimensions of one value dropped."""
    if "unsteady" in ds.dims:
        ds = ds.sel(unsteady=model)
    return ds.squeeze([d for d in LATTICE if d in ds.dims and ds.sizes[d] == 1])


def _dlm_data(data: Datasets) -> dict[str, xr.Dataset]:
    """The doublet-lattice studies under the names of the strip-theory ones they stand in
    for, so that a claim's own check reads them."""
    out = {}
    for strip, name in DLM_STUDIES.items():
        ds = data.get(name)
        if ds is not None and ("unsteady" not in ds.dims or "dlm" in ds["unsteady"].values):
            out[strip] = _model(ds, "dlm")
    return out


def _grid_meetings(ds: xr.Dataset) -> dict[float, tuple[float | None, str]]:
    """R -> 0, per store mass: the sweep at which the flutter speed meets the divergence
    speed on the study's sweep grid (linear in V_F - V_D between the two grid sweeps where
    divergence stops being first), or None and where it lies off the grid."""
    one = ds.sel({R: 0.0}) if R in ds.dims else ds
    out = {}
    for mu in one.store0_mass_ratio.values:
        m = one.sel(store0_mass_ratio=mu)
        sweep = m.sweep.values
        gap = (m["flutter_speed"] - m["divergence_speed"]).values  # > 0: divergence first
        first = np.flatnonzero(~(gap > 0))  # flutter first, or no divergence
        if not first.size:
            out[float(mu)] = (None, f"aft of {sweep[-1]:g} deg")
        elif first[0] == 0:
            out[float(mu)] = (None, f"forward of {sweep[0]:g} deg")
        elif not np.isfinite(gap[first[0]]):
            out[float(mu)] = (None, f"between {sweep[first[0] - 1]:g} and "
                                    f"{sweep[first[0]]:g} deg")
        else:
            i = first[0]
            at = float(sweep[i - 1] + (sweep[i] - sweep[i - 1]) * gap[i - 1]
                       / (gap[i - 1] - gap[i]))
            out[float(mu)] = (at, f"{at:.1f} deg")
    return out


def _item8b_grid(data: Datasets) -> tuple[str, bool]:
    """8b where no meeting study was run: the meeting read off the sweep study's grid."""
    m = _grid_meetings(data[_S11])
    ok = all(at is not None and abs(at + 51.0) <= 5.0 for at, _ in m.values())
    return ("R -> 0: flutter meets divergence (interpolated on the sweep grid) at Lambda = "
            + ", ".join(f"{text} (mu_w = {mu:g})" for mu, (_, text) in m.items())), ok


def _item8c_grid(data: Datasets) -> tuple[str, bool]:
    """8c where no meeting study was run: f_F at the most forward sweep of the grid where
    flutter is critical."""
    f0 = _unswept_frequency(data)
    one = data[_S11].sel({R: 0.0, "store0_mass_ratio": 0.0})
    f = _critical(one, "flutter_frequency").dropna("sweep")
    sweep, first = float(f.sweep[0]), float(f[0])
    return (f"clean wing, R -> 0: f_F at the most forward sweep where flutter is critical "
            f"(Lambda = {sweep:g} deg) is {first:.2f} Hz, {first / f0:.2f} of the unswept "
            f"{f0:.2f} Hz"), first / f0 < 0.5


#: The flutter claims checked again on the doublet-lattice studies: item -> (the study
#: whose lattice twin the check reads, the check: the claim's own where it reads only
#: DLM_STUDIES' names; 8b and 8c from the sweep grid).
DLM_CLAIMS: dict[str, tuple[str, Check]] = {
    "7": ("table1_goland", _item7), "8a": (_S11, _item8a), "8b": (_S11, _item8b_grid),
    "8c": (_S11, _item8c_grid), "9a": (_S13, _item9a), "9b": (_S13, _item9b),
    "9c": (_S13, _item9c)}


def check_all(data: Datasets) -> list[Claim]:
    """Every claim whose studies are all in ``data`` ({study name: Dataset}), on the
    strip-theory points; a flutter claim also on the doublet-lattice studies, if any."""
    dlm = _dlm_data(data)
    data = {name: _model(ds, "strip") for name, ds in data.items()}
    out = []
    for item, (studies, figures, paper, check, why) in CLAIMS.items():
        if not all(study in data for study in studies):
            continue
        ours, agrees = check(data)
        if agrees:
            verdict, reason = VERDICTS[0], ""
        elif why is None:
            verdict, reason = VERDICTS[2], "not explained: a difference to investigate"
        else:
            verdict, reason = why(data)
        with_dlm = ""
        needs, dlm_check = DLM_CLAIMS.get(item, (None, None))
        if needs in dlm:
            text, holds = dlm_check(dlm)
            with_dlm = ("holds" if holds else "does not hold") + ": " + text
        out.append(Claim(item, figures, paper, ours, verdict, reason, with_dlm))
    return out

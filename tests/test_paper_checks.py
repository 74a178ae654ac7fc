"""The paper-behaviour checks of the report (wingstore.paper_checks).

Each check must say "agrees" for data that show the paper's stated behaviour
(../shared/reference/figures.md) and "differs" for data that do not; the thresholds
are the paper's own numbers (12 % for R = 100, -51 deg for the meeting of flutter and
divergence).  Built on small synthetic datasets, so these tests check the checks, not
the solver.
"""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from wingstore.paper_checks import CHECKS, EXPLANATIONS, check_all
from wingstore.study import STATUS

R = "wing.shear_ratio"


def verdict(item: str, **studies: xr.Dataset) -> bool:
    (check,) = [c for c in check_all(studies) if c.item == item]
    return check.agrees


def fig10(v_r0: list[float], v_r100: list[float]) -> xr.Dataset:
    v = np.array([v_r0, v_r100]).T
    return xr.Dataset({"flutter_speed": (("tip_store.offset", R), v),
                       "flutter_frequency": (("tip_store.offset", R), np.full(v.shape, 10.0)),
                       "status": (("tip_store.offset", R), np.zeros(v.shape, int))},
                      coords={"tip_store.offset": [-0.1, 0.0, 0.1], R: [0.0, 100.0]})


@pytest.mark.parametrize(("drop", "agrees"), [(0.13, True), (0.06, False)])
def test_item2b_uses_the_papers_12_percent(drop, agrees):
    ds = fig10([300.0, 250.0, 200.0], [290.0, 250.0 * (1 - drop), 195.0])
    assert verdict("2b", fig10_tip_weight_offset=ds) is agrees


def test_item6_flutter_speed_must_fall_as_the_tip_weight_moves_aft():
    assert verdict("6", fig10_tip_weight_offset=fig10([300.0, 250.0, 200.0], [1, 1, 1]))
    assert not verdict("6", fig10_tip_weight_offset=fig10([200.0, 250.0, 300.0], [1, 1, 1]))


def test_item7_goland_flutter_must_be_first_torsion():
    def table(mode: str) -> xr.Dataset:
        return xr.Dataset({"flutter_mode": ("solver.terms", np.array(["x", mode]))},
                          coords={"solver.terms": [4, 7]})
    assert verdict("7", table1_goland=table("1st torsion"))
    assert not verdict("7", table1_goland=table("1st bending"))


def fig11(meet: float) -> xr.Dataset:
    """Flutter critical aft of ``meet`` deg, divergence critical forward of it."""
    sweep = np.arange(-60.0, 61.0, 5.0)
    shape = (sweep.size, 2, 2)
    status = np.where(sweep[:, None, None] < meet, STATUS["diverged_first"],
                      STATUS["converged"]) * np.ones(shape, int)
    mu = np.array([0.0, 0.7])[None, :, None]
    v = (150.0 + sweep[:, None, None]) * (1.0 - 0.2 * mu) * np.ones(shape)
    f = np.where(sweep[:, None, None] < meet + 10, 1.0, 10.0) * np.ones(shape)
    dims = ("wing.sweep", "stores[0].mass_ratio", R)
    return xr.Dataset({"flutter_speed": (dims, v), "flutter_frequency": (dims, f),
                       "divergence_speed": (dims, 200.0 * np.ones(shape)),
                       "status": (dims, status)},
                      coords={"wing.sweep": sweep, "stores[0].mass_ratio": [0.0, 0.7],
                              R: [0.0, 100.0]})


@pytest.mark.parametrize(("meet", "agrees"), [(-50.0, True), (-40.0, False)])
def test_item8b_meeting_sweep_near_minus_51(meet, agrees):
    assert verdict("8b", fig11_12_sweep=fig11(meet)) is agrees


def test_item8c_flutter_frequency_must_fall_towards_the_meeting():
    assert verdict("8c", fig11_12_sweep=fig11(-50.0))
    ds = fig11(-50.0)
    ds["flutter_frequency"][:] = 10.0
    assert not verdict("8c", fig11_12_sweep=ds)


def test_item8a_a_store_must_lower_flutter_speed_at_every_sweep():
    ds = fig11(-50.0)
    assert verdict("8a", fig11_12_sweep=ds)
    ds["flutter_speed"].loc[{"wing.sweep": 40.0, "stores[0].mass_ratio": 0.7}] = 1e3
    assert not verdict("8a", fig11_12_sweep=ds)


def test_every_explanation_belongs_to_a_check_and_checks_need_their_studies():
    assert set(EXPLANATIONS) <= set(CHECKS)
    assert check_all({}) == []

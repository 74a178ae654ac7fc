"""Parametric studies (wingstore.study): expansion, validation, chunking and gathering.

The numbers a study reports must be those of the analysis functions it calls (the same
analysis through two interfaces), and chunking must not change anything.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import xarray as xr

import wingstore
from tests.conftest import goland_dict
from wingstore.study import STATUS, Study, gather


def store_base() -> dict:
    return goland_dict(stores=[{"mass_ratio": 0.0, "position": 0.5, "offset": 0.3,
                                "gyration": 0.1}])


def test_flutter_map_over_store_position_and_mass_matches_direct_calls():
    """A 2-D map the paper never drew: flutter speed over store position x store mass."""
    study = Study.from_config("map", {
        "analysis": "flutter", "base": store_base(),
        "axes": {"stores[0].position": {"start": 0.2, "stop": 1.0, "num": 3},
                 "stores[0].mass_ratio": [0.1, 0.7]}})
    ds = gather(study, [study.run(0, 4), study.run(4, 6)])
    assert ds["flutter_speed"].dims == ("stores[0].position", "stores[0].mass_ratio")
    assert ds["flutter_speed"].attrs["units"] == "m s-1"
    assert ds["stores[0].mass_ratio"].attrs["long_name"] == "store mass ratio mu"
    point = ds["flutter_speed"].isel({"stores[0].position": 1, "stores[0].mass_ratio": 1})
    case = wingstore.load_case(store_base()).replace(
        "stores[0].position", float(point["stores[0].position"])).replace(
        "stores[0].mass_ratio", 0.7)
    assert float(point) == wingstore.flutter(case).flutter_speed_m_s
    xr.testing.assert_identical(ds, gather(study, [study.run()]))


def test_modes_and_static_studies():
    modes = Study.from_config("m", {"analysis": "modes", "base": goland_dict(),
                                    "axes": {"wing.shear_ratio": [0.0, 100.0]}})
    ds = gather(modes, [modes.run()])
    np.testing.assert_array_equal(
        ds["frequency"].sel({"wing.shear_ratio": 100.0}),
        wingstore.modes(goland_dict(wing={"shear_ratio": 100.0}), count=6).frequencies_hz)
    static = Study.from_config("s", {"analysis": "static", "base": goland_dict(),
                                     "axes": {"wing.sweep": [-30.0, 0.0]},
                                     "options": {"pressure_ratio": 0.5}})
    ds = gather(static, [static.run()])
    assert ds["theta_eff_ratio"].dims == ("wing.sweep", "eta")
    np.testing.assert_array_equal(
        ds["theta_eff_ratio"].sel({"wing.sweep": -30.0}),
        wingstore.static_response(goland_dict(wing={"sweep": -30.0}),
                                  pressure_ratio=0.5).theta_eff_ratio)


def test_status_flags_divergence_before_flutter():
    """Beyond about -40 deg the Goland wing diverges before it flutters (theory.md sec. 9)."""
    study = Study.from_config("sweep", {"analysis": "flutter", "base": goland_dict(),
                                        "axes": {"wing.sweep": [-55.0, 0.0]}})
    ds = gather(study, [study.run()])
    assert ds["status"].values.tolist() == [STATUS["diverged_first"], STATUS["converged"]]
    assert ds["status"].attrs["flag_meanings"].split() == list(STATUS)


@pytest.mark.parametrize(("config", "message"), [
    ({"analysis": "flutterr"}, "studies.bad.analysis = 'flutterr': must be one of"),
    ({"analysis": "modes", "axes": {"wing.sweepp": [1.0]}}, "did you mean 'sweep'"),
    ({"analysis": "modes", "axes": {"wing.sweep": [0.0, 95.0]}},
     "studies.bad at wing.sweep = 95.0: wing.sweep = 95: must be a number in (-90, 90)"),
    ({"analysis": "modes", "axes": {"wing.sweep": []}}, "an axis needs at least one value"),
    ({"analysis": "modes", "axes": {"wing.sweep": {"start": 0, "stop": 1}}},
     "a range needs exactly start, stop, num"),
    ({"analysis": "modes", "options": {"max_speed": 3}}, "unknown option for modes"),
    ({"analysis": "modes", "axes": {"stores[0].position": [0.5]}}, "no such store"),
    ({"analysis": "modes", "extra": 1}, "studies.bad.extra: unknown key"),
])
def test_bad_study_is_rejected_before_running(config, message):
    with pytest.raises(wingstore.CaseError) as info:
        Study.from_config("bad", {"base": goland_dict(), **config})
    assert message in str(info.value) and "\n" not in str(info.value)


def test_chunks_must_cover_every_point():
    study = Study.from_config("d", {"analysis": "divergence", "base": goland_dict(),
                                    "axes": {"wing.sweep": [-20.0, 0.0, 10.0]}})
    with pytest.raises(wingstore.CaseError, match="cover every point"):
        gather(study, [study.run(0, 2)])


def test_vg_study_matches_direct_call():
    speeds = {"start": 20.0, "stop": 200.0, "num": 10}
    study = Study.from_config("v", {"analysis": "vg", "base": goland_dict(),
                                    "axes": {"wing.shear_ratio": [0.0]},
                                    "options": {"speeds": speeds, "roots": 3}})
    ds = gather(study, [study.run()])
    direct = wingstore.vg(goland_dict(), np.linspace(20.0, 200.0, 10))
    np.testing.assert_array_equal(ds["damping"].isel({"wing.shear_ratio": 0}),
                                  direct.damping[:, :3])
    assert ds["speed"].attrs["units"] == "m s-1"
    assert list(ds["root_label"].isel({"wing.shear_ratio": 0}).values) == list(
        direct.labels[:3])


@pytest.mark.parametrize("analysis", ["modes", "divergence", "static", "flutter", "vg"])
def test_a_failing_point_is_flagged_and_the_rest_finishes(analysis, monkeypatch, caplog):
    """One point whose solver raises gets status ``failed``, NaN values and a logged
    warning naming it; the other points are the direct results (issue 5)."""
    solver = {"modes": "modes", "divergence": "divergence", "static": "static_response",
              "flutter": "flutter", "vg": "vg"}[analysis]
    real = getattr(wingstore.study, solver)

    def fails_at_minus_20(case, *args, **kwargs):
        if case.wing.sweep == -20.0:
            raise np.linalg.LinAlgError("singular matrix")
        return real(case, *args, **kwargs)

    monkeypatch.setattr(wingstore.study, solver, fails_at_minus_20)
    options = {"vg": {"speeds": {"start": 50, "stop": 150, "num": 3}, "roots": 2}}
    cfg = {"analysis": analysis, "base": goland_dict(),
           "axes": {"wing.sweep": [-20.0, 0.0]}, "options": options.get(analysis, {})}
    study = Study.from_config("one_bad", cfg)
    with caplog.at_level("WARNING", logger="wingstore.study"):
        ds = gather(study, [study.run(0, 1), study.run(1, 2)])
    assert ds["status"].values.tolist() == [STATUS["failed"], STATUS["converged"]]
    bad, good = ds.sel({"wing.sweep": -20.0}), ds.sel({"wing.sweep": 0.0})
    for name, var in ds.data_vars.items():
        if var.dtype.kind == "f":
            assert bool(np.isnan(bad[name]).all()), name
            assert bool(np.isfinite(good[name]).any()), name
    monkeypatch.undo()
    direct = Study.from_config("direct", {**cfg, "axes": {"wing.sweep": [0.0]}})
    ref = gather(direct, [direct.run()]).isel({"wing.sweep": 0})
    for name in ds.data_vars:
        np.testing.assert_array_equal(good[name], ref[name])
    assert ["failed: LinAlgError: singular matrix" in r.getMessage()
            and "wing.sweep = -20.0" in r.getMessage() for r in caplog.records] == [True]


def test_a_point_that_does_not_converge_is_flagged_and_logged(monkeypatch, caplog):
    """A flutter search that reports ``converged=False`` gives status ``not_converged``
    and a warning in the log; the sweep goes on."""
    real = wingstore.study.flutter

    def unconverged_at_0(case, **kwargs):
        result = real(case, **kwargs)
        return dataclasses.replace(result, converged=case.wing.sweep != 0.0)

    monkeypatch.setattr(wingstore.study, "flutter", unconverged_at_0)
    study = Study.from_config("loose", {"analysis": "flutter", "base": goland_dict(),
                                        "axes": {"wing.sweep": [0.0, 10.0]}})
    with caplog.at_level("WARNING", logger="wingstore.study"):
        ds = gather(study, [study.run()])
    assert ds["status"].values.tolist() == [STATUS["not_converged"], STATUS["converged"]]
    assert np.isfinite(ds["flutter_speed"]).all()
    assert [r.getMessage().endswith("(wing.sweep = 0.0): not converged")
            for r in caplog.records] == [True]


def test_point_check_can_be_skipped_for_cluster_job_steps():
    """The pipeline's main process checks every point; a cluster job step, which re-reads
    the config, may skip it (check_points=False) but still checks the study's keys."""
    cfg = {"analysis": "modes", "base": goland_dict(), "axes": {"wing.sweep": [0.0, 95.0]}}
    with pytest.raises(wingstore.CaseError, match=r"wing\.sweep = 95\.0"):
        Study.from_config("s", cfg)
    study = Study.from_config("s", cfg, check_points=False)
    with pytest.raises(wingstore.CaseError, match=r"wing\.sweep = 95"):
        study.cases()
    with pytest.raises(wingstore.CaseError, match=r"studies\.s\.analysis"):
        Study.from_config("s", {**cfg, "analysis": "flutterr"}, check_points=False)

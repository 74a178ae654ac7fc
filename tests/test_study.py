"""Parametric studies (wingstore.study): expansion, validation, chunking and gathering.

The numbers a study reports must be those of the analysis functions it calls (the same
analysis through two interfaces), and chunking must not change anything.
"""

from __future__ import annotations

import dataclasses
import json
import os
import signal
import subprocess
import sys
import threading
import typing
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import wingstore
from tests.conftest import ROOT, goland_dict
from wingstore import flutter_solver, meeting, static, vibration
from wingstore.study import ANALYSES, STATUS, Study, gather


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
    assert ds["flutter_speed"].dims == ("store0_position", "store0_mass_ratio")
    assert ds["flutter_speed"].attrs["units"] == "m s-1"
    assert ds["store0_mass_ratio"].attrs["case_key"] == "stores[0].mass_ratio"
    assert ds["store0_mass_ratio"].attrs["symbol"] == "μ_w"
    point = ds["flutter_speed"].isel(store0_position=1).sel(store0_mass_ratio=0.7)
    case = wingstore.load_case(store_base()).replace(
        "stores[0].position", float(point.store0_position)).replace("stores[0].mass_ratio", 0.7)
    assert float(point) == wingstore.flutter(case).flutter_speed_m_s
    xr.testing.assert_identical(ds, gather(study, [study.run()]))


def test_modes_and_static_studies():
    modes = Study.from_config("m", {"analysis": "modes", "base": goland_dict(),
                                    "axes": {"wing.shear_ratio": [0.0, 100.0]}})
    ds = gather(modes, [modes.run()])
    direct = wingstore.modes(goland_dict(wing={"shear_ratio": 100.0}), count=6)
    np.testing.assert_array_equal(ds["frequency"].sel(shear_ratio=100.0), direct.frequencies_hz)
    np.testing.assert_array_equal(ds["heave_shape"].sel(shear_ratio=100.0),
                                  direct.heave / (0.5 * 1.8288))
    static = Study.from_config("s", {"analysis": "static", "base": goland_dict(),
                                     "axes": {"wing.sweep": [-30.0, 0.0]},
                                     "options": {"pressure_ratio": 0.5}})
    ds = gather(static, [static.run()])
    assert ds["theta_eff_ratio"].dims == ("sweep", "eta")
    np.testing.assert_array_equal(
        ds["theta_eff_ratio"].sel(sweep=-30.0),
        wingstore.static_response(goland_dict(wing={"sweep": -30.0}),
                                  pressure_ratio=0.5).theta_eff_ratio)


def test_status_flags_divergence_before_flutter():
    """Beyond about -45 deg the Goland wing diverges before it flutters (theory.md sec. 9)."""
    study = Study.from_config("sweep", {"analysis": "flutter", "base": goland_dict(),
                                        "axes": {"wing.sweep": [-55.0, 0.0]}})
    ds = gather(study, [study.run()])
    assert ds["status"].values.tolist() == [STATUS["diverged_first"], STATUS["converged"]]
    assert ds["status"].attrs["flag_meanings"].split() == list(STATUS)


def test_a_wing_that_does_not_diverge_is_converged_with_no_divergence_speed():
    """At 30 deg aft the Goland wing's p-k system does not diverge below the maximum speed:
    its flutter point converges with the divergence speed NaN, "none" (an optional
    output), not a failure (the committed CI baselines of fig11_12_sweep have such
    points)."""
    study = Study.from_config("aft", {"analysis": "flutter", "base": goland_dict(),
                                      "axes": {"wing.sweep": [30.0]}})
    ds = gather(study, [study.run()])
    assert ds["status"].values.tolist() == [STATUS["converged"]]
    assert np.isnan(ds["divergence_speed"]).all()
    assert np.isfinite(ds["flutter_speed"]).all()


def test_checking_a_config_imports_no_solver_xarray_or_matplotlib():
    """workflow/run and the Snakefile check the config on every run (a no-op rerun is
    mostly that): it must not pay for scipy, xarray or matplotlib (1.4 s of imports before
    they were deferred).  The package's names and submodules still resolve on use."""
    code = ("import sys; from wingstore.study.config import load; "
            "load(['config/config.yaml'], check_points=True); "
            "print(sorted({'scipy', 'xarray', 'matplotlib', 'panelaero'} & set(sys.modules)))")
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                          text=True, check=True)
    assert done.stdout.strip() == "[]"
    assert wingstore.dlm.K_GRID[0] == 0.0 and wingstore.modes is vibration.modes
    assert "flutter" in dir(wingstore)
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        wingstore.nope  # noqa: B018


def test_a_strip_theory_flutter_solve_imports_no_doublet_lattice_or_optimizer():
    """A solve job of strip-theory flutter points starts without scipy.optimize (through
    scipy.interpolate, the doublet lattice's spline, or the assignment of the start roots:
    0.2-0.3 s of every such job), and still gives the flutter answer."""
    code = ("import sys, wingstore; from wingstore.study.jobs import solve_job; "
            "f = wingstore.flutter(wingstore.goland_case()); "
            "print(round(f.flutter_speed_m_s, 1), sorted({'scipy.optimize', "
            "'scipy.interpolate', 'wingstore.dlm', 'panelaero'} & set(sys.modules)))")
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                          text=True, check=True)
    assert done.stdout.strip() == "137.0 []"


def test_meeting_study_finds_where_flutter_meets_divergence():
    """The meeting analysis: V_F = V_D at the sweep it reports, to its tolerance."""
    study = Study.from_config("meet", {"analysis": "meeting", "base": goland_dict(),
                                       "axes": {"aero.strip_theory": ["bcg"]},
                                       "options": {"sweep_range": [-60, -30]}})
    ds = gather(study, [study.run()]).isel(strip_theory=0)
    sweep = float(ds["meeting_sweep"])
    at = wingstore.flutter(goland_dict(wing={"sweep": sweep}), max_speed=1000.0)
    assert at.flutter_speed_m_s == pytest.approx(at.divergence_speed_m_s, rel=1e-3)
    assert float(ds["meeting_speed"]) == pytest.approx(at.divergence_speed_m_s, rel=1e-9)
    assert float(ds["meeting_gap"]) < 1e-3 and int(ds["status"]) == STATUS["converged"]
    # a degree further forward divergence is critical, a degree aft flutter
    fwd, aft = (wingstore.flutter(goland_dict(wing={"sweep": sweep + d}), max_speed=1000.0)
                for d in (-1.0, 1.0))
    assert fwd.divergence_speed_m_s < fwd.flutter_speed_m_s
    assert aft.flutter_speed_m_s < aft.divergence_speed_m_s


@pytest.mark.parametrize("side_by_side", [2, meeting.SIDE_BY_SIDE])
def test_meeting_batch_gives_the_single_case_answers(side_by_side, monkeypatch):
    """Searches side by side (one flutter_batch a round) give each case's own meeting, to
    the last bit: searches of different lengths (another store, the static divergence
    speed) and ones that end after their scan (no meeting in the range); all three side
    by side, or two and then one (SIDE_BY_SIDE)."""
    monkeypatch.setattr(meeting, "SIDE_BY_SIDE", side_by_side)
    cases = [goland_dict(), goland_dict(stores=[{"mass_ratio": 0.7, "position": 0.5,
                                                 "offset": 0.3, "gyration": 0.1}]),
             goland_dict(aero={"strip_theory": "full"})]
    for kind, span in (("dynamic", (-60.0, -30.0)), ("static", (-20.0, -10.0))):
        together = meeting.meeting_batch(cases, kind, span)
        assert together == [meeting.meeting(c, kind, span) for c in cases]
        assert all((m.sweep_deg is None) == (kind == "static") for m in together)


def test_meeting_with_marches_stopped_past_divergence_is_the_whole_range_meeting(monkeypatch):
    """The meeting's flutter solutions end just past V_D (flutter_batch's stop_past), and
    the whole range is solved only where Brent's method needs the value of V_F - V_D: the
    same meetings to the bit as with every solution over the whole range."""
    cases = [goland_dict(), goland_dict(stores=[{"mass_ratio": 0.7, "position": 0.5,
                                                 "offset": 0.3, "gyration": 0.1}])]
    real, asked = meeting.flutter_batch, []

    def counted(cases, max_speed, stop_past):
        asked.extend(stop_past)
        return real(cases, max_speed, stop_past)

    for kind in ("dynamic", "static"):
        monkeypatch.setattr(meeting, "flutter_batch", counted)
        got = meeting.meeting_batch(cases, kind, (-65.0, -25.0))
        monkeypatch.setattr(meeting, "flutter_batch", lambda cases, top, _: real(cases, top))
        want = meeting.meeting_batch(cases, kind, (-65.0, -25.0))
        for g, w in zip(got, want, strict=True):
            assert g.sweep_deg is not None
            assert (g.sweep_deg, g.speed_m_s, g.gap) == (w.sweep_deg, w.speed_m_s, w.gap)
            assert g.flutter.crossings == tuple(c for c in w.flutter.crossings
                                                if c.speed_m_s <= g.flutter.max_speed_m_s)
    assert 0 < asked.count(None) < asked.count("dynamic") + asked.count("static")


def test_meeting_batch_with_a_failing_round_raises_and_does_not_hang(monkeypatch):
    """A flutter_batch that raises for one search's sweep raises in every search of that
    round; the searches end (none waits for another for ever) and meeting_batch raises,
    so that the study falls back to its points one by one."""
    real = meeting.flutter_batch

    def fails_forward_of_minus_45(cases, *args):
        if any(c.wing.sweep < -45.0 and c.stores for c in cases):
            raise np.linalg.LinAlgError("singular matrix")
        return real(cases, *args)

    monkeypatch.setattr(meeting, "flutter_batch", fails_forward_of_minus_45)
    cases = [goland_dict(), goland_dict(stores=[{"mass_ratio": 0.7, "position": 0.5}])]
    outcome = []

    def search() -> None:
        with pytest.raises(np.linalg.LinAlgError):
            meeting.meeting_batch(cases, "dynamic", (-60.0, -30.0))
        outcome.append("raised")

    worker = threading.Thread(target=search)
    worker.start()
    worker.join(timeout=120)
    assert not worker.is_alive() and len(outcome) == 1


@pytest.mark.parametrize(("config", "message"), [
    ({"analysis": "flutterr"}, "studies.bad.analysis = 'flutterr': must be one of"),
    ({"analysis": "modes", "axes": {"wing.sweepp": [1.0]}}, "did you mean 'sweep'"),
    ({"analysis": "modes", "axes": {"wing.sweep": [0.0, 95.0]}},
     "studies.bad at wing.sweep = 95.0: wing.sweep = 95.0: must be a number in (-90, 90)"),
    ({"analysis": "modes", "axes": {"wing.sweep": []}}, "an axis needs at least one value"),
    ({"analysis": "modes", "axes": {"wing.sweep": {"start": 0, "stop": 1}}},
     "a range needs exactly start, stop, num"),
    ({"analysis": "modes", "options": {"max_speed": 3}}, "unknown option for modes"),
    ({"analysis": "modes", "axes": {"stores[0].position": [0.5]}}, "no such store"),
    ({"analysis": "modes", "extra": 1}, "studies.bad.extra: unknown key"),
    ({"analysis": "modes", "axes": {"wing.sweep": [0.0, 0.0, 10.0]}}, "a value is given twice"),
    ({"analysis": "modes", "axes": {"wing.sweep": [0.0], "wing..sweep": [1.0]}},
     "malformed key path"),
])
def test_bad_study_is_rejected_before_running(config, message):
    with pytest.raises(wingstore.CaseError) as info:
        Study.from_config("bad", {"base": goland_dict(), **config})
    assert message in str(info.value) and "\n" not in str(info.value)


def test_two_axes_over_one_key_are_refused():
    """``stores[-1]`` of a one-store case is ``stores[0]``: both axes would set one key."""
    with pytest.raises(wingstore.CaseError, match=r"sets stores\[0\]\.position, as the axis"):
        Study.from_config("two", {"analysis": "modes", "base": store_base(),
                                  "axes": {"stores[0].position": [0.2],
                                           "stores[-1].position": [0.4]}})


def test_chunks_must_cover_every_point():
    study = Study.from_config("d", {"analysis": "divergence", "base": goland_dict(),
                                    "axes": {"wing.sweep": [-20.0, 0.0, 10.0]}})
    with pytest.raises(wingstore.CaseError, match="cover every point"):
        gather(study, [study.run(0, 2)])


def test_a_chunk_of_another_study_or_definition_is_refused():
    """The digest of the canonical definition decides: another study's chunk, or one of
    this study's earlier definition, is not gathered."""
    cfg = {"analysis": "divergence", "base": goland_dict(), "axes": {"wing.sweep": [-20, 0]}}
    study = Study.from_config("d", cfg)
    same = Study.from_config("d", {**cfg, "axes": {"wing.sweep": [-20.0, 0.0]}})
    assert same.digest == study.digest  # 0 and 0.0 are one definition
    edited = Study.from_config("d", {**cfg, "axes": {"wing.sweep": [-20.0, 1.0]}})
    assert edited.digest != study.digest
    with pytest.raises(wingstore.CaseError, match="computed for 'd' with another definition"):
        gather(study, [edited.run()])


def test_the_definition_rebuilds_the_study_with_its_axes_in_order():
    """The solve jobs rebuild a study from its definition through sorted JSON: the axes
    must keep their order (else the points would be labelled wrongly)."""
    cfg = {"analysis": "divergence", "base": goland_dict(),
           "axes": {"wing.sweep": [-20.0, 0.0], "wing.shear_ratio": [0.0, 100.0]}}
    study = Study.from_config("d", cfg)
    again = Study.from_config("d", json.loads(json.dumps(study.definition(), sort_keys=True)))
    assert again.dims == study.dims == ("sweep", "shear_ratio")
    assert again.digest == study.digest


def test_vg_study_matches_direct_call():
    speeds = {"start": 20.0, "stop": 200.0, "num": 10}
    study = Study.from_config("v", {"analysis": "vg", "base": goland_dict(),
                                    "axes": {"wing.shear_ratio": [0.0]},
                                    "options": {"speeds": speeds, "roots": 3}})
    ds = gather(study, [study.run()])
    direct = wingstore.vg(goland_dict(), np.linspace(20.0, 200.0, 10))
    np.testing.assert_array_equal(ds["damping"].sel(shear_ratio=0.0), direct.damping[:, :3])
    assert ds["speed"].attrs["units"] == "m s-1"
    assert list(ds["root_label"].sel(shear_ratio=0.0).values) == list(direct.labels[:3])


def test_vg_roots_beyond_a_small_basis_are_nan():
    """An axis over solver.terms may leave fewer roots than ``roots``: NaN, not a crash."""
    study = Study.from_config("v", {"analysis": "vg", "base": goland_dict(),
                                    "axes": {"solver.terms": [1, 3]},
                                    "options": {"speeds": [50.0], "roots": 4}})
    ds = gather(study, [study.run()])
    assert np.isnan(ds["frequency"].sel(terms=1).isel(root=[2, 3])).all()
    assert np.isfinite(ds["frequency"].sel(terms=3)).all()
    assert ds["status"].values.tolist() == [STATUS["not_found"], STATUS["converged"]]


def test_fewer_modes_than_asked_for_are_not_found():
    """One Galerkin term per field has fewer natural modes than ``count``: the missing
    ones are NaN and the point says so (status not_found), not converged."""
    study = Study.from_config("m", {"analysis": "modes", "base": goland_dict(),
                                    "axes": {"solver.terms": [1, 7]}, "options": {"count": 6}})
    ds = gather(study, [study.run()])
    assert ds["status"].values.tolist() == [STATUS["not_found"], STATUS["converged"]]
    assert np.isnan(ds["frequency"].sel(terms=1)).any()
    assert np.isfinite(ds["frequency"].sel(terms=7)).all()


def test_a_nan_result_of_a_converged_point_is_a_failure(monkeypatch, caplog):
    """A solver that returns NaN where a number is due (issue 11: such a static point was
    marked converged) makes the point ``failed``, with the reason in the log."""
    real = static.static_response

    def nan_at_2(case, **kwargs):
        result = real(case, **kwargs)
        if case.static.rigid_angle == 2.0:
            result = dataclasses.replace(result, theta_eff_ratio=result.theta_eff_ratio * np.nan)
        return result

    monkeypatch.setattr(static, "static_response", nan_at_2)
    study = Study.from_config("s", {"analysis": "static", "base": goland_dict(),
                                    "axes": {"static.rigid_angle": [2.0, 1.0]}})
    with caplog.at_level("WARNING", logger="wingstore.study"):
        ds = gather(study, [study.run()])
    assert ds["status"].values.tolist() == [STATUS["failed"], STATUS["converged"]]
    assert ["theta_eff_ratio is not finite" in r.getMessage() for r in caplog.records] == [True]


def test_a_full_disk_is_one_line_and_leaves_no_temporary_file(tmp_path, monkeypatch):
    """The netCDF library reports a full disk as RuntimeError('NetCDF: HDF error'), once
    a traceback and a 0-byte .tmp file (issue 11)."""
    from wingstore.study.files import write_result

    def full(self, path, *args, **kwargs):
        Path(path).write_bytes(b"")
        raise RuntimeError("NetCDF: HDF error")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", full)
    with pytest.raises(wingstore.CaseError) as info:
        write_result(xr.Dataset({"a": ("x", [1.0])}), tmp_path / "r.nc")
    message = str(info.value)
    assert "\n" not in message and message.startswith(f"{tmp_path / 'r.nc'}: cannot write")
    assert "NetCDF: HDF error" in message and "bytes free on its disk" in message
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("analysis", list(ANALYSES))
def test_a_failing_point_is_flagged_and_the_rest_finishes(analysis, monkeypatch, caplog):
    """One point whose solver raises gets status ``failed``, NaN values and a logged
    warning naming it; the other points are the direct results."""
    module, solver = {"modes": (vibration, "modes"), "divergence": (static, "divergence"),
                      "static": (static, "static_response"),
                      "flutter": (flutter_solver, "flutter_batch"),
                      "vg": (flutter_solver, "vg_batch"),  # (the single ones call the batch)
                      "meeting": (meeting, "meeting_batch")}[analysis]
    real = getattr(module, solver)

    def raise_at_2(case):
        if case.static.rigid_angle == 2.0:
            raise np.linalg.LinAlgError("singular matrix")

    if solver.endswith("_batch"):
        monkeypatch.setattr(module, solver, lambda cases, *a: [
            raise_at_2(c) or real([c], *a)[0] for c in cases])
    else:
        monkeypatch.setattr(module, solver,
                            lambda case, *a, **k: raise_at_2(case) or real(case, *a, **k))
    options = {"vg": {"speeds": {"start": 50, "stop": 150, "num": 3}, "roots": 2},
               "meeting": {"sweep_range": [-50, -35]}}
    cfg = {"analysis": analysis, "base": goland_dict(),
           "axes": {"static.rigid_angle": [2.0, 1.0]}, "options": options.get(analysis, {})}
    study = Study.from_config("one_bad", cfg)
    with caplog.at_level("WARNING", logger="wingstore.study"):
        ds = gather(study, [study.run(0, 1), study.run(1, 2)])
    assert ds["status"].values.tolist()[0] == STATUS["failed"]
    assert ds["status"].values.tolist()[1] != STATUS["failed"]
    bad, good = ds.sel(rigid_angle=2.0), ds.sel(rigid_angle=1.0)
    for name, var in ds.data_vars.items():
        if var.dtype.kind == "f":
            assert bool(np.isnan(bad[name]).all()), name
            assert bool(np.isfinite(good[name]).any()), name
    monkeypatch.undo()
    direct = Study.from_config("direct", {**cfg, "axes": {"static.rigid_angle": [1.0]}})
    ref = gather(direct, [direct.run()]).isel(rigid_angle=0)
    for name in ds.data_vars:
        np.testing.assert_array_equal(good[name], ref[name])
    assert ["failed: LinAlgError: singular matrix" in r.getMessage()
            and "static.rigid_angle = 2.0" in r.getMessage() for r in caplog.records] == [True]


def test_a_point_that_does_not_converge_is_flagged_and_logged(monkeypatch, caplog):
    """A flutter search that reports ``converged=False`` gives status ``not_converged``
    and a warning in the log; the sweep goes on."""
    real = flutter_solver.flutter_batch  # (flutter calls it)
    monkeypatch.setattr(flutter_solver, "flutter_batch", lambda cases, max_speed: [
        dataclasses.replace(f, converged=c.wing.sweep != 0.0)
        for c, f in zip(cases, real(cases, max_speed), strict=True)])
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
        study.check_points()
    with pytest.raises(wingstore.CaseError, match=r"studies\.s\.analysis"):
        Study.from_config("s", {**cfg, "analysis": "flutterr"}, check_points=False)


def test_study_work_is_its_points_times_the_analysis_cost_by_aerodynamic_model():
    """Study.work, from which the pipeline orders its jobs and picks the studies it solves
    in Snakemake's own process: each point costs its analysis' point_seconds for its
    aero.unsteady, whether the model is the base's or an axis (Table 1's [strip, dlm]),
    and the doublet-lattice points planform_seconds for each planform of the lattice they
    span (sweeps, not store positions)."""
    flutter = ANALYSES["flutter"]
    cost, table = flutter.point_seconds, flutter.planform_seconds
    sweeps = {"wing.sweep": [-20.0, -10.0, 0.0]}
    stores = {"stores[0].position": [0.2, 0.5]}
    base = goland_dict(stores=[{"mass_ratio": 0.3, "position": 0.5}])
    strip = Study.from_config("s", {"analysis": "flutter", "base": base,
                                    "axes": {**sweeps, **stores}})
    assert strip.work == pytest.approx(6 * cost["strip"], rel=1e-12)
    lattice = Study.from_config("s", {"analysis": "flutter", "base": {
        **base, "aero": {"unsteady": "dlm"}}, "axes": {**sweeps, **stores}})
    assert lattice.work == pytest.approx(6 * cost["dlm"] + 3 * table, rel=1e-12)
    both = Study.from_config("s", {"analysis": "flutter", "base": goland_dict(),
                                   "axes": {**sweeps, "aero.unsteady": ["strip", "dlm"]}})
    assert both.work == pytest.approx(3 * (cost["strip"] + cost["dlm"] + table), rel=1e-12)
    assert table > cost["dlm"] > cost["strip"]  # a table costs more than a point
    models = set(typing.get_args(wingstore.case.Unsteady))  # every aero.unsteady allowed
    assert all(set(a.point_seconds) == models for a in ANALYSES.values())


def test_every_output_is_declared_once_with_units_and_its_dims():
    """The registry is the one place: a run's variables, dims and units are the declared
    ones, and a failed point's row has the same names and shapes."""
    for name, spec in ANALYSES.items():
        options = dict(spec.defaults)
        failed = spec.failed(options)
        assert set(failed) == set(spec.outputs), name
        sizes = spec.sizes(options)
        for var, out in spec.outputs.items():
            assert failed[var].shape == tuple(sizes[d] for d in out.dims), (name, var)
            assert out.text or out.units, (name, var)


@pytest.mark.parametrize("analysis", ["flutter", "vg"])
def test_a_chunk_solved_together_equals_its_points_solved_alone(analysis):
    """Study.run hands a chunk's points to the batched solver at once (issue 12); every
    point's values equal the single-point analysis to the last bit."""
    options = {"vg": {"speeds": {"start": 50, "stop": 250, "num": 5}, "roots": 3}}
    study = Study.from_config("batch", {
        "analysis": analysis, "base": store_base(),
        "axes": {"stores[0].position": [0.2, 0.6], "stores[0].mass_ratio": [0.1, 0.7],
                 "wing.shear_ratio": [0.0, 100.0]}, "options": options.get(analysis, {})})
    together = study.run()
    spec = ANALYSES[analysis]
    for i, case in enumerate(study.cases()):
        values, status = spec.run(case, study.options)
        assert int(together["status"][i]) == STATUS[status]
        for name, value in values.items():
            np.testing.assert_array_equal(together[name][i].values, value.astype(
                together[name].dtype))


def test_meeting_batch_interrupted_stops_every_search(monkeypatch):
    """Ctrl-C (SIGINT: KeyboardInterrupt in the calling thread) while searches run side by
    side ends them at their next request: meeting_batch raises it after at most the round
    that was being solved, and no search thread is left running (before, every search ran
    to its end first: a meeting job went on for seconds after Ctrl-C)."""
    real, rounds = meeting.flutter_batch, []

    def counted(cases, *args):
        rounds.append(len(cases))
        if len(rounds) == 2:  # as a terminal's Ctrl-C would, during the second round
            os.kill(os.getpid(), signal.SIGINT)
        return real(cases, *args)

    monkeypatch.setattr(meeting, "flutter_batch", counted)
    cases = [goland_dict(), goland_dict(stores=[{"mass_ratio": 0.7, "position": 0.5}])]
    before = threading.active_count()
    handler = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        with pytest.raises(KeyboardInterrupt):
            meeting.meeting_batch(cases, "dynamic", (-60.0, -30.0))
    finally:
        signal.signal(signal.SIGINT, handler)
    assert rounds == [14, 2]  # the scan of both searches, then the round under way
    assert threading.active_count() == before


def test_light_jobs_in_snakemakes_process_run_one_at_a_time(tmp_path, capsys):
    """The light jobs run in threads of Snakemake's process (jobs.run_in_process, started
    together as Snakemake starts them): they never overlap (netCDF4 and matplotlib are not
    thread-safe; two figure jobs at once crashed that process), each logs its line and what
    the package logs meanwhile (a quick study's not-converged points) to its own file and
    nowhere else, and a CaseError is one line on stderr and a failure (which the run:
    block raises as Snakemake's SpawnedJobError), no traceback."""
    import logging
    import time

    from wingstore.case import CaseError
    from wingstore.study.jobs import run_in_process

    inside, most, count = [0], [0], threading.Lock()

    def job(name: str) -> str:
        with count:
            inside[0] += 1
            most[0] = max(most[0], inside[0])
        logging.getLogger("wingstore.study").warning("point %s: not converged", name)
        time.sleep(0.05)
        with count:
            inside[0] -= 1
        return f"job {name}"

    class Seen(logging.Handler):  # what reaches the root logger (Snakemake's)
        def emit(self, record: logging.LogRecord) -> None:
            seen.append(record.getMessage())

    seen: list[str] = []
    root = logging.getLogger()
    root.addHandler(handler := Seen())
    try:
        threads = [threading.Thread(target=run_in_process,
                                    args=(job, n, str(tmp_path / f"{n}.log"))) for n in "abc"]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    finally:
        root.removeHandler(handler)
    assert most[0] == 1 and seen == []
    assert [(tmp_path / f"{n}.log").read_text() for n in "abc"] == [
        f"WARNING:wingstore.study:point {n}: not converged\nINFO:wingstore:job {n}\n"
        for n in "abc"]

    def foreign() -> str:
        raise CaseError("results/x.nc: not a readable result file")

    assert run_in_process(foreign, str(tmp_path / "x.log")) is False
    assert capsys.readouterr().err == "wingstore: error: results/x.nc: not a readable result file\n"
    assert (tmp_path / "x.log").read_text() == (
        "ERROR:wingstore:results/x.nc: not a readable result file\n")

"""Results never go stale or foreign, configs cannot run code, and a live run's lock is
respected.  Each test works on a copy of the CI run of tests/test_pipeline.py."""

from __future__ import annotations

import importlib.machinery
import importlib.util
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import xarray as xr
import yaml

import wingstore
from tests.conftest import ROOT, SNAKEMAKE, copy_workflow, run_snakemake

#: One worker runs this module (make test: pytest-xdist --dist loadgroup): it shares one
#: run of the CI DAG (tests/conftest.py workdir) with test_pipeline*.py.
pytestmark = pytest.mark.xdist_group("pipeline")
RUN = ROOT / "workflow" / "run"
RUN_ENV = {**os.environ, "OPENBLAS_NUM_THREADS": "1",
           "PATH": f"{SNAKEMAKE.parent}{os.pathsep}{os.environ['PATH']}"}


@pytest.fixture
def finished(workdir, tmp_path) -> Path:
    """A copy of the finished CI run (results, reports and Snakemake's records)."""
    where = tmp_path / "run"
    shutil.copytree(workdir, where, symlinks=True)
    return where


def mtimes(where: Path) -> dict[str, int]:
    return {str(p.relative_to(where)): p.stat().st_mtime_ns
            for p in (where / "results").rglob("*.nc")}


def edit_ci(where: Path, edit) -> None:
    path = where / "config" / "ci.yaml"
    config = yaml.safe_load(path.read_text())
    edit(config)
    path.write_text(yaml.safe_dump(config, sort_keys=False))


def test_an_edited_study_is_recomputed_and_nothing_else(finished):
    """Same number of points, other values: the study's data and its figure change, the
    other studies are not recomputed (the definition decides, not the point count)."""
    before = mtimes(finished)
    png = (finished / "reports" / "figures" / "fig02.png").read_bytes()
    edit_ci(finished, lambda c: c["studies"]["fig02_goland"]["axes"].update(
        {"wing.shear_ratio": [0, 99]}))
    done = run_snakemake(finished)
    assert done.returncode == 0, done.stderr
    assert "wingstore: note" not in done.stderr  # run_snakemake passes --force-use-threads
    ds = xr.load_dataset(finished / "results" / "fig02_goland.nc")
    assert ds["shear_ratio"].values.tolist() == [0.0, 99.0]
    after = mtimes(finished)
    changed = {p for p in after if after[p] != before.get(p)}
    assert changed == {"results/fig02_goland.nc"}
    assert (finished / "reports" / "figures" / "fig02.png").read_bytes() != png


def test_plain_snakemake_notes_that_it_runs_each_job_in_a_snakemake_of_its_own(finished):
    """Without --force-use-threads (which workflow/run passes) Snakemake starts one more
    Snakemake for each run: block, every job of this workflow: the run still works, and
    the Snakefile says once why it is slow."""
    target = "results/fig02_goland.nc"
    done = subprocess.run([str(SNAKEMAKE), "-c2", "--quiet", "--configfile=config/ci.yaml",
                           "--forcerun", target, "--", target], cwd=finished, env=RUN_ENV,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    notes = [s for s in done.stderr.splitlines() if s.startswith("wingstore: note:")]
    assert notes == ["wingstore: note: without --force-use-threads every job starts a "
                     "Snakemake of its own, which is much slower; workflow/run passes it "
                     "(config/README.md)"], done.stderr
    assert xr.load_dataset(finished / target).sizes


def test_a_chunk_of_another_study_is_refused_deleted_and_recomputed(finished):
    """A foreign chunk copied into a study's chunk folder is never gathered: the gather
    names it in one line, no traceback through the package, and deletes it; the next run
    recomputes it."""
    multi = next(p for p in (finished / "results").iterdir()
                 if p.is_dir() and len(list(p.glob("chunk-*.nc"))) > 1)
    other = next(p for p in (finished / "results").iterdir()
                 if p.is_dir() and p != multi)
    target = multi / "chunk-0000.nc"
    shutil.copy(other / "chunk-0000.nc", target)
    os.utime(target)  # newer than the gathered file: Snakemake regathers
    first = run_snakemake(finished)
    assert first.returncode != 0
    line = [s for s in first.stderr.splitlines() if s.startswith("wingstore: error:")]
    assert len(line) == 1 and "deleted it, run again" in line[0], first.stderr
    # Snakemake's account of the failed job names the workflow's lines, not the package's
    assert f'File "{Path(wingstore.__file__).resolve().parent}' not in first.stderr, first.stderr
    assert not target.exists()
    second = run_snakemake(finished)
    assert second.returncode == 0, second.stderr
    xr.load_dataset(finished / "results" / f"{multi.name}.nc")


def test_a_truncated_result_is_named_deleted_and_recomputed(finished):
    path = finished / "results" / "fig02_goland.nc"
    path.write_bytes(path.read_bytes()[:100])
    os.utime(finished / "results" / "fig02_goland.nc")
    (finished / "reports" / "figures" / "fig02.png").unlink()
    first = run_snakemake(finished)
    assert first.returncode != 0 and "not a readable result file" in first.stderr
    second = run_snakemake(finished)
    assert second.returncode == 0, second.stderr
    assert (finished / "reports" / "figures" / "fig02.png").exists()


def run_wrapper(where: Path, *args: str, timeout: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run([str(where / "workflow" / "run"), "-c1", "--quiet", *args],
                          cwd=where, env=RUN_ENV, capture_output=True, text=True,
                          timeout=timeout, check=False)


def test_a_yte_config_is_refused_before_snakemake_reads_it(tmp_path):
    """A config is data: a YTE template (whose ?expressions Snakemake would evaluate while
    reading --configfile) is refused by workflow/run in one line, and nothing runs."""
    copy_workflow(tmp_path)
    marker = tmp_path / "pwned"
    (tmp_path / "evil.yaml").write_text(
        "__use_yte__: true\nchunk_size: ?open(" + repr(str(marker)) + ", 'w').close() or 4\n")
    done = run_wrapper(tmp_path, "--configfile=evil.yaml")
    assert done.returncode != 0
    assert done.stderr.strip().splitlines() == [
        "wingstore: error: evil.yaml: __use_yte__: a config file is data; YTE templates (and "
        "the Python expressions in them) are not evaluated; write plain YAML"]
    assert not marker.exists()


def test_the_wrapper_leaves_a_bad_default_config_to_the_snakefile(tmp_path):
    """Without --configfile workflow/run reads no config (Snakemake reads none either; the
    Snakefile reads config/config.yaml safely): a mistake there still ends the run in one
    line naming the key, and nothing is built."""
    copy_workflow(tmp_path)
    path = tmp_path / "config" / "config.yaml"
    config = yaml.safe_load(path.read_text())
    config["studies"]["fig02_goland"]["axes"]["wing.sweep"] = [0, 95]
    path.write_text(yaml.safe_dump(config, sort_keys=False))
    done = run_wrapper(tmp_path, "all")
    assert done.returncode != 0
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("wingstore: error: studies.fig02_goland")
    assert "wing.sweep = 95" in lines[0], lines
    assert not any((tmp_path / d).exists() for d in ("results", "reports", "logs"))


def test_the_wrapper_respects_a_live_snakemake_run(tmp_path):
    """While a snakemake started directly holds the directory's lock, workflow/run says so
    in one line instead of unlocking it; once that run is gone, its stale lock is
    cleared and the wrapper runs."""
    copy_workflow(tmp_path)
    direct = subprocess.Popen([str(SNAKEMAKE), "-c1", "--configfile=config/ci.yaml", "all"],
                              cwd=tmp_path, env=RUN_ENV, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while not any((tmp_path / ".snakemake" / "locks").glob("*")):
            assert direct.poll() is None and time.monotonic() < deadline
            time.sleep(0.1)
        done = run_wrapper(tmp_path, "--configfile=config/ci.yaml", "-n")
        assert done.returncode != 0
        assert done.stderr.strip().splitlines() == [
            f"wingstore: error: a snakemake run (pid {direct.pid}) is using {tmp_path}; wait "
            "for it to finish (or stop it)"], done.stderr
    finally:
        os.killpg(direct.pid, signal.SIGKILL)
        direct.wait(timeout=60)
    assert any((tmp_path / ".snakemake" / "locks").glob("*"))  # left behind by the kill
    again = run_wrapper(tmp_path, "--configfile=config/ci.yaml", "-n")
    assert again.returncode == 0, again.stderr


@pytest.mark.parametrize(("args", "passed"), [
    (["-c2", "all"], ["--resources", "in_process=1", "-c2", "all"]),
    (["--resources", "mem_mb=900", "-n"], ["--resources", "in_process=1", "mem_mb=900", "-n"]),
    (["--res=mem_mb=900"], ["--res", "mem_mb=900", "in_process=1"]),
    (["--resources", "in_process=2"], ["--resources", "in_process=2"]),
    (["--resources=in_process=2"], ["--resources=in_process=2"]),
])
def test_the_wrapper_adds_in_process_to_the_resources_given(args, passed):
    """workflow/run limits the jobs of Snakemake's process to one at a time, also beside a
    --resources of one's own, which would replace a second --resources: its own is kept
    when it names in_process."""
    loader = importlib.machinery.SourceFileLoader("workflow_run", str(RUN))
    module = importlib.util.module_from_spec(importlib.util.spec_from_loader(loader.name, loader))
    loader.exec_module(module)
    assert module.with_in_process(args) == passed


def test_a_forked_job_logs_its_line_and_fails_in_one_line(tmp_path):
    """A solve job runs in a process forked for it (jobs.run_forked, as the solve rules'
    run: blocks call it): its line goes to its own log file; a CaseError there (a chunk
    past its study's last, a target asked for by name) is one line on stderr, no
    traceback, a failure, and nothing is written; so is a process killed (by SIGABRT
    here; the out-of-memory killer's is SIGKILL)."""
    config = ROOT / "config" / "ci.yaml"
    code = f"""
import os
import sys
from wingstore.study.config import load
from wingstore.study.jobs import run_forked, solve_job
study = load([{str(config)!r}], check_points=False).studies["fig02_goland"]
good = run_forked(solve_job, study, [0, 1], False, sys.argv[1] + "/good.nc",
                  sys.argv[1] + "/good.log")
bad = run_forked(solve_job, study, [study.size, study.size + 3], True, sys.argv[1] + "/bad.nc",
                 sys.argv[1] + "/bad.log")
killed = run_forked(os.abort, sys.argv[1] + "/killed.log")
print(study.size, good, bad, killed)
"""
    done = subprocess.run([sys.executable, "-c", code, str(tmp_path)], capture_output=True,
                          text=True, env=RUN_ENV, timeout=120, check=True)
    size, *succeeded = done.stdout.split()
    size = int(size)
    assert succeeded == ["True", "False", "False"]
    assert done.stderr == (f"wingstore: error: studies.fig02_goland: no points {size} to "
                           f"{size + 3}: the study has {size} points (results/fig02_goland/"
                           "chunk-NNNN.nc, chunk_size points each)\n"
                           f"wingstore: error: {tmp_path}/killed.log: the job's process was "
                           "killed by SIGABRT\n")
    assert xr.load_dataset(tmp_path / "good.nc").sizes["point"] == 1
    assert (tmp_path / "good.log").read_text() == (
        "INFO:wingstore:study fig02_goland: points 0 to 1\n")
    assert not (tmp_path / "bad.nc").exists()


def test_study_limits_are_checked_before_anything_is_built(tmp_path):
    """Two axes of 100 000 values (1e10 points) are refused at once, in one line."""
    copy_workflow(tmp_path)
    edit_ci(tmp_path, lambda c: c["studies"]["fig02_goland"]["axes"].update(
        {"wing.sweep": {"start": -50, "stop": 10, "num": 100000},
         "wing.shear_ratio": {"start": 0, "stop": 100, "num": 100000}}))
    start = time.monotonic()
    dry = subprocess.run([str(SNAKEMAKE), "-n", "--configfile=config/ci.yaml"], cwd=tmp_path,
                         env=RUN_ENV, capture_output=True, text=True, timeout=120, check=False)
    assert dry.returncode != 0 and time.monotonic() - start < 60
    assert ("studies.fig02_goland.axes: 10000000000 points; a study takes at most 1000000"
            in dry.stderr)

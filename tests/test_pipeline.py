"""The Snakemake DAG: config/ci.yaml through solve, gather, plot.

The gathered datasets must equal the same studies run directly through
wingstore.study (the DAG only splits the points into chunks), and a second run must
do nothing.
"""

from __future__ import annotations

import base64
import json
import os
import re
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
from wingstore.study import gather
from wingstore.study.config import load

#: One worker runs this module (make test: pytest-xdist --dist loadgroup): it shares one
#: run of the CI DAG (tests/conftest.py workdir) with test_pipeline*.py.
pytestmark = pytest.mark.xdist_group("pipeline")
CI = load([ROOT / "config" / "ci.yaml"], check_points=False)


def test_gathered_datasets_equal_direct_study_runs(workdir):
    for name, study in CI.studies.items():
        with xr.open_dataset(workdir / "results" / f"{name}.nc") as got:
            xr.testing.assert_allclose(got.load(), gather(study, [study.run()]),
                                       rtol=1e-12, atol=0)


#: cfchecks' tables (tests/cf/README.md): empty, as no wingstore variable has a
#: standard_name; with them cfchecks needs no network.
CF_TABLES = ["-s", "standard-names.xml", "-a", "area-types.xml", "-r", "region-names.xml"]


def cfchecks(paths: list[Path]) -> str:
    proc = subprocess.run([str(SNAKEMAKE.with_name("cfchecks")), *CF_TABLES, *map(str, paths)],
                          cwd=ROOT / "tests" / "cf", capture_output=True, text=True,
                          timeout=600, check=False)
    assert "Traceback" not in proc.stderr, proc.stderr
    return proc.stdout


def test_every_gathered_dataset_and_vg_file_is_cf(workdir, tmp_path):
    """cfchecks (CF-1.8) finds no error and gives no warning on any gathered dataset, nor
    on the command line's V-g file; every attribute that holds JSON is valid JSON, and a
    swept study's data select by sweep angle (issue 13)."""
    subprocess.run([sys.executable, "-m", "wingstore", "vg", str(ROOT / "examples" /
                    "goland.yaml"), "--speeds", "5:300:20", "--out", "vg.nc"],
                   cwd=tmp_path, check=True, capture_output=True)
    files = [*sorted((workdir / "results").glob("*.nc")), tmp_path / "vg.nc"]
    assert len(files) == len(CI.studies) + 1
    report = cfchecks(files)
    assert report.count("ERRORS detected: 0") == len(files), report
    assert report.count("WARNINGS given: 0") == len(files), report
    for path in files:
        with xr.open_dataset(path) as ds:
            for key in ("study", "case"):
                if key in ds.attrs:
                    json.loads(ds.attrs[key])
            if "sweep" in ds.dims:
                assert ds.sel(sweep=ds.sweep.values[0]).sizes.get("sweep") is None


def test_the_readme_xarray_example_runs_on_the_results(workdir):
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    code = next(block.split("```")[0] for block in readme.split("```python\n")[1:]
                if "results/" in block.split("```")[0])
    env = {**os.environ, "MPLBACKEND": "Agg"}
    subprocess.run([sys.executable, "-c", code], cwd=workdir, env=env, check=True,
                   capture_output=True, timeout=120)


def test_second_run_does_nothing(workdir):
    dry = subprocess.run([str(SNAKEMAKE), "-n", "--configfile=config/ci.yaml", "all"],
                         cwd=workdir, capture_output=True, text=True, timeout=120)
    assert dry.returncode == 0 and "Nothing to be done" in dry.stdout + dry.stderr
    assert sorted(p.stem for p in (workdir / "results").glob("*.nc")) == sorted(CI.studies)


def test_every_configured_figure_is_drawn(workdir):
    for figure in CI.plots:
        png = (workdir / "reports" / "figures" / f"{figure}.png").read_bytes()
        pdf = (workdir / "reports" / "figures" / f"{figure}.pdf").read_bytes()
        assert png[:4] == b"\x89PNG" and pdf[:4] == b"%PDF"


def test_table1_sets_published_rows_beside_ours(workdir):
    """Table 1: the published Goland rows (docs/references.md) and this project's n = 7 row,
    within 1 % of the exact 494 km/h; the tip-weight rows only beside a labelled stand-in."""
    text = (workdir / "reports" / "table1.md").read_text()
    assert "| Goland & Luke (1948), exact | 494.0 | 11.25 |" in text
    ours = next(line for line in text.splitlines() if "this project**, n = 7" in line)
    assert abs(float(ours.split("|")[2]) - 494.0) < 4.94
    assert "**stand-in**" in text and "not public" in text


def test_bad_study_stops_before_any_job(tmp_path):
    copy_workflow(tmp_path)
    config = yaml.safe_load((ROOT / "config" / "ci.yaml").read_text())
    config["studies"]["fig02_goland"]["axes"]["wing.sweep"] = [0.0, 95.0]
    (tmp_path / "config" / "ci.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    done = run_snakemake(tmp_path)
    assert done.returncode != 0
    assert "studies.fig02_goland at wing.sweep = 95.0" in done.stderr
    assert not (tmp_path / "results").exists()


def test_every_study_of_the_paper_config_is_valid(tmp_path):
    """config/config.yaml (the full pipeline) passes the same checks before any job, and is
    what the Snakefile reads by default.  Its solve jobs start longest first (priority:
    their Study.work), after the jobs of Snakemake's process, which ask for in_process."""
    full = load([ROOT / "config" / "config.yaml"])
    assert all(s.size > 0 for s in full.studies.values())
    copy_workflow(tmp_path)
    dry = subprocess.run([str(SNAKEMAKE), "-n", "all"], cwd=tmp_path, capture_output=True,
                         text=True, timeout=120)
    assert dry.returncode == 0, dry.stderr
    for name in full.studies:  # a study of several chunks is solved chunk by chunk
        assert f"results/{name}.nc" in dry.stdout
        assert (f"results/{name}/chunk-0000.nc" in dry.stdout) == (full.chunks(name) > 1)
    jobs = re.findall(r"^rule (\w+):\n(?:    .*\n)*?    wildcards: study=(\S+)\n"
                      r"    priority: (\S+)\n    resources: (.*)$", dry.stdout, re.M)
    assert {name for _, name, _, _ in jobs} == set(full.studies)
    longest = max(study.work for study in full.studies.values())
    for rule, name, priority, resources in jobs:
        light = rule == "solve_quick"
        assert ("in_process=1" in resources) == light, (rule, resources)
        if light:
            assert float(priority) > longest, (name, priority)
        else:
            assert float(priority) == pytest.approx(full.studies[name].work, rel=1e-12)


def test_report_is_one_file_with_every_figure_and_table1(workdir):
    """The page embeds every figure (a data URI of the very PNG), so it can be moved
    alone; its table of contents links to every figure; nothing points outside it."""
    page = (workdir / "reports" / "index.html").read_text()
    for figure in CI.plots:
        png = (workdir / "reports" / "figures" / f"{figure}.png").read_bytes()
        assert f"data:image/png;base64,{base64.b64encode(png).decode()}" in page
        assert f"<a href='#{figure}'>" in page and f"<figure id='{figure}'>" in page
    assert "<th>source</th>" in page and "Goland &amp; Luke (1948), exact" in page
    assert "src='figures/" not in page and "../" + "shared" not in page
    summary = (workdir / "reports" / "summary.txt").read_text()
    assert summary.startswith("report: reports/index.html\nclaims of the paper: ")


def test_report_states_every_claim_and_counts_point_status(workdir):
    """The report checks each of the paper's claims on the gathered data (first, before
    the figures) and lists every study's point status."""
    from wingstore.report.paper_checks import CLAIMS

    page = (workdir / "reports" / "index.html").read_text()
    assert page.index("The paper's claims, checked on these results") < page.index("<figure")
    for item, (_, figures, *_) in CLAIMS.items():
        assert f"<td>{item}</td><td>{figures}</td>" in page
    for name in CI.studies:
        assert f"<tr><td>{name}</td>" in page


def test_the_readme_config_of_ones_own_is_valid():
    """examples/my_study.yaml (README, "Studies of your own"): its study and both plots
    pass every check that runs before a job starts."""
    cfg = load([ROOT / "examples" / "my_study.yaml"])
    assert list(cfg.studies) == ["store_cg_vs_sweep"]
    assert cfg.studies["store_cg_vs_sweep"].size == 35
    assert sorted(cfg.plots) == ["store_cg_lines", "store_cg_map"] and cfg.table1 == {}


def test_ci_config_is_the_paper_config_with_coarser_axes():
    """config/ci.yaml extends config/config.yaml, so the two have the same studies,
    analyses, bases, axis keys in order, plots and captions; only values differ."""
    full = load([ROOT / "config" / "config.yaml"], check_points=False)
    assert list(CI.studies) == list(full.studies) and CI.plots == full.plots
    for name, study in full.studies.items():
        coarse = CI.studies[name]
        assert (coarse.analysis, coarse.base, [a.key for a in coarse.axes]) == (
            study.analysis, study.base, [a.key for a in study.axes]), name
        for axis, fine in zip(coarse.axes, study.axes, strict=True):
            assert len(axis.values) <= len(fine.values), (name, axis.key)


#: Regression tolerances: datasets to 1e-7 relative (the solvers converge far tighter; this
#: leaves room for BLAS differences), figures to an RMS of 2 grey levels (out of 255).
DATA_RTOL = 1e-7
IMAGE_RMS = 2.0
BASELINES = ROOT / "tests" / "baselines"


def test_gathered_datasets_match_baselines(workdir):
    """CI data regression: every gathered dataset of config/ci.yaml against the committed
    baseline (``make baselines`` regenerates them for a reviewed update)."""
    for name in CI.studies:
        with xr.open_dataset(workdir / "results" / f"{name}.nc") as got, \
                xr.open_dataset(BASELINES / f"{name}.nc") as want:
            xr.testing.assert_allclose(got.load(), want.load(), rtol=DATA_RTOL, atol=0)


def test_figures_match_baselines(workdir):
    """CI figure regression with matplotlib's image comparison."""
    from matplotlib.testing.compare import compare_images

    for figure in CI.plots:
        result = compare_images(str(BASELINES / "figures" / f"{figure}.png"),
                                str(workdir / "reports" / "figures" / f"{figure}.png"),
                                tol=IMAGE_RMS)
        assert result is None, result


#: Where the package's source files are (frames of a traceback through it name them).
PACKAGE = str(Path(wingstore.__file__).resolve().parent) + os.sep
#: The pipeline's entry point for `make figures` (workflow/run: stale-lock safe, resumes).
RUN = ROOT / "workflow" / "run"


def run_pipeline(where: Path, **popen) -> subprocess.Popen:
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1",
           "PATH": f"{SNAKEMAKE.parent}{os.pathsep}{os.environ['PATH']}"}
    # SIGINT as a terminal's Ctrl-C finds it, even when this suite runs in the background
    # of a shell without job control (which starts it with SIGINT ignored, inherited)
    return subprocess.Popen([str(where / "workflow" / "run"), "-c2", "--quiet",
                             "--configfile=config/ci.yaml", "all"], cwd=where, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            start_new_session=True, preexec_fn=_default_sigint, **popen)


def _default_sigint() -> None:
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def interrupt_after_some_chunks(where: Path, sig: signal.Signals) -> dict[Path, int]:
    """Start (or resume) the pipeline and send ``sig`` to its whole process group (as
    Ctrl-C or a killed session does) once a few more chunks are written; the mtimes of
    the chunks that Snakemake had recorded as finished."""
    chunks = where / "results"
    before = len(list(chunks.glob("*/chunk-*.nc")))
    proc = run_pipeline(where)
    deadline = time.monotonic() + 300
    while len(list(chunks.glob("*/chunk-*.nc"))) < before + 6:
        assert proc.poll() is None, "the run ended before it could be interrupted"
        assert time.monotonic() < deadline, "no chunk written within 300 s"
        time.sleep(0.1)
    os.killpg(proc.pid, sig)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode != 0
    assert not (where / "reports" / "index.html").exists()
    if sig == signal.SIGINT:  # Ctrl-C: workflow/run ends in one line of its own, above it
        # Snakemake's account of the jobs it cancelled, and no traceback through the
        # package: the solve jobs die of the signal (the server that forks them hands on
        # its default action: wingstore.study.forked); the other jobs run in Snakemake's
        # process
        assert proc.returncode == 130, err[-3000:]
        assert err.rstrip("\n").splitlines()[-1].startswith("wingstore: interrupted"), err
        assert not re.search(f'File "{re.escape(PACKAGE)}', err), err[-3000:]
    # a job killed between writing its file and Snakemake noting it done is redone
    incomplete = {base64.urlsafe_b64decode(p.name).decode()
                  for p in (where / ".snakemake" / "incomplete").glob("*")}
    return {p: p.stat().st_mtime_ns for p in chunks.glob("*/chunk-*.nc")
            if str(p.relative_to(where)) not in incomplete}


def test_runs_are_reproducible_even_when_interrupted(workdir, tmp_path):
    """A run interrupted part-way (SIGINT), resumed, killed (SIGKILL) and started again
    gives gathered datasets identical to the first run's (attributes included) and
    byte-identical PNG and PDF files: the runs are reproducible (the resumed runs compute
    most chunks afresh), each keeps the chunks finished before it and never reads a
    half-written file (chunks are written to a temporary name, then renamed).  One
    sequence serves both signals: it costs one run of the CI DAG, not two."""
    copy_workflow(tmp_path)
    finished: dict[Path, int] = {}
    for sig in (signal.SIGINT, signal.SIGKILL):
        kept = interrupt_after_some_chunks(tmp_path, sig)
        for chunk, mtime in finished.items():
            assert kept.get(chunk) == mtime, f"{chunk} was recomputed after {sig.name}"
        finished = kept
    again = run_pipeline(tmp_path)
    _, err = again.communicate(timeout=900)
    assert again.returncode == 0, err
    for chunk, mtime in finished.items():
        assert chunk.stat().st_mtime_ns == mtime, f"{chunk} was recomputed"
    for name in CI.studies:
        xr.testing.assert_identical(xr.load_dataset(tmp_path / "results" / f"{name}.nc"),
                                    xr.load_dataset(workdir / "results" / f"{name}.nc"))
    for figure in CI.plots:
        for ext in ("png", "pdf"):
            path = Path("reports") / "figures" / f"{figure}.{ext}"
            assert (tmp_path / path).read_bytes() == (workdir / path).read_bytes(), path
    for page in ("index.html", "table1.md", "summary.txt"):
        assert (tmp_path / "reports" / page).read_bytes() == (
            workdir / "reports" / page).read_bytes()

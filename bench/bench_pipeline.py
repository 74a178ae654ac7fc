"""Benchmark of the pipeline: `make figures` DAG from clean and as a no-op, the DAG
build (`snakemake -n`) of a 100 000-point study, and the test suite as `make test` runs
it.  Prints a table with issue 12's targets; asserts nothing.  Then the solve work of
each study of config/config.yaml in one process (``Study.run`` chunk by chunk, as the
jobs call it, the doublet lattice's tables computed afresh in an empty cache folder):
what the DAG from clean costs beside its jobs' start-up; beside it ``Study.work``, the
estimate from which the pipeline solves the studies of at most IN_PROCESS_SECONDS in
Snakemake's own process.

Usage: ``.venv/bin/python bench/bench_pipeline.py [--points N] [--no-tests]`` (after
``make test`` has installed the environment).  Each row is one run (the DAG from clean
takes minutes, so it is not repeated); run it on an idle machine: the times are
wall-clock.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml
from timing import positive_int

ROOT = Path(__file__).resolve().parents[1]
ENV = {**os.environ, "OPENBLAS_NUM_THREADS": "1",
       "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}


def timed(args: list[str], where: Path) -> float:
    """Wall time of the pipeline as `make figures` runs it (workflow/run)."""
    start = time.perf_counter()
    subprocess.run([str(where / "workflow" / "run"), *args], cwd=where, env=ENV, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def big_study(points: int) -> dict:
    """A divergence study of ``points`` points over sweep x R (1000 R values per sweep),
    beside the two small studies of Table 1 that every config has."""
    with open(ROOT / "config" / "config.yaml") as f:
        studies = yaml.safe_load(f)["studies"]
    per_sweep = 1000
    return {"chunk_size": 500, "studies": {
        "table1_goland": studies["table1_goland"],
        "table1_stand_in": studies["table1_stand_in"],
        "big": {"analysis": "divergence", "base": studies["fig02_goland"]["base"],
                "axes": {"wing.sweep": {"start": -50, "stop": 10,
                                        "num": max(points // per_sweep, 1)},
                         "wing.shear_ratio": {"start": 0, "stop": 1000, "num": per_sweep}}}}}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=positive_int, default=100_000)
    parser.add_argument("--no-tests", action="store_true", help="skip the test-suite row")
    parser.add_argument("--no-studies", action="store_true",
                        help="skip the per-study solve work")
    args = parser.parse_args(argv)
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        where = Path(scratch)
        for item in ("Snakefile", "config", "workflow"):
            (shutil.copytree if (ROOT / item).is_dir() else shutil.copy)(ROOT / item,
                                                                        where / item)
        rows.append(("make figures DAG from clean", timed(["--cores", "all"], where), 25.0))
        rows.append(("no-op rerun", timed(["--cores", "all"], where), 3.0))
        (where / "big.yaml").write_text(yaml.safe_dump(big_study(args.points)))
        rows.append((f"snakemake -n, {args.points} points",
                     timed(["-n", "--configfile=big.yaml"], where), 15.0))
    if not args.no_tests:  # the README's command itself (lint, then the suite)
        start = time.perf_counter()
        done = subprocess.run(["make", "--no-print-directory", "test"], cwd=ROOT, env=ENV,
                              check=False, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)
        name = "make test" + (f" (FAILED, exit {done.returncode})" if done.returncode else "")
        rows.append((name, time.perf_counter() - start, 240.0))
    print(f"{'run':<34}  {'wall s':>8}  {'target s':>8}")
    for name, seconds, target in rows:
        print(f"{name:<34}  {seconds:>8.1f}  {target:>8.1f}")
    if not args.no_studies:
        study_work()
    return 0


def study_work() -> None:
    """Seconds of solving per study of config/config.yaml, one process, one core."""
    with tempfile.TemporaryDirectory() as cache:
        os.environ["WINGSTORE_DLM_CACHE"] = cache  # the lattice's tables from scratch
        from wingstore.study.config import load

        config = load([ROOT / "config" / "config.yaml"])
        times = {}
        for name, study in config.studies.items():
            size = config.chunk_size_of(name)
            start = time.perf_counter()
            for first in range(0, study.size, size):
                study.run(first, min(first + size, study.size))
            times[name] = (study.size, config.chunks(name), time.perf_counter() - start,
                           study.work)
    print(f"\n{'study (config/config.yaml)':<34}  {'points':>6}  {'jobs':>4}  {'solve s':>8}"
          f"  {'estimate s':>10}")
    for name, (points, jobs, seconds, work) in sorted(times.items(), key=lambda t: -t[1][2]):
        print(f"{name:<34}  {points:>6}  {jobs:>4}  {seconds:>8.1f}  {work:>10.2f}")
    print(f"{'all':<34}  {sum(t[0] for t in times.values()):>6}  "
          f"{sum(t[1] for t in times.values()):>4}  {sum(t[2] for t in times.values()):>8.1f}"
          f"  {sum(t[3] for t in times.values()):>10.2f}")


if __name__ == "__main__":
    raise SystemExit(main())

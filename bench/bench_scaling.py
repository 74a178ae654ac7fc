"""How the pipeline scales with the number of points: validation, DAG build, job counts,
gather.  Prints tables (docs/scaling.md holds a run's numbers); asserts nothing.

For each number of points (1e3, 1e4, 1e5 by default) and chunk size, one divergence
study over sweep x R (as bench/bench_pipeline.py):

- validate: ``Study.from_config`` (every point is checked before any job; the Snakefile
  does this in every Snakemake process, the job steps on a cluster included);
- ``snakemake -n results/big.nc``: wall time of the dry run (parse, validate, build the
  DAG), its job count, and the Slurm jobs that ``--profile profiles/slurm`` makes of it
  (group jobs of the profile's group-components chunks, counted in the same output);
- gather: synthetic chunk files (the real variables and attributes of one solved point,
  repeated) read back and gathered by ``wingstore.study.gather`` into one Dataset, as
  the gather job does (``wingstore.study.jobs.gather_job``), then written.

Usage: ``.venv/bin/python bench/bench_scaling.py [--points N ...] [--chunk-sizes C ...]``
(after ``make test`` has installed the environment).  Each row is one run.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import xarray as xr
import yaml
from bench_pipeline import big_study
from timing import positive_int

from wingstore.study import Study, gather

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))
ENV = {**os.environ, "OPENBLAS_NUM_THREADS": "1"}


def config(points: int, chunk_size: int) -> dict:
    """The dry run's config: bench_pipeline's divergence study of ``points`` points over
    sweep x R (and the two small studies of Table 1), in chunks of ``chunk_size``."""
    return {**big_study(points), "chunk_size": chunk_size}


def dry_run(where: Path, points: int, chunk_size: int) -> tuple[float, int, int]:
    """Wall time (s) of ``snakemake -n`` with the Slurm profile, its job count and its
    group (Slurm) job count."""
    (where / "big.yaml").write_text(yaml.safe_dump(config(points, chunk_size)))
    start = time.perf_counter()
    # Target the gathered study (the default target `all` also wants Table 1's studies).
    done = subprocess.run([SNAKEMAKE, "-n", "--profile", "profiles/slurm",
                           "--configfile=big.yaml", "results/big.nc"], cwd=where, env=ENV,
                          check=True, capture_output=True, text=True, timeout=3600)
    seconds = time.perf_counter() - start
    out = done.stdout + done.stderr
    jobs = int(re.search(r"^total\s+(\d+)$", out, re.MULTILINE).group(1))
    groups = len(re.findall(r"Group job \S+ \(jobs in lexicogr", out))
    return seconds, jobs, groups


def gather_time(study: Study, chunk_size: int, scratch: Path) -> tuple[float, float, float]:
    """Seconds to read the chunk files, to gather them, and to write the result."""
    one = study.run(0, 1)
    folder = scratch / "chunks"
    folder.mkdir()
    paths = []
    for i, start in enumerate(range(0, study.size, chunk_size)):
        stop = min(start + chunk_size, study.size)
        chunk = one.isel(point=np.zeros(stop - start, dtype=int))
        chunk = chunk.assign_coords(point=np.arange(start, stop))
        paths.append(folder / f"chunk-{i:05d}.nc")
        chunk.to_netcdf(paths[-1])
    t0 = time.perf_counter()
    chunks = [xr.load_dataset(path) for path in paths]
    t1 = time.perf_counter()
    ds = gather(study, chunks)
    t2 = time.perf_counter()
    ds.to_netcdf(scratch / "big.nc")
    t3 = time.perf_counter()
    shutil.rmtree(folder)
    return t1 - t0, t2 - t1, t3 - t2


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=positive_int, nargs="+",
                        default=[1_000, 10_000, 100_000])
    parser.add_argument("--chunk-sizes", type=positive_int, nargs="+", default=[20, 500])
    args = parser.parse_args(argv)
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        where = Path(scratch)
        for item in ("Snakefile", "config", "workflow", "profiles"):
            (shutil.copytree if (ROOT / item).is_dir() else shutil.copy)(ROOT / item,
                                                                        where / item)
        for points in args.points:
            start = time.perf_counter()
            study = Study.from_config("big", config(points, 1)["studies"]["big"])
            validate = time.perf_counter() - start
            for chunk_size in args.chunk_sizes:
                dry, jobs, groups = dry_run(where, points, chunk_size)
                read, combine, write = gather_time(study, chunk_size, where)
                rows.append((study.size, chunk_size, -(-study.size // chunk_size), jobs,
                             groups, validate, dry, read, combine, write))
                print(*(f"{v:.2f}" if isinstance(v, float) else v for v in rows[-1]),
                      file=sys.stderr, flush=True)
    print(f"{'points':>7} {'chunk':>5} {'chunks':>6} {'jobs':>6} {'slurm':>5} "
          f"{'valid s':>7} {'-n s':>6} {'read s':>6} {'gather s':>8} {'write s':>7}")
    for size, chunk, chunks, jobs, groups, validate, dry, read, combine, write in rows:
        print(f"{size:>7} {chunk:>5} {chunks:>6} {jobs:>6} {groups:>5} {validate:>7.2f} "
              f"{dry:>6.1f} {read:>6.2f} {combine:>8.2f} {write:>7.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

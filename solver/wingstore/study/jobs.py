"""The pipeline's jobs, one function per rule, called by the run: blocks of workflow/ (the
solve jobs in processes of their own, the light ones in Snakemake's process).

Each reads only result files that carry the digest of the study definition it expects
(:func:`wingstore.study.files.read_result`) and writes atomically.  :func:`run_forked`
and :func:`run_in_process` log to the job's log file and turn a mistake found while
running (a foreign or corrupt file) into one line ``wingstore: error: ...`` and a failed
job, not a traceback.
"""

from __future__ import annotations

import json
import logging
import signal
import sys
import threading
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from ..case import CaseError
from .files import read_result, write_result, write_text
from .sweep import Study, gather

__all__ = ["figure_job", "gather_job", "report_job", "run_forked", "run_in_process",
           "solve_job", "table1_job"]

_LOG = logging.getLogger("wingstore")
#: One job at a time in Snakemake's process: netCDF4 (HDF5) and matplotlib are not
#: thread-safe (two figure jobs reading at once failed with "NetCDF: Can't open HDF5
#: attribute", or crashed the process), and the GIL would serialize them anyway.
_IN_PROCESS = threading.Lock()


def run_forked(job: Callable[..., str], *args: Any) -> bool:
    """``job(*args[:-1])`` in a process of its own (the solve jobs), logging to the log file
    ``args[-1]``: whether it succeeded.  A CaseError is one line on stderr; the caller, a
    run: block, then raises SpawnedJobError (Snakemake's "the job failed and has said
    why"; workflow/rules/common.smk, failed_unless), so that Snakemake's account of the
    failure names the workflow's lines only, not the package's.

    The process is forked from a server process (multiprocessing's forkserver, started by
    the first such job of a run) that has imported the solvers, xarray and netCDF once
    (:mod:`wingstore.study.forked`): a job starts in milliseconds instead of the 1 s of
    imports of a new Python (docs/scaling.md), and runs on a core of its own.  Before the
    job, multiprocessing runs the parent's main module again unless it is a package's
    ``__main__``: Snakemake's ``snakemake`` script costs a job 0.8 s of Snakemake's imports
    that way, so workflow/run starts ``python -m snakemake``.  Killed by a
    signal (Ctrl-C reaches every job: one process group), a job leaves no part of its
    output under the output's name (files.write_result writes a temporary name, then
    renames), at most that hidden temporary file, as kill -9 would; the next run writes
    over it."""
    import multiprocessing

    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(["wingstore.study.forked"])  # before the server starts
    process = context.Process(target=_forked, args=(job, args))
    process.start()
    process.join()
    if process.exitcode < 0 and process.exitcode != -signal.SIGINT:  # (Ctrl-C: said already)
        print(f"wingstore: error: {args[-1]}: the job's process was killed by "
              f"{signal.Signals(-process.exitcode).name}", file=sys.stderr)
    return process.exitcode == 0


def _forked(job: Callable[..., str], args: tuple) -> None:
    """The process of :func:`run_forked`: exit status 1 after a CaseError."""
    logging.basicConfig(filename=args[-1], level=logging.INFO, force=True)
    if not _attempt(job, args, _LOG):
        sys.exit(1)


def run_in_process(job: Callable[..., str], *args: Any) -> bool:
    """:func:`run_forked` for the light jobs (gather, figures, Table 1, the report, and the
    solves of quick studies of one chunk): run: blocks, which Snakemake runs in a thread of
    its own process, where xarray, matplotlib and the solvers are imported once for all of
    them.  One job at a time (_IN_PROCESS).  Its log file gets the job's line and what the
    package logs meanwhile (a point that failed or did not converge), through a handler on
    the package's logger, which meanwhile passes nothing on to the root logger
    (Snakemake's).  Whether it succeeded: after a CaseError, one line on stderr, the
    caller raises SpawnedJobError (as for :func:`run_forked`)."""
    with _IN_PROCESS:
        handler = logging.FileHandler(args[-1])
        handler.setFormatter(logging.Formatter(logging.BASIC_FORMAT))
        level, propagate = _LOG.level, _LOG.propagate
        _LOG.addHandler(handler)
        _LOG.setLevel(logging.INFO)
        _LOG.propagate = False
        try:
            done = _attempt(job, args, _LOG)
        finally:
            _LOG.removeHandler(handler)
            _LOG.setLevel(level)
            _LOG.propagate = propagate
            handler.close()
    return done


def _attempt(job: Callable[..., str], args: tuple, log: logging.Logger) -> bool:
    """``job(*args[:-1])``, the line it returns logged; False after a CaseError, logged
    and printed as one line ``wingstore: error: ...``."""
    try:
        log.info(job(*args[:-1]))
    except CaseError as exc:
        log.error("%s", exc)
        print(f"wingstore: error: {exc}", file=sys.stderr)
        return False
    return True


def solve_job(study: Study, points: Sequence[int], whole: bool, output: str) -> str:
    """Points ``start`` to ``stop`` of a study; ``whole``: all of them, gathered."""
    start, stop = points
    if not 0 <= start < stop <= study.size:  # a chunk target past the study's last chunk
        raise CaseError(f"studies.{study.name}: no points {start} to {stop}: the study has "
                        f"{study.size} points (results/{study.name}/chunk-NNNN.nc, chunk_size "
                        "points each)")
    ds = study.run(start, stop)
    write_result(gather(study, [ds]) if whole else ds, output)
    return f"study {study.name}: points {start} to {stop}"


def gather_job(name: str, definition: str, digest: str, chunks: Sequence[str],
               output: str) -> str:
    study = Study.from_config(name, json.loads(definition), check_points=False)
    parts = [read_result(path, name, digest) for path in chunks]
    write_result(gather(study, parts), output)
    return f"study {name}: {len(parts)} chunks"


def figure_job(name: str, spec: str, inputs: Mapping[str, str], digests: Mapping[str, str],
               png: str) -> str:
    from ..report.plots import render, save

    plot = json.loads(spec)
    data = {study: read_result(path, study, digests[study]) for study, path in inputs.items()}
    save(render(name, plot, data), Path(png).with_suffix(""), plot["caption"])
    return f"plot {name} from {', '.join(data)}"


def table1_job(roles: Mapping[str, str], inputs: Mapping[str, str],
               digests: Mapping[str, str], output: str) -> str:
    from ..report.table1 import table1_markdown

    data = {role: read_result(inputs[role], study, digests[study])
            for role, study in roles.items()}
    write_text(table1_markdown(data["goland"], data["stand_in"]), output)
    return f"wrote {output}"


def report_job(plots: str, figures: Sequence[str], table1: Sequence[str],
               studies: Sequence[str], digests: Mapping[str, str], page: str,
               summary: str) -> str:
    from ..report.html import report_html

    data = {Path(p).stem: read_result(p, Path(p).stem, digests[Path(p).stem])
            for p in studies}
    text = "".join(Path(p).read_text(encoding="utf-8") for p in table1)
    html, line = report_html({Path(p).stem: Path(p) for p in figures}, json.loads(plots),
                             text, data)
    write_text(html, page)
    write_text(line + "\n", summary)
    return line

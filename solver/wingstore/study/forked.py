"""What the server process that forks the pipeline's solve jobs imports once
(:func:`wingstore.study.jobs.run_forked`): the solvers, xarray and netCDF, so that no job
imports them again (about 1 s a process, docs/scaling.md).

It also gives SIGINT its default action, which the server, ignoring SIGINT itself, hands on
to every process it forks: Ctrl-C ends a job at once, and Snakemake relays what a job
prints, so a KeyboardInterrupt would show a traceback for every running job."""

import signal

signal.signal(signal.SIGINT, signal.SIG_DFL)

import netCDF4  # noqa: E402, F401
import scipy.linalg  # noqa: E402
import scipy.special  # noqa: E402, F401
import xarray  # noqa: E402, F401

from .. import dlm, flutter_solver, meeting, static, vibration  # noqa: E402, F401
from . import jobs  # noqa: E402, F401

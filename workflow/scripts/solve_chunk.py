"""Solve one chunk of a study's points (or a whole study of one chunk: rule solve_study,
gathered into its labelled dataset right away) and write it atomically.

A command of its own rather than a Snakemake script, whose preamble (Snakemake's imports
and its job object) cost every solve job about 0.2 s (docs/scaling.md).  Arguments:
CONFIG STUDY DIGEST START STOP WHOLE OUTPUT LOG, WHOLE 1 for a whole study.
"""

import signal

signal.signal(signal.SIGINT, signal.SIG_DFL)  # Ctrl-C: end now, no traceback (jobs.run)

import sys  # noqa: E402

from wingstore.study.jobs import planned_study, run, solve_job  # noqa: E402

config, name, digest, start, stop, whole, output, log = sys.argv[1:]
run(lambda: solve_job(planned_study(config, name, digest), [int(start), int(stop)],
                      whole == "1", output), log)

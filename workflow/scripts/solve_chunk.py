"""Solve one chunk of a study's points (or a whole study of one chunk: rule solve_study,
gathered into its labelled dataset right away) and write it atomically."""

import signal

signal.signal(signal.SIGINT, signal.SIG_DFL)  # Ctrl-C: end now, no traceback (jobs.run)

from wingstore.study.jobs import run, solve_job  # noqa: E402

sm = snakemake  # noqa: F821
run(solve_job, sm.wildcards.study, sm.params.definition, sm.params.points,
    sm.rule == "solve_study", sm.output[0], sm.log[0])

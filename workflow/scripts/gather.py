"""Gather a study's chunks into one labelled dataset (each chunk checked to be the study's)."""

import signal

signal.signal(signal.SIGINT, signal.SIG_DFL)  # Ctrl-C: end now, no traceback (jobs.run)

from wingstore.study.jobs import gather_job, run  # noqa: E402

sm = snakemake  # noqa: F821
run(gather_job, sm.wildcards.study, sm.params.definition, sm.params.digest, list(sm.input),
    sm.output[0], sm.log[0])

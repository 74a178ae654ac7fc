"""Write reports/index.html (one self-contained page) and the run's summary."""

import signal

signal.signal(signal.SIGINT, signal.SIG_DFL)  # Ctrl-C: end now, no traceback (jobs.run)

from wingstore.study.jobs import report_job, run  # noqa: E402

sm = snakemake  # noqa: F821
run(report_job, sm.params.plots, list(sm.input.figures), list(sm.input.table1),
    list(sm.input.studies), sm.params.digests, sm.output.page, sm.output.summary, sm.log[0])

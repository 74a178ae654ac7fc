"""Draw one plot of the config (PNG and PDF) from its gathered studies."""

import signal

signal.signal(signal.SIGINT, signal.SIG_DFL)  # Ctrl-C: end now, no traceback (jobs.run)

from wingstore.study.jobs import figure_job, run  # noqa: E402

sm = snakemake  # noqa: F821
run(figure_job, sm.wildcards.plot, sm.params.spec, dict(sm.input.items()), sm.params.digests,
    sm.output.png, sm.log[0])

"""Write the paper's Table 1 (Goland wing, tip-weight stand-in) as markdown."""

import signal

signal.signal(signal.SIGINT, signal.SIG_DFL)  # Ctrl-C: end now, no traceback (jobs.run)

from wingstore.study.jobs import run, table1_job  # noqa: E402

sm = snakemake  # noqa: F821
run(table1_job, sm.params.roles, dict(sm.input.items()), sm.params.digests, sm.output[0],
    sm.log[0])

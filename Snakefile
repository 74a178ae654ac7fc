# wingstore pipeline: studies -> chunks -> gathered NetCDF (results/<study>.nc) -> figures,
# Table 1 and the report (reports/).  config/README.md documents the config.
import os
import sys

from snakemake.utils import min_version

from wingstore.case import CaseError
from wingstore.study.config import load

min_version("9.0")

# config/config.yaml unless a --configfile is given (CI: config/ci.yaml); never both merged.
# wingstore reads the file itself (safely: no YAML tags, no YTE templates, no duplicate
# keys) and checks everything that can be checked before a job: a mistake ends the run
# here with one line "wingstore: error: ...".
CONFIG_FILES = workflow.configfiles or ["config/config.yaml"]
try:
    CONFIG = load(CONFIG_FILES, check_points=workflow.is_main_process)
except CaseError as exc:
    sys.exit(f"wingstore: error: {exc}")

# The doublet-lattice studies' influence matrices depend only on the planform, the lattice,
# the Mach number and k (wingstore.dlm, docs/theory.md section 7b): the jobs share them
# through this folder, unless the environment names another.
os.environ.setdefault("WINGSTORE_DLM_CACHE", "cache/dlm")

# Study names are identifiers (wingstore.study.NAME_PATTERN); chunk numbers are digits.
wildcard_constraints:
    study="[A-Za-z][A-Za-z0-9_-]*",
    chunk="[0-9]+",
    plot="[A-Za-z_][A-Za-z0-9_]*",

# On a cluster (profiles/slurm) only the solves are submitted, but for the quick studies of
# one chunk (workflow/rules/solve.smk); the rest is quick.  It runs in threads of this
# process (run: blocks, wingstore.study.jobs.run_in_process), which imports xarray,
# matplotlib and the solvers once for all those jobs instead of once a job (about 1 s each).
# Snakemake runs run: blocks so beside a cluster executor and with --force-use-threads
# (workflow/run passes it); without, it starts one more Snakemake for each such job.  The
# solve jobs are forked processes (study.jobs.run_forked); started as the `snakemake` script
# rather than `python -m snakemake` (workflow/run), Snakemake is imported again in each
# (0.8 s).  Each block imports its job: a run that checks the config, or has nothing to
# do, needs no xarray.
localrules: solve_quick, gather, figure, table1, report, all


onstart:
    if not getattr(workflow, "use_threads", True):  # a Snakemake without it: no note
        print("wingstore: note: without --force-use-threads every job starts a Snakemake "
              "of its own, which is much slower; workflow/run passes it (config/README.md)",
              file=sys.stderr)


def cancel_rate_limit_timers():
    """Snakemake 9's job rate limiter (--max-jobs-per-timespan, 100/1s by default) starts a
    1-s threading.Timer, not a daemon, after every round of jobs it starts, and Python waits
    for them before it exits: about 1 s at the end of every run with jobs.  The run is over
    here, so the rounds they would start have nothing left to do."""
    import threading

    for thread in threading.enumerate():
        if isinstance(thread, threading.Timer):
            thread.cancel()


onsuccess:
    cancel_rate_limit_timers()


onerror:
    cancel_rate_limit_timers()


include: "workflow/rules/common.smk"
include: "workflow/rules/solve.smk"
include: "workflow/rules/report.smk"


rule all:
    input:
        expand("results/{study}.nc", study=list(CONFIG.studies)),
        expand("reports/figures/{plot}.{ext}", plot=list(CONFIG.plots), ext=["png", "pdf"]),
        ["reports/table1.md"] if CONFIG.table1 else [],
        "reports/index.html",

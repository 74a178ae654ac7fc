# wingstore pipeline: studies -> chunks -> gathered NetCDF (results/<study>.nc).
import sys

from snakemake.exceptions import WorkflowError
from snakemake.utils import min_version, validate

from wingstore.case import CaseError
from wingstore.pipeline_config import check_files, config_error

min_version("9.0")

# config/config.yaml unless a --configfile is given (CI: config/ci.yaml); never both merged.
# Every user mistake ends the run here with one line "wingstore: error: ..." before any job.
if not config:
    try:

        configfile: "config/config.yaml"

    except WorkflowError as exc:  # wingstore's reader names the line; snakemake's does not
        try:
            check_files(["config/config.yaml"])
        except CaseError as problem:
            sys.exit(f"wingstore: error: {problem}")
        sys.exit(f"wingstore: error: config/config.yaml: {' '.join(str(exc).split())}")
try:
    check_files(workflow.configfiles)
    validate(config, "config/schema.yaml")
except (CaseError, WorkflowError) as exc:
    sys.exit(f"wingstore: error: {config_error(exc)}")

# A study name never holds a "/", so results/<study>.nc and its chunks cannot be confused.
wildcard_constraints:
    study="[^/]+",
    chunk="[0-9]+",
    figure="[^/]+",

# On a cluster (profiles/slurm) only the solves are submitted; the rest is quick.
localrules: gather, figure, table1, report, all


include: "workflow/rules/common.smk"
include: "workflow/rules/solve.smk"
include: "workflow/rules/gather.smk"
include: "workflow/rules/plot.smk"
include: "workflow/rules/table.smk"
include: "workflow/rules/report.smk"


rule all:
    input:
        expand("results/{study}.nc", study=list(config["studies"])),
        expand("reports/figures/{figure}.{ext}", figure=list(config["figures"]),
               ext=["png", "pdf"]),
        "reports/table1.md",
        "reports/index.html",

# wingstore pipeline: studies -> chunks -> gathered NetCDF (results/<study>.nc).
# Work in progress (issue 4): the CI figure regression against baselines is still to come.
from snakemake.utils import min_version, validate

min_version("9.0")

# config/config.yaml unless a --configfile is given (CI: config/ci.yaml); never both merged.
if not config:

    configfile: "config/config.yaml"


validate(config, "config/schema.yaml")

# A study name never holds a "/", so results/<study>.nc and its chunks cannot be confused.
wildcard_constraints:
    study="[^/]+",
    chunk="[0-9]+",
    figure="[^/]+",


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

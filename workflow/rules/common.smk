# Study objects and chunk bookkeeping, shared by the rules.  Every study and every one of
# its points is validated here, before any job starts.
import sys

from wingstore.case import CaseError
from wingstore.figures import FIGURES
from wingstore.pipeline_config import check_outputs
from wingstore.study import Study

try:
    # A cluster job step re-reads this file: its main process has checked every point.
    STUDIES = {name: Study.from_config(name, cfg, check_points=workflow.is_main_process)
               for name, cfg in config["studies"].items()}
    check_outputs(config["figures"], STUDIES)
except CaseError as exc:
    sys.exit(f"wingstore: error: {exc}")


def chunk_size(study):
    return STUDIES[study].chunk_size or config["chunk_size"]


def chunk_count(study):
    return -(-STUDIES[study].size // chunk_size(study))


def chunk_files(wildcards):
    """Named input function: every chunk of a study."""
    return expand("results/{study}/chunk-{chunk:04d}.nc", study=wildcards.study,
                  chunk=range(chunk_count(wildcards.study)))


def figure_studies(wildcards):
    """Named input function: the gathered studies a figure reads."""
    return {study: f"results/{study}.nc" for study in FIGURES[wildcards.figure][0]}

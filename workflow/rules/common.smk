# Study objects and chunk bookkeeping, shared by the rules.  Every study and every one of
# its points is validated here, before any job starts.
import sys

from wingstore.case import CaseError
from wingstore.study import Study

try:
    STUDIES = {name: Study.from_config(name, cfg) for name, cfg in config["studies"].items()}
except CaseError as exc:
    sys.exit(f"wingstore: error: {exc}")


def chunk_count(study):
    return -(-STUDIES[study].size // config["chunk_size"])


def chunk_files(wildcards):
    """Named input function: every chunk of a study."""
    return expand("results/{study}/chunk-{chunk:04d}.nc", study=wildcards.study,
                  chunk=range(chunk_count(wildcards.study)))

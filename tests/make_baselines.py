"""Regenerate the CI regression baselines (``make baselines``), for a reviewed update.

Runs the pipeline on config/ci.yaml in a scratch copy of the workflow and copies every
gathered dataset and every figure PNG into tests/baselines/.
"""

from __future__ import annotations

import shutil
import sys
import tempfile
from pathlib import Path

from tests.test_pipeline import ROOT, copy_workflow, run_snakemake

BASELINES = ROOT / "tests" / "baselines"


def main() -> int:
    with tempfile.TemporaryDirectory() as scratch:
        where = Path(scratch)
        copy_workflow(where)
        done = run_snakemake(where)
        if done.returncode != 0:
            print(done.stderr, file=sys.stderr)
            return 1
        shutil.rmtree(BASELINES, ignore_errors=True)
        (BASELINES / "figures").mkdir(parents=True)
        for path in sorted((where / "results").glob("*.nc")):
            shutil.copy(path, BASELINES / path.name)
        for path in sorted((where / "reports" / "figures").glob("*.png")):
            shutil.copy(path, BASELINES / "figures" / path.name)
    print(f"baselines written to {BASELINES.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

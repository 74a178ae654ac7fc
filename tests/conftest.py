"""Shared test data: the Goland wing (docs/references.md, section 1), and one finished
run of the CI pipeline that every pipeline test reads or copies (it costs a minute)."""

from __future__ import annotations

import copy
import os
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from wingstore.cases import GOLAND_WING

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
#: How workflow/run starts Snakemake (a module, so that forked solve jobs skip its script).
SNAKEMAKE_MODULE = [sys.executable, "-m", "snakemake"]

#: Lift slope 2 pi: the strip-theory value of the derived divergence (docs/references.md sec. 1).
TWO_PI = 6.283185307179586


def goland_dict(**sections: Any) -> dict[str, Any]:
    """The Goland case as a dict; keyword arguments add or replace whole sections or wing keys."""
    wing = copy.deepcopy(GOLAND_WING)
    wing.update(sections.pop("wing", {}))
    return {"wing": wing, **copy.deepcopy(sections)}


@pytest.fixture
def goland() -> dict[str, Any]:
    return goland_dict()


def run_snakemake(where: Path, *args: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1"}
    # the flags workflow/run passes (its locking and messages are tested on their own)
    return subprocess.run([*SNAKEMAKE_MODULE, "-c2", "--quiet", "--force-use-threads",
                           "--resources", "in_process=1", "--configfile=config/ci.yaml",
                           "all", *args], cwd=where,
                          env=env, capture_output=True, text=True, timeout=600)


def copy_workflow(where: Path) -> None:
    """The pipeline's files, without any results of the working tree."""
    for item in ("Snakefile", "config", "workflow"):
        (shutil.copytree if (ROOT / item).is_dir() else shutil.copy)(ROOT / item, where / item)


@pytest.fixture(scope="session")
def workdir(tmp_path_factory) -> Path:
    """config/ci.yaml run through the DAG from clean (tests/test_pipeline.py)."""
    where = tmp_path_factory.mktemp("pipeline")
    copy_workflow(where)
    done = run_snakemake(where)
    assert done.returncode == 0, done.stderr
    return where

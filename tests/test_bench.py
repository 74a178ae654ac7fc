"""The benchmarks' own inputs stay valid as the config and case specs change.

Running the benchmarks takes minutes (bench/), so the suite does not; but their inputs
are built in code, and a spec change can break them unseen: bench_pipeline's
100 000-point config kept the ``figures`` key after ``plots`` replaced it, and the bench
failed on its third row; later bench_scaling's config did the same.
"""

from __future__ import annotations

import importlib
import sys

from tests.conftest import ROOT
from wingstore.case import load_case
from wingstore.study.config import checked

sys.path.insert(0, str(ROOT / "bench"))
bench_flutter = importlib.import_module("bench_flutter")
bench_pipeline = importlib.import_module("bench_pipeline")
bench_scaling = importlib.import_module("bench_scaling")


def test_the_pipeline_bench_config_passes_the_checks():
    config = checked(bench_pipeline.big_study(2000), check_points=True)
    assert config.studies["big"].size == 2000


def test_the_scaling_bench_config_passes_the_checks():
    config = checked(bench_scaling.config(2000, 20), check_points=True)
    assert config.studies["big"].size == 2000 and config.chunk_size == 20


def test_the_flutter_bench_cases_are_valid():
    cases = bench_flutter.study(2)
    assert len(cases) == 12
    for raw in [*cases, bench_flutter.CLEAN, bench_flutter.STORES]:
        load_case(raw)

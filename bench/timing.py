"""Shared helpers of the benchmark scripts: the timing loop, and the CLI's integer option."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import wingstore
from wingstore.cli import positive_int


def time_analysis(raw: dict[str, Any], analysis: Callable[[wingstore.Case], object],
                  repeat: int, warmup: int, terms: int) -> list[float]:
    """Wall times (s) of ``analysis`` on a freshly validated case (validation not timed),
    after ``warmup`` untimed runs."""
    raw = {**raw, "solver": {"terms": terms}}
    times = []
    for i in range(warmup + repeat):
        case = wingstore.load_case(raw)
        start = time.perf_counter()
        analysis(case)
        elapsed = time.perf_counter() - start
        if i >= warmup:
            times.append(elapsed)
    return times


__all__ = ["positive_int", "time_analysis"]

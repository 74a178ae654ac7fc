"""Shared helpers of the benchmark scripts: timing loop and the --repeat option."""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from typing import Any

import wingstore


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


def positive_int(text: str) -> int:
    """argparse type: an integer >= 1."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer >= 1") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer >= 1")
    return value

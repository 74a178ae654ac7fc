"""The flutter solver against stored answers of the p-k solver before the speed-up (issue 12).

tests/reference/flutter_random_cases.json holds the flutter results of the 50 random cases
of tests/test_flutter_brute_force.py (RANDOM_CASES, max speed MAX_SPEED) as solved once by
the solver of the commit it names (tests/make_flutter_reference.py).  Every crossing must
come back: its kind, direction and mode, its speed and frequency within RTOL, and the
flutter point and the ``converged`` flag; ``flutter_batch`` must give exactly the answers
of ``flutter`` point by point.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import wingstore
from tests.test_flutter_brute_force import MAX_SPEED, RANDOM_CASES
from wingstore.flutter_solver import flutter_batch, vg_batch

REFERENCE = json.loads((Path(__file__).parent / "reference" / "flutter_random_cases.json")
                       .read_text())
#: Relative agreement of speeds and frequencies with the stored answers (issue 12).
RTOL = 1e-6
#: Divergence crossings whose root label changed on purpose: the old solver attributed the
#: divergence to the tracked root nearest p = 0 even when that root was oscillatory while
#: the tracker of the 1st bending root had followed the other real root of its split pair;
#: the divergence is now attributed to a tracked root on the real axis when there is one
#: (docs/theory.md, section 8).
RELABELLED = {7: "1st bending", 17: "1st bending", 43: "1st bending"}


def close(got: float | None, want: float | None, rtol: float = RTOL) -> bool:
    if got is None or want is None:
        return got is None and want is None
    return math.isclose(got, want, rel_tol=rtol, abs_tol=0.0)


def test_reference_was_made_before_the_speed_up():
    assert REFERENCE["max_speed_m_s"] == MAX_SPEED
    assert len(REFERENCE["results"]) == len(RANDOM_CASES) == 50


@pytest.mark.parametrize("index", range(len(RANDOM_CASES)), ids=lambda i: f"case{i:02d}")
def test_flutter_matches_reference(index):
    want = REFERENCE["results"][index]
    got = wingstore.flutter(RANDOM_CASES[index], max_speed=MAX_SPEED)
    assert close(got.flutter_speed_m_s, want["flutter_speed_m_s"])
    assert close(got.flutter_frequency_hz, want["flutter_frequency_hz"])
    assert got.flutter_mode == want["flutter_mode"]
    assert got.converged == want["converged"]
    assert close(got.divergence_speed_m_s, want["divergence_speed_m_s"], 1e-12)
    assert close(got.static_divergence_speed_m_s, want["static_divergence_speed_m_s"], 1e-12)
    assert len(got.crossings) == len(want["crossings"])
    for c, w in zip(got.crossings, want["crossings"], strict=True):
        assert (c.kind, c.direction) == (w["kind"], w["direction"])
        assert close(c.speed_m_s, w["speed_m_s"]) and close(c.frequency_hz, w["frequency_hz"])
        if c.kind == "divergence" and index in RELABELLED:
            assert (c.mode, w["mode"]) == (RELABELLED[index], "1st torsion")
        else:
            assert c.mode == w["mode"]
            assert c.bending_share == pytest.approx(w["bending_share"], abs=1e-6)


def test_flutter_batch_gives_the_single_point_answers():
    """All 50 cases (bases of 5 and 7 terms, R = 0 and R > 0, so several basis sizes)
    solved together: each answer equals flutter() of that case alone, to the last bit."""
    together = flutter_batch(RANDOM_CASES, MAX_SPEED)
    for raw, got in zip(RANDOM_CASES, together, strict=True):
        assert got == wingstore.flutter(raw, max_speed=MAX_SPEED)


def test_flutter_batch_takes_one_max_speed_per_case():
    raws = RANDOM_CASES[:3]
    tops = [300.0, 400.0, 250.0]
    for raw, top, got in zip(raws, tops, flutter_batch(raws, tops), strict=True):
        assert got == wingstore.flutter(raw, max_speed=top)
    with pytest.raises(wingstore.CaseError, match="max_speed"):
        flutter_batch(raws, [300.0])


def test_a_march_stopped_past_divergence_is_the_whole_range_below_it():
    """flutter_batch's stop_past (the meeting's solutions): each march ends at its first
    speed at or past the divergence speed of that kind, and everything below that speed is
    the whole range's to the bit (the march up to there and every crossing it brackets);
    a case without that divergence below the top is solved over the whole range.  Half
    the cases, one kind each, in one batch (stop_past per case)."""
    cases = RANDOM_CASES[::2]
    kinds = ["dynamic", "static"] * (len(cases) // 2) + ["dynamic"] * (len(cases) % 2)
    ended_early = {"dynamic": 0, "static": 0}
    for full, got, kind in zip(flutter_batch(cases, MAX_SPEED),
                               flutter_batch(cases, MAX_SPEED, kinds), kinds, strict=True):
        reached = got.max_speed_m_s
        v_d = (full.divergence_speed_m_s if kind == "dynamic"
               else full.static_divergence_speed_m_s)
        if v_d is None or v_d > reached:
            assert reached == MAX_SPEED
        else:
            assert v_d <= reached <= v_d + MAX_SPEED / 40  # within the march's base step
            ended_early[kind] += reached < MAX_SPEED
        assert got.crossings == tuple(c for c in full.crossings if c.speed_m_s <= reached)
        below = full.flutter_speed_m_s is not None and full.flutter_speed_m_s <= reached
        assert got.flutter_speed_m_s == (full.flutter_speed_m_s if below else None)
        assert got.static_divergence_speed_m_s == full.static_divergence_speed_m_s
    assert min(ended_early.values()) >= 3, ended_early
    with pytest.raises(wingstore.CaseError, match="stop_past"):
        flutter_batch(cases[:2], MAX_SPEED, "dynamc")
    for bad in (["static"], [["static"], None], 5):  # too few; unhashable; not a kind
        with pytest.raises(wingstore.CaseError, match="stop_past"):
            flutter_batch(cases[:2], MAX_SPEED, bad)


def test_vg_batch_gives_the_single_point_answers():
    speeds = np.linspace(10.0, 300.0, 30)
    raws = RANDOM_CASES[:6]
    for raw, got in zip(raws, vg_batch(raws, speeds), strict=True):
        want = wingstore.vg(raw, speeds)
        assert got.labels == want.labels
        for name in ("speeds_m_s", "frequency_hz", "damping", "decay_rate", "converged"):
            np.testing.assert_array_equal(getattr(got, name), getattr(want, name))

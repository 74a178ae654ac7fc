"""Where flutter meets divergence: the sweep angle at which the two speeds coincide.

Forward of that sweep divergence is the critical instability, aft of it flutter (the
paper's Fig. 11 and its "Lambda = -51 deg").  The meeting is found directly, as the root
in sweep of V_F(Lambda) - V_D(Lambda), not read off a sweep grid (docs/theory.md
section 9).  Two divergence speeds can be meant: the dynamic system's (p = 0 of the
flutter equations, lift slope 2 pi) or the static one of Eq. (18) with the case's lift
slope; ``divergence`` chooses.
"""

from __future__ import annotations

import itertools
import math
import threading
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np
import scipy.optimize

from .case import Case, CaseError, load_case
from .flutter_solver import DivergenceKind, Flutter, flutter_batch

__all__ = ["DivergenceKind", "Meeting", "meeting", "meeting_batch"]

#: A request for flutter solutions: the cases, and where their marches may end
#: (flutter_batch's stop_past).
Solve = Callable[[list[Case], DivergenceKind | None], list[Flutter]]

#: Sweep step of the scan that brackets the meeting before it is refined, deg.
SCAN_STEP = 5.0
#: Sweep tolerance of the refined meeting, deg.
SWEEP_TOLERANCE = 1e-3
#: Relative gap |V_F - V_D| / V_D at the refined sweep above which the flutter speed jumps
#: there (another root becomes critical) instead of meeting the divergence speed.
GAP_TOLERANCE = 1e-3
#: Searches run side by side at most (meeting_batch): a round holds all their flutter
#: cases at once, and 16 searches (a scan of 9 sweeps each) peaked at 270 MB (claim_8b).
SIDE_BY_SIDE = 16


@dataclass(frozen=True)
class Meeting:
    """The sweep at which flutter meets divergence (``None`` where they do not meet).

    ``flutter`` is the flutter solution at that sweep, usually solved only up to just past
    the divergence speed (its ``max_speed_m_s``; :func:`meeting`); ``gap`` the relative
    difference |V_F - V_D| / V_D there (0 for a true meeting, large where V_F jumps
    instead).
    """

    sweep_deg: float | None
    speed_m_s: float | None
    gap: float | None
    flutter: Flutter | None


def _divergence_speed(solution: Flutter, kind: DivergenceKind) -> float | None:
    # the flutter solution carries both (its static one is Eq. 18 of the case without its
    # stores, which do not enter it: the same number to the bit)
    if kind == "dynamic":
        return solution.divergence_speed_m_s
    return solution.static_divergence_speed_m_s


def meeting(case: Case | dict, divergence: DivergenceKind = "dynamic",
            sweep_range: tuple[float, float] = (-70.0, 0.0),
            max_speed: float = 1000.0) -> Meeting:
    """The sweep in ``sweep_range`` (deg) nearest its upper end at which the flutter speed
    falls below the divergence speed ``divergence`` ("dynamic" or "static").

    The case's own sweep is ignored.  A scan in SCAN_STEP brackets the sign change of
    V_F - V_D (no flutter below ``max_speed`` counts as V_F above V_D, no divergence as
    V_D above V_F), solved together; Brent's method refines it to SWEEP_TOLERANCE.

    Each flutter solution is marched only to just past V_D (flutter_batch's ``stop_past``):
    where it finds no flutter below, V_F >= V_D is all the scan needs, and the whole range
    is solved only where Brent's method needs the value of V_F - V_D: half the work of
    whole-range solutions, and the same meeting to the bit (docs/theory.md section 9).

    Examples
    --------
    >>> from wingstore import goland_case
    >>> m = meeting(goland_case(), "dynamic")
    >>> round(m.sweep_deg, 1), m.gap < 1e-3
    (-42.7, True)
    """
    return meeting_batch([case], divergence, sweep_range, max_speed)[0]


def meeting_batch(cases: Sequence[Case | dict], divergence: DivergenceKind = "dynamic",
                  sweep_range: tuple[float, float] = (-70.0, 0.0),
                  max_speed: float = 1000.0) -> list[Meeting]:
    """:func:`meeting` of many cases, their searches side by side: every round of flutter
    solutions they ask for (each case's scan, then each step of its Brent search) is one
    :func:`~wingstore.flutter_solver.flutter_batch`.  The same answers, point by point
    (flutter_batch's answers are those of the cases alone, to the bit).

    Each search runs scipy's ``brentq`` in a thread of its own, only so that it can wait
    for the others' requests (:class:`_Lockstep`); the solving is done one batch at a time.
    At most SIDE_BY_SIDE searches run together (the memory of a round).
    """
    cases = [load_case(c) for c in cases]
    lo, hi = sweep_range
    if not (-90.0 < lo < hi < 90.0):
        raise CaseError(f"sweep_range = {list(sweep_range)!r}: must be [lo, hi] with "
                        "-90 < lo < hi < 90 (deg)")
    if len(cases) > SIDE_BY_SIDE:
        return [m for k in range(0, len(cases), SIDE_BY_SIDE) for m in meeting_batch(
            cases[k : k + SIDE_BY_SIDE], divergence, sweep_range, max_speed)]
    if len(cases) == 1:
        return [_search(cases[0], divergence, lo, hi, max_speed,
                        lambda at, stop_past: flutter_batch(at, max_speed, stop_past))]
    lockstep = _Lockstep(len(cases), max_speed)

    def search(case: Case) -> Meeting:
        try:
            return _search(case, divergence, lo, hi, max_speed, lockstep)
        finally:
            lockstep.leave()

    with ThreadPoolExecutor(max_workers=len(cases)) as pool:
        searches = [pool.submit(search, case) for case in cases]
        try:
            return [s.result() for s in searches]
        except BaseException:  # Ctrl-C (KeyboardInterrupt) reaches this thread only
            lockstep.stop()  # the searches end at their next request, not at their end
            raise


class _Lockstep:
    """Flutter solutions for searches running side by side: a search's request waits
    until every search still running has made one (or ended), and then one flutter_batch
    serves them all.  A batch that raises raises in every search that asked; after
    :meth:`stop`, every request raises."""

    def __init__(self, searches: int, max_speed: float):
        self.running = searches
        self.max_speed = max_speed
        # (cases, their stop_past, the box for the answer)
        self.waiting: list[tuple[list[Case], DivergenceKind | None, list]] = []
        self.ready = threading.Condition()
        self.stopped = False

    def __call__(self, cases: list[Case], stop_past: DivergenceKind | None) -> list[Flutter]:
        box: list = []
        with self.ready:
            self.waiting.append((cases, stop_past, box))
            self._serve_if_all_asked()
            self.ready.wait_for(lambda: bool(box) or self.stopped)
        if not box:
            raise _Stopped
        if isinstance(box[0], BaseException):
            raise box[0]
        return box[0]

    def stop(self) -> None:
        with self.ready:
            self.stopped = True
            self.ready.notify_all()

    def leave(self) -> None:
        with self.ready:
            self.running -= 1
            self._serve_if_all_asked()

    def _serve_if_all_asked(self) -> None:
        if not self.waiting or len(self.waiting) < self.running or self.stopped:
            return
        every = [c for cases, _, _ in self.waiting for c in cases]
        kinds = [kind for cases, kind, _ in self.waiting for _ in cases]
        try:
            solved: list | BaseException = flutter_batch(every, self.max_speed, kinds)
        except Exception as exc:  # every search that asked gets it
            solved = exc
        start = 0
        for cases, _, box in self.waiting:
            box.append(solved if isinstance(solved, BaseException)
                       else solved[start : start + len(cases)])
            start += len(cases)
        self.waiting = []
        self.ready.notify_all()


class _Stopped(Exception):
    """A search's request after the searches were stopped (meeting_batch interrupted)."""


def _search(case: Case, divergence: DivergenceKind, lo: float, hi: float, max_speed: float,
            solve_all: Solve) -> Meeting:
    """One case's meeting (:func:`meeting`), its flutter solutions from ``solve_all``."""
    # sweep -> (V_F - V_D or None, the solution, V_D)
    solved: dict[float, tuple[float | None, Flutter, float | None]] = {}

    def solve(sweeps: list[float], stop_past: DivergenceKind | None) -> None:
        """V_F - V_D at each sweep, m/s (signed infinities where one is missing), or None
        where the march ended past V_D with no flutter below: then only V_F >= V_D is known
        (no later onset can lie below the speed it reached)."""
        cases = [case.replace("wing.sweep", float(s)) for s in sweeps]
        for sweep, solution in zip(sweeps, solve_all(cases, stop_past), strict=True):
            v_d = _divergence_speed(solution, divergence)
            v_f = solution.flutter_speed_m_s
            if v_f is None and solution.max_speed_m_s < max_speed:
                solved[sweep] = (None, solution, v_d)
                continue
            value = (math.inf if v_f is None else v_f) - (math.inf if v_d is None else v_d)
            solved[sweep] = (0.0 if math.isnan(value) else value, solution, v_d)

    def at_or_above(sweep: float) -> bool:
        """V_F >= V_D at a solved sweep."""
        value = solved[sweep][0]
        return value is None or value >= 0.0

    def excess(sweep: float) -> float:
        if sweep not in solved:
            solve([sweep], divergence)
        if solved[sweep][0] is None:
            solve([sweep], None)
        return solved[sweep][0]

    grid = np.unique(np.append(np.arange(hi, lo, -SCAN_STEP), lo))[::-1]  # hi -> lo
    solve([float(s) for s in grid], divergence)  # the scan's points together (flutter_batch)
    for upper, lower in itertools.pairwise(grid):
        if not at_or_above(upper) and at_or_above(lower):
            break
    else:
        return Meeting(None, None, None, None)
    sweep = float(scipy.optimize.brentq(lambda s: float(np.clip(excess(s), -1e6, 1e6)),
                                        float(lower), float(upper), xtol=SWEEP_TOLERANCE))
    value = excess(sweep)
    _, solution, v_d = solved[sweep]
    if v_d is None or solution.flutter_speed_m_s is None:
        return Meeting(sweep, v_d, math.inf, solution)
    return Meeting(sweep, float(v_d), abs(value) / v_d, solution)

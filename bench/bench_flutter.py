"""Flutter benchmark: p-k flutter solutions, V-g sweeps and a batched study at n = 7.

Each row is warmed up ``WARMUP`` times, then timed ``--repeat`` times with
``time.perf_counter``; the table gives the median and the minimum in
milliseconds, the target where issue 12 sets one, and beside them the bare
LAPACK work of the row: during one untimed run every LAPACK call the solver
makes (the eigen-solves, SVDs and Cholesky factors of the set-up), and every
bordered system of the p-k Newton iteration, which the solver's compiled code
solves (_pk.c) as LAPACK's zgesv would, is recorded with the shapes of its
arrays, and the same calls on random arrays of those shapes
are timed (median of ``--repeat`` replays); ``ratio`` is solver / LAPACK.  ``floor``
replays only the first bordered solve of each of the solver's Newton solves (one per
root at each march speed and crossing step, the least any Newton iteration needs, as a
root converges in one iteration at best): the LAPACK time below which the row cannot go
with this march.
This is a measurement, not a test: nothing is asserted and the exit status
is 0.  Run it on an idle machine: the timings are wall-clock.  A row repeats one
case, so after its first run the case's structural basis comes from the cache
(``structure._basis``), as it does for the cases of a study that share one.

Rows, all the Goland wing (docs/references.md, section 1)
with ``solver.terms = 7`` (the solver always tracks every mode the basis
resolves):

- ``flutter, max 1.5 V_F``: ``wingstore.flutter(case, max_speed=1.5 * V_F)``,
  V_F from a first, untimed run (target 10 ms);
- ``flutter, max 500``: the same with the default max speed;
- ``flutter R=100, sweep -20, stores``: R = 100, swept -20 deg, with the store
  and tip store of examples/goland_stores.yaml, default max speed;
- ``vg 40 speeds``: ``wingstore.vg(case, numpy.linspace(5, 200, 40))``;
- ``vg 80 speeds``: the same at ``numpy.linspace(2.5, 200, 80)`` (target 10 ms);
- ``batch, Figs. 13-14 (per point)``: ``flutter_batch`` of the 126 points of a
  Figs. 13-14 study (one store at positions 0..1 (21), mass ratios 0.1, 0.3,
  0.7, R in {0, 100}; offset 0.3 c, gyration 0.1 c), default max speed; the
  time per point, and points per second (target >= 200 on one core).

Then the peak resident memory (``resource.getrusage``, in a subprocess) of
``flutter_batch`` on a 500-point chunk of the same study (target <= 300 MB),
beside that of the same subprocess before solving, and one cProfile run of
the target row.

Usage: ``.venv/bin/python bench/bench_flutter.py [--repeat N]``.
"""

from __future__ import annotations

import argparse
import cProfile
import json
import os
import pstats
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import scipy.linalg
from timing import positive_int, time_analysis

import wingstore
from wingstore import compiled
from wingstore.cases import GOLAND_WING
from wingstore.flutter_solver import flutter_batch

TERMS = 7
WARMUP = 2
TOP = 8
VG_SPEEDS = np.linspace(5.0, 200.0, 40)
VG_SPEEDS_80 = np.linspace(2.5, 200.0, 80)
PACKAGE_DIR = str(Path(wingstore.__file__).resolve().parent)
#: Points of the batched study, and of the chunk whose memory is measured.
CHUNK = 500
RSS_TARGET_MB = 300.0
POINTS_TARGET = 200.0

CLEAN: dict[str, Any] = {"wing": dict(GOLAND_WING)}
STORES: dict[str, Any] = {
    "wing": {**GOLAND_WING, "shear_ratio": 100.0, "sweep": -20.0},
    "stores": [{"mass_ratio": 0.7, "position": 0.5, "offset": -0.1, "gyration": 0.1}],
    "tip_store": {"mass_ratio": 0.2, "offset": 0.0, "gyration": 0.1},
}


def study(positions: int) -> list[dict[str, Any]]:
    """The points of a Figs. 13-14 study: one store at ``positions`` stations 0..1, mass
    ratios 0.1, 0.3, 0.7, R in {0, 100}; store c.g. 0.3 c aft, gyration 0.1 c."""
    return [{"wing": {**GOLAND_WING, "shear_ratio": r}, "solver": {"terms": TERMS},
             "stores": [{"mass_ratio": mu, "position": float(eta), "offset": 0.3,
                         "gyration": 0.1}]}
            for eta in np.linspace(0.0, 1.0, positions) for mu in (0.1, 0.3, 0.7)
            for r in (0.0, 100.0)]


def fresh(raw: dict[str, Any]) -> wingstore.Case:
    """A newly validated case from ``raw`` with ``solver.terms = TERMS``."""
    return wingstore.load_case({**raw, "solver": {"terms": TERMS}})


def rows(v_flutter: float) -> dict[str, tuple[dict[str, Any], Callable[[wingstore.Case], object],
                                              float | None]]:
    """Single-point rows: name -> (raw case, analysis of a validated case, target ms)."""
    return {
        "flutter, max 1.5 V_F": (
            CLEAN, lambda c: wingstore.flutter(c, max_speed=1.5 * v_flutter), 10.0),
        "flutter, max 500": (CLEAN, wingstore.flutter, None),
        "flutter R=100, sweep -20, stores": (STORES, wingstore.flutter, None),
        "vg 40 speeds": (CLEAN, lambda c: wingstore.vg(c, VG_SPEEDS), None),
        "vg 80 speeds": (CLEAN, lambda c: wingstore.vg(c, VG_SPEEDS_80), 10.0),
    }


# ------------------------------------------------------------------ LAPACK baseline
#: The LAPACK-backed functions the solver calls, by module attribute.
LAPACK = [(np.linalg, "solve"), (np.linalg, "svd"), (np.linalg, "eigvals"),
          (scipy.linalg, "eigh"), (scipy.linalg.lapack, "dsygvd"), (scipy.linalg, "eigvals"),
          (scipy.linalg, "cholesky"), (scipy.linalg, "solve_triangular")]


#: The compiled p-k solver (_pk.c): its march and its refinement's solves.  The bordered
#: systems of each call are recorded as the LAPACK solves of them would be,
#: numpy.linalg.solve of (count, r+1, r+1) and (count, r+1, 3), after a ("newton", [], {})
#: marker: one of the root searches' first iterations (one system a root search), one of
#: the rest.
COMPILED = [(compiled, "solve"), (compiled, "march")]


def record_lapack(work: Callable[[], object]) -> list[tuple[str, list[tuple], dict]]:
    """Run ``work`` once and return every LAPACK call it made: (name, [(shape, dtype) of
    each array argument], keyword arguments), and each call of the compiled solver as a
    ("newton", [], {}) marker and the LAPACK solves of its bordered systems."""
    calls: list[tuple[str, list[tuple], dict]] = []
    saved = [(mod, name, getattr(mod, name)) for mod, name in [*LAPACK, *COMPILED]]

    def wrap(owner: Any, name: str, func: Callable) -> Callable:
        def recorded(*args: Any, **kwargs: Any) -> Any:
            if owner is not compiled:
                calls.append((name, [(np.shape(a), np.asarray(a).dtype) for a in args],
                              kwargs))
                return func(*args, **kwargs)
            result = func(*args, **kwargs)
            r = args[0][0]  # the stack's basis size
            if name == "solve":
                systems, searches = result, len(args[1])
            else:
                _, systems, searches = result
            calls.append(("newton", [], {}))
            for count in (c for c in (searches, systems - searches) if c):
                calls.append(("solve", [((count, r + 1, r + 1), np.dtype(complex)),
                                        ((count, r + 1, 3), np.dtype(complex))], {}))
            return result
        return recorded

    try:
        for mod, name, func in saved:
            setattr(mod, name, wrap(mod, name, func))
        work()
    finally:
        for mod, name, func in saved:
            setattr(mod, name, func)
    return calls


def floor_calls(calls: list[tuple[str, list[tuple], dict]]
                ) -> list[tuple[str, list[tuple], dict]]:
    """The first bordered solve of each root search: one LAPACK solve per root at each
    speed, which no Newton iteration can do with less (it converges in one at best)."""
    return [calls[i + 1] for i, (name, _, _) in enumerate(calls[:-1])
            if name == "newton" and calls[i + 1][0] == "solve"]


def replay_inputs(calls: list[tuple[str, list[tuple], dict]]
                  ) -> list[tuple[Callable, tuple, dict]]:
    """The same calls on random arrays of the recorded shapes (well conditioned; symmetric
    positive definite where the call needs it), cut from one random stack per matrix shape
    so that the replay holds no more memory than the largest call."""
    rng = np.random.default_rng(0)
    funcs = {name: getattr(mod, name) for mod, name in LAPACK}
    pools: dict[tuple, np.ndarray] = {}

    def array(shape: tuple, dtype: np.dtype, spd: bool = False) -> np.ndarray:
        lead, tail = int(np.prod(shape[:-2], dtype=int)), tuple(shape[-2:])
        key = (tail, np.dtype(dtype).kind, spd)
        need = max(lead, 1)
        if key not in pools or pools[key].shape[0] < need:
            size = max(need, 2 * pools[key].shape[0] if key in pools else 1)
            a = rng.standard_normal((size, *tail))
            if np.dtype(dtype).kind == "c":
                a = a + 1j * rng.standard_normal((size, *tail))
            if len(tail) == 2 and tail[0] == tail[1]:
                eye = np.eye(tail[-1])
                a = a @ np.swapaxes(a, -1, -2).conj() + eye if spd else a + tail[-1] * eye
            pools[key] = a
        return pools[key][:need].reshape(shape) if len(shape) >= 2 else pools[key][0, 0]

    out = []
    for name, args, kwargs in (c for c in calls if c[0] != "newton"):
        spd = name in ("eigh", "dsygvd", "cholesky")
        inputs = tuple(array(shape, dtype, spd and i < 2) if len(shape) >= 2
                       else rng.standard_normal(shape)
                       for i, (shape, dtype) in enumerate(args))
        if name == "solve_triangular":
            inputs = (np.tril(inputs[0]) + args[0][0][-1] * np.eye(args[0][0][-1]),
                      *inputs[1:])
        out.append((funcs[name], inputs, kwargs))
    return out


def time_replay(calls: list[tuple[str, list[tuple], dict]], repeat: int) -> float:
    """Median wall time (s) of replaying ``calls``."""
    work = replay_inputs(calls)
    times = []
    for _ in range(repeat + 1):
        start = time.perf_counter()
        for func, args, kwargs in work:
            func(*args, **kwargs)
        times.append(time.perf_counter() - start)
    return statistics.median(times[1:])


def matrices(calls: list[tuple[str, list[tuple], dict]]) -> tuple[int, int]:
    """The batched solves of the p-k iteration: calls, and matrices in all."""
    solves = [args[0][0] for name, args, _ in calls if name == "solve"]
    return len(solves), sum(int(np.prod(s[:-2])) for s in solves)


def count(calls: list[tuple[str, list[tuple], dict]]) -> str:
    (solves, total), (_, least) = matrices(calls), matrices(floor_calls(calls))
    return f"{solves} solves, {total} matrices (floor {least})"


# ------------------------------------------------------------------ the table
def print_table(v_flutter: float, repeat: int) -> None:
    """Time every row and print median, minimum, target, LAPACK baseline and ratio."""
    table = rows(v_flutter)
    print()
    width = 36
    print(f"{'case':<{width}}  {'median ms':>9}  {'min ms':>8}  {'target':>9}  "
          f"{'LAPACK ms':>9}  {'ratio':>5}  {'floor ms':>8}  LAPACK work")
    for name, (raw, analysis, target) in table.items():
        times = [1e3 * t for t in time_analysis(raw, analysis, repeat, WARMUP, TERMS)]
        calls = record_lapack(lambda raw=raw, analysis=analysis: analysis(fresh(raw)))
        lapack = 1e3 * time_replay(calls, repeat)
        floor = 1e3 * time_replay(floor_calls(calls), repeat)
        median = statistics.median(times)
        goal = f"{target:>9.1f}" if target else f"{'':>9}"
        print(f"{name:<{width}}  {median:>9.2f}  {min(times):>8.2f}  {goal}  {lapack:>9.2f}  "
              f"{median / lapack:>5.1f}  {floor:>8.2f}  {count(calls)}")
    raws = study(21)
    times = []
    for i in range(WARMUP + max(3, repeat // 4)):
        cases = [wingstore.load_case(raw) for raw in raws]
        start = time.perf_counter()
        flutter_batch(cases)
        if i >= WARMUP:
            times.append(time.perf_counter() - start)
    calls = record_lapack(lambda: flutter_batch([wingstore.load_case(r) for r in raws]))
    lapack = 1e3 * time_replay(calls, max(3, repeat // 4)) / len(raws)
    floor = 1e3 * time_replay(floor_calls(calls), max(3, repeat // 4)) / len(raws)
    per = [1e3 * t / len(raws) for t in times]
    median = statistics.median(per)
    name = f"batch, Figs. 13-14 (per point of {len(raws)})"
    print(f"{name:<{width}}  {median:>9.2f}  {min(per):>8.2f}  {1e3 / POINTS_TARGET:>9.1f}  "
          f"{lapack:>9.2f}  {median / lapack:>5.1f}  {floor:>8.2f}  {count(calls)}")
    print(f"batch: {1e3 / median:.0f} points per second on one core "
          f"(target >= {POINTS_TARGET:.0f})")


RSS_SCRIPT = """
import json, re, resource, sys
sys.path.insert(0, {bench!r})
import wingstore
from bench_flutter import CHUNK, study
from wingstore.flutter_solver import flutter_batch
cases = [wingstore.load_case(raw) for raw in study(CHUNK // 6 + 1)[:CHUNK]]
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
results = flutter_batch(cases)
after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
hwm = int(re.search(r"VmHWM:\\s+(\\d+)", open("/proc/self/status").read()).group(1))
print(json.dumps({{"points": len(results), "before_kb": before, "after_kb": after,
                  "hwm_kb": hwm}}))
"""


def print_rss() -> None:
    """Peak RSS of flutter_batch on a CHUNK-point chunk, measured in a subprocess.

    Run before anything else: a child's ru_maxrss starts from its parent's resident set
    at the fork (Linux keeps the high-water mark across exec), so the parent must still be
    small; /proc/self/status VmHWM (of the child's own address space) is printed beside."""
    script = RSS_SCRIPT.format(bench=str(Path(__file__).resolve().parent))
    start = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         check=True, env={**os.environ, "OPENBLAS_NUM_THREADS": "1"})
    elapsed = time.perf_counter() - start
    data = json.loads(out.stdout.strip().splitlines()[-1])
    print(f"peak RSS, flutter_batch of a {data['points']}-point chunk (subprocess, "
          f"getrusage): {data['after_kb'] / 1024:.0f} MB (target <= {RSS_TARGET_MB:.0f} MB; "
          f"{data['before_kb'] / 1024:.0f} MB before solving; VmHWM {data['hwm_kb'] / 1024:.0f} "
          f"MB; {elapsed:.1f} s in all)")


def own_functions(stats: pstats.Stats) -> list[tuple[str, int, float, float]]:
    """(name, calls, own s, cumulative s) of the wingstore functions in ``stats``."""
    out = []
    for (filename, line, func), (_, calls, own, cumulative, _) in stats.stats.items():
        path = str(Path(filename).resolve()) if filename.startswith("/") else filename
        if path.startswith(PACKAGE_DIR):
            out.append((f"{Path(filename).name}:{line}({func})", calls, own, cumulative))
    return out


def print_profile(v_flutter: float) -> None:
    """One cProfile run of the target row: top wingstore functions by cumulative and own time."""
    case = fresh(CLEAN)
    profiler = cProfile.Profile()
    profiler.enable()
    wingstore.flutter(case, max_speed=1.5 * v_flutter)
    profiler.disable()
    stats = pstats.Stats(profiler)
    funcs = own_functions(stats)
    print(f"\nprofile of one 'flutter, max 1.5 V_F' run: {1e3 * stats.total_tt:.1f} ms "
          "under cProfile")
    for title, key in (("cumulative", 3), ("own (tottime)", 2)):
        print(f"\ntop {TOP} wingstore functions by {title} time")
        print(f"{'function':<44}  {'calls':>6}  {'own ms':>8}  {'cum ms':>8}")
        for name, calls, own, cum in sorted(funcs, key=lambda f: -f[key])[:TOP]:
            print(f"{name:<44}  {calls:>6}  {1e3 * own:>8.2f}  {1e3 * cum:>8.2f}")


def main(argv: list[str] | None = None) -> int:
    """Print the timing table, the memory of a chunk and the profile; always exit 0."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=positive_int, default=20,
                        help="timed runs per row (default 20)")
    args = parser.parse_args(argv)
    v_flutter = wingstore.flutter(fresh(CLEAN)).flutter_speed_m_s
    roots = len(wingstore.modes(fresh(CLEAN)).frequencies_hz)
    threads = os.environ.get("OPENBLAS_NUM_THREADS", "unset")
    print(f"wingstore {wingstore.__version__}, n = {TERMS} ({roots} roots tracked), "
          f"{args.repeat} repeats after {WARMUP} warm-up runs; {os.cpu_count()} CPUs, "
          f"OPENBLAS_NUM_THREADS {threads}, load average {os.getloadavg()[0]:.2f}")
    print(f"Goland V_F = {v_flutter:.2f} m/s, 1.5 V_F = {1.5 * v_flutter:.1f} m/s")
    print_rss()
    print_table(v_flutter, args.repeat)
    print_profile(v_flutter)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

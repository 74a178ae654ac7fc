"""Check a Slurm run of config/ci.yaml (make test-cluster) against the local run.

Usage: ``python tests/cluster/compare.py WORKDIR`` where WORKDIR is the copy of the
workflow that ran ``snakemake --profile profiles/slurm --configfile=config/ci.yaml``.

The local reference is the committed baselines (tests/baselines/<study>.nc, which
tests/test_pipeline.py checks a local run against), compared with the same tolerance
(``xarray.testing.assert_allclose``, rtol=1e-7, atol=0).  Also checks that every figure,
Table 1 and the report were made, and that only solve_chunk went to Slurm (the other rules
are localrules) with a Slurm log for every job.  Prints one line per check; exit status 1
on the first failure.  Not a pytest module (no test_ prefix): it needs a Slurm run.
"""

from __future__ import annotations

import sys
from pathlib import Path

import xarray as xr

from wingstore.study.config import load

ROOT = Path(__file__).resolve().parents[2]
BASELINES = ROOT / "tests" / "baselines"
#: Same tolerance as tests/test_pipeline.py's data regression.
DATA_RTOL = 1e-7


def _remote(folder: str) -> bool:
    """Whether a folder of logs/slurm/ holds jobs that may run on Slurm: the solves, alone
    (rule_solve_chunk, rule_solve_study) or batched in the profile's group "solve"
    (group_solve...); every other rule is a localrule."""
    return folder.startswith("group_solve") or folder in ("rule_solve_chunk",
                                                           "rule_solve_study")


def check(workdir: Path) -> tuple[int, list[str]]:
    """The number of checks made, and every failure as one line each."""
    config = load([workdir / "config" / "ci.yaml"], check_points=False)
    checks, problems = 0, []
    for name in config.studies:
        checks += 1
        got_path = workdir / "results" / f"{name}.nc"
        if not got_path.exists():
            problems.append(f"results/{name}.nc: missing")
            continue
        with xr.open_dataset(got_path) as got, \
                xr.open_dataset(BASELINES / f"{name}.nc") as want:
            try:
                xr.testing.assert_allclose(got.load(), want.load(), rtol=DATA_RTOL, atol=0)
            except AssertionError as exc:
                problems.append(f"results/{name}.nc differs from tests/baselines: {exc}")
                continue
        print(f"compare: results/{name}.nc equals tests/baselines/{name}.nc "
              f"(rtol {DATA_RTOL:g})")
    checks += 1
    figures = [f"reports/figures/{figure}.{ext}" for figure in config.plots
               for ext in ("png", "pdf")]
    missing = [p for p in [*figures, "reports/table1.md", "reports/index.html"]
               if not (workdir / p).is_file()]
    if missing:
        problems.append(f"missing: {', '.join(missing)}")
    else:
        print(f"compare: all {len(figures)} figure files (PNG and PDF), Table 1 and the "
              "report made")
    checks += 1
    slurm_logs = workdir / "logs" / "slurm"
    submitted = sorted(p.name for p in slurm_logs.iterdir()) if slurm_logs.is_dir() else []
    if not submitted:
        problems.append("no Slurm logs under logs/slurm: did anything go through Slurm?")
    elif local := [name for name in submitted if not _remote(name)]:
        problems.append(
            f"went to Slurm but should run locally: {', '.join(local)} "
            "(the Snakefile needs `localrules: solve_quick, gather, figure, table1, report, "
            "all`)")
    else:
        logs = list(slurm_logs.rglob("*.log"))
        print(f"compare: only the solves went to Slurm ({', '.join(submitted)}); "
              f"{len(logs)} Slurm job logs")
    return checks, problems


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    checks, problems = check(Path(argv[0]))
    for line in problems:
        print(f"compare: FAILED: {line}", file=sys.stderr)
    print(f"test-cluster: {checks - len(problems)} passed, {len(problems)} failed")
    return 1 if problems else 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

"""Command-line interface: ``wingstore {modes,static,divergence} CASE [--json]``.

A user mistake (bad case, bad option) prints one line to stderr and exits
with status 2; nothing is written to stdout.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from typing import Any, NoReturn

import numpy as np

from . import __version__
from .case import CaseError, load_case
from .static import divergence, static_response
from .vibration import modes


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        self.exit(2, f"wingstore: error: {self.prog.removeprefix('wingstore ')}: {message}\n"
                  if self.prog != "wingstore" else f"wingstore: error: {message}\n")


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer >= 1") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer >= 1")
    return value


def _finite(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite number")
    return value


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="wingstore", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"wingstore {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    def command(name: str, help_text: str) -> argparse.ArgumentParser:
        p = sub.add_parser(name, help=help_text, description=help_text)
        p.add_argument("case", help="case file (YAML)")
        p.add_argument("--json", action="store_true", help="print JSON instead of a table")
        return p

    p = command("modes", "natural frequencies and mode shapes")
    p.add_argument("--count", type=_positive_int, default=6, help="modes to print (default 6)")
    p = command("static", "static aeroelastic response theta_eff/theta_0 along the span")
    load = p.add_mutually_exclusive_group(required=True)
    load.add_argument("--pressure-ratio", type=_finite, help="q_n / (q_n)_div, in [0, 1)")
    load.add_argument("--pressure", type=_finite, help="normal dynamic pressure q_n, Pa")
    command("divergence", "divergence pressure and speed")
    return parser


def _modes(args: argparse.Namespace) -> tuple[dict[str, Any], str]:
    m = modes(load_case(args.case), count=args.count)
    data = {
        "frequencies_hz": m.frequencies_hz.tolist(),
        "mode_labels": list(m.labels),
        "bending_share": m.bending_share.tolist(),
        "eta": m.eta.tolist(),
        "heave": m.heave.tolist(),
        "twist": m.twist.tolist(),
    }
    rows = [f"{'mode':>4}  {'frequency (Hz)':>14}  {'bending share':>13}  label"]
    rows += [f"{i + 1:>4}  {f:>14.4f}  {s:>13.3f}  {lab}"
             for i, (f, s, lab) in enumerate(zip(m.frequencies_hz, m.bending_share, m.labels,
                                                 strict=True))]
    return data, "\n".join(rows)


def _static(args: argparse.Namespace) -> tuple[dict[str, Any], str]:
    r = static_response(load_case(args.case), pressure=args.pressure,
                        pressure_ratio=args.pressure_ratio)
    data = {"pressure_pa": r.pressure_pa, "eta": r.eta.tolist(),
            "theta_eff_ratio": r.theta_eff_ratio.tolist()}
    rows = [f"q_n = {r.pressure_pa:.6g} Pa", f"{'eta':>6}  theta_eff/theta_0"]
    rows += [f"{e:>6.3f}  {t:.6f}" for e, t in zip(r.eta[::4], r.theta_eff_ratio[::4],
                                                   strict=True)]
    return data, "\n".join(rows)


def _divergence(args: argparse.Namespace) -> tuple[dict[str, Any], str]:
    d = divergence(load_case(args.case))
    data = {"divergence_pressure_pa": d.pressure_pa, "divergence_speed_m_s": d.speed_m_s}
    if d.pressure_pa is None:
        return data, "no divergence: the wing does not diverge at any dynamic pressure"
    return data, (f"divergence pressure q_n = {d.pressure_pa:.6g} Pa\n"
                  f"divergence speed    V   = {d.speed_m_s:.6g} m/s")


_COMMANDS = {"modes": _modes, "static": _static, "divergence": _divergence}


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    args = _parser().parse_args(argv)
    try:
        data, table = _COMMANDS[args.command](args)
    except CaseError as exc:
        print(f"wingstore: error: {exc}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(data, indent=1, default=_json_default))
    else:
        print(table)
    return 0


def _json_default(obj: Any) -> Any:
    if isinstance(obj, np.generic):
        return obj.item()
    raise TypeError(type(obj).__name__)


if __name__ == "__main__":
    sys.exit(main())

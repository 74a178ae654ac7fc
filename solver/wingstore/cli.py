"""Command-line interface: ``wingstore {modes,static,divergence,flutter,vg} CASE [--json]``.

A user mistake (bad case, bad option) prints one line to stderr and exits
with status 2; nothing is written to stdout and no output file is left behind
(``vg --out/--plot`` are checked before the analysis and written only once all
of them succeed).
"""

from __future__ import annotations

import argparse
import difflib
import json
import math
import os
import sys
import warnings
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, NoReturn

import numpy as np

from . import __version__
from .case import DEFAULT_MAX_SPEED, Case, CaseError, load_case


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        self.exit(2, f"wingstore: error: {self.prog.removeprefix('wingstore ')}: {message}\n"
                  if self.prog != "wingstore" else f"wingstore: error: {message}\n")


def positive_int(text: str) -> int:
    """argparse type: an integer >= 1 (also used by the benchmark scripts)."""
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


#: Most speeds of one ``vg`` command (about 2 ms each: a few seconds; a study for more).
MAX_VG_SPEEDS = 2000

#: File types the V-g plot can be written as (the suffix of --plot).
PLOT_SUFFIXES = (".png", ".pdf", ".svg")


def _output_path(suffixes: tuple[str, ...] = ()) -> Callable[[str], str]:
    """argparse type: a file to write, in an existing folder (checked before any work)."""

    def check(text: str) -> str:
        path = Path(text)
        if suffixes and path.suffix.lower() not in suffixes:
            raise argparse.ArgumentTypeError(
                f"{text!r}: must end in {', '.join(suffixes[:-1])} or {suffixes[-1]}")
        if path.is_dir():
            raise argparse.ArgumentTypeError(f"{text!r} is a directory; give a file name")
        if not path.parent.is_dir():
            raise argparse.ArgumentTypeError(f"{text!r}: no such directory {str(path.parent)!r}")
        return text

    return check


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="wingstore", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"wingstore {__version__}")
    # Not required=True: main() names the commands when none is given.
    sub = parser.add_subparsers(dest="command", parser_class=_Parser)
    parser.set_defaults(commands=sub.choices)

    def command(name: str, help_text: str) -> argparse.ArgumentParser:
        p = sub.add_parser(name, help=help_text, description=help_text)
        p.add_argument("case", help="case file (YAML)")
        p.add_argument("--json", action="store_true", help="print JSON instead of a table")
        return p

    p = command("modes", "natural frequencies and mode shapes")
    p.add_argument("--count", type=positive_int, default=6, help="modes to print (default 6)")
    p = command("static", "static aeroelastic response theta_eff/theta_0 along the span")
    load = p.add_mutually_exclusive_group(required=True)
    load.add_argument("--pressure-ratio", type=_finite, help="q_n / (q_n)_div, in [0, 1)")
    load.add_argument("--pressure", type=_finite, help="normal dynamic pressure q_n, Pa")
    command("divergence", "divergence pressure and speed")
    p = command("flutter", "flutter speed, frequency and mode, every damping crossing")
    p.add_argument("--max-speed", type=_finite, default=DEFAULT_MAX_SPEED,
                   help=f"top of the speed range searched, m/s (default {DEFAULT_MAX_SPEED:g})")
    p = command("vg", "frequency and damping of the roots against speed (V-g data)")
    p.add_argument("--speeds", type=_speed_range, required=True, metavar="START:STOP:N",
                   help="N speeds from START to STOP, m/s")
    p.add_argument("--out", type=_output_path(), help="write the data to this NetCDF file")
    p.add_argument("--plot", type=_output_path(PLOT_SUFFIXES),
                   help="write a V-f / V-g figure to this PNG (or PDF, SVG) file")
    return parser


def _speed_range(text: str) -> np.ndarray:
    parts = text.split(":")
    try:
        start, stop, count = float(parts[0]), float(parts[1]), int(parts[2])
        if len(parts) != 3:
            raise ValueError
    except (ValueError, IndexError):
        raise argparse.ArgumentTypeError(f"{text!r} is not START:STOP:N") from None
    if not (math.isfinite(start) and math.isfinite(stop) and 0 < start < stop <= 1e4
            and 1 <= count <= MAX_VG_SPEEDS):
        raise argparse.ArgumentTypeError(
            f"{text!r}: need 0 < START < STOP <= 10000 (m/s) and 1 <= N <= {MAX_VG_SPEEDS}")
    return np.linspace(start, stop, count)


def _aerodynamics(case: Case) -> tuple[dict[str, Any], list[str]]:
    """The aerodynamic model of a case for the JSON and, for the doublet lattice, the line
    of the table that names the lattice and the Mach number it was solved on."""
    if case.aero.unsteady == "strip":
        return {"unsteady": "strip"}, []
    a = case.aero
    boxes = a.panels_chordwise * a.panels_spanwise
    data = {"unsteady": "dlm", "panels_chordwise": a.panels_chordwise,
            "panels_spanwise": a.panels_spanwise, "mach": case.flow.mach}
    return data, [f"aerodynamics       doublet lattice, {a.panels_chordwise} x "
                  f"{a.panels_spanwise} boxes on the half wing ({2 * boxes} full span), "
                  f"Mach {case.flow.mach:g}"]


def _modes(args: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from .vibration import modes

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
    from .static import static_response

    case = load_case(args.case)
    r = static_response(case, pressure=args.pressure, pressure_ratio=args.pressure_ratio)
    aero, rows = _aerodynamics(case)
    data = {"pressure_pa": r.pressure_pa, "eta": r.eta.tolist(),
            "theta_eff_ratio": r.theta_eff_ratio.tolist(), "aerodynamics": aero}
    rows += [f"q_n = {r.pressure_pa:.6g} Pa", f"{'eta':>6}  theta_eff/theta_0"]
    rows += [f"{e:>6.3f}  {t:.6f}" for e, t in zip(r.eta[::4], r.theta_eff_ratio[::4],
                                                   strict=True)]
    return data, "\n".join(rows)


def _divergence(args: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from .static import divergence

    case = load_case(args.case)
    d = divergence(case)
    aero, rows = _aerodynamics(case)
    data = {"divergence_pressure_pa": d.pressure_pa, "divergence_speed_m_s": d.speed_m_s,
            "aerodynamics": aero}
    if d.pressure_pa is None:
        rows.append("no divergence: the wing does not diverge at any dynamic pressure")
    else:
        rows += [f"divergence pressure q_n = {d.pressure_pa:.6g} Pa",
                 f"divergence speed    V   = {d.speed_m_s:.6g} m/s"]
    return data, "\n".join(rows)


def _flutter(args: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from .flutter_solver import flutter

    case = load_case(args.case)
    f = flutter(case, max_speed=args.max_speed)
    aero, rows = _aerodynamics(case)
    data = {
        "flutter_speed_m_s": f.flutter_speed_m_s,
        "flutter_frequency_hz": f.flutter_frequency_hz,
        "reduced_frequency": f.reduced_frequency,
        "flutter_mode": f.flutter_mode,
        "crossings": [vars(c) for c in f.crossings],
        "divergence_speed_m_s": f.divergence_speed_m_s,
        "static_divergence_speed_m_s": f.static_divergence_speed_m_s,
        "max_speed_m_s": f.max_speed_m_s,
        "converged": f.converged,
        "aerodynamics": aero,
    }
    if f.flutter_speed_m_s is None:
        rows.append(f"no flutter below the maximum speed {f.max_speed_m_s:g} m/s")
    else:
        rows += [f"flutter speed      {f.flutter_speed_m_s:.6g} m/s "
                 f"({3.6 * f.flutter_speed_m_s:.6g} km/h)",
                 f"flutter frequency  {f.flutter_frequency_hz:.6g} Hz",
                 f"reduced frequency  {f.reduced_frequency:.6g}",
                 f"flutter mode       {f.flutter_mode}"]
    if not f.converged:
        rows.append("warning: some roots did not converge or were followed without step "
                    "control; check the V-g data")
    # Two divergence speeds: the unsteady system's zero-frequency root (strip theory: 2 pi
    # lift slope, docs/theory.md) and the static problem (Eq. 18 with the case's static lift
    # slope, wingstore divergence); the doublet lattice's are both the vortex lattice's.
    div, static = f.divergence_speed_m_s, f.static_divergence_speed_m_s
    strip = case.aero.unsteady == "strip"
    rows.append("divergence speed   " + (f"{div:.6g} m/s" if div else
                                         f"none below {f.max_speed_m_s:g} m/s")
                + " (p-k root at zero frequency, "
                + ("lift slope 2 pi)" if strip else "vortex lattice)"))
    rows.append("static divergence  " + (f"{static:.6g} m/s" if static else "none")
                + (" (Eq. 18, the case's lift slope)" if strip
                   else " (the static problem on the vortex lattice)"))
    rows.append(f"{'speed (m/s)':>12}  {'freq (Hz)':>10}  {'k':>8}  {'direction':<9} "
                f"{'kind':<10} mode")
    rows += [f"{c.speed_m_s:>12.4f}  {c.frequency_hz:>10.4f}  {c.reduced_frequency:>8.4f}  "
             f"{c.direction:<9} {c.kind:<10} {c.mode}" for c in f.crossings]
    return data, "\n".join(rows)


def _vg(args: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from .flutter_solver import vg

    # xarray and matplotlib only when needed
    from .report.vg import plot_vg, vg_dataset
    from .study.files import to_netcdf

    case = load_case(args.case)
    result = vg(case, args.speeds)
    outputs = []
    if args.out:
        outputs.append((args.out, lambda tmp: to_netcdf(vg_dataset(result, case), tmp)))
    if args.plot:
        outputs.append((args.plot, lambda tmp: plot_vg(result, tmp)))
    _write_atomic(outputs)
    data = {"speeds_m_s": result.speeds_m_s.tolist(), "mode_labels": list(result.labels),
            "frequency_hz": result.frequency_hz.tolist(), "damping": result.damping.tolist()}
    if outputs:  # the data went to the files: say where, not every row again
        return data, "\n".join(f"wrote {path}" for path, _ in outputs) + (
            f"\n{result.speeds_m_s.size} speeds x {len(result.labels)} roots")
    head = f"{'V (m/s)':>8}" + "".join(f"  {lab[:14]:>14}" for lab in result.labels[:4])
    rows = [head + "   (frequency Hz / damping g)"]
    rows += [f"{v:>8.2f}" + "".join(f"  {f:>6.2f}/{g:>7.4f}" for f, g in
                                     zip(fr[:4], gr[:4], strict=True))
             for v, fr, gr in zip(result.speeds_m_s, result.frequency_hz, result.damping,
                                  strict=True)]
    return data, "\n".join(rows)


def _write_atomic(outputs: list[tuple[str, Callable[[Path], Any]]]) -> None:
    """Write each output through a temporary name in its folder, then rename them all.

    A failure leaves no output file behind: neither a partial one nor, when there are
    several outputs, the ones written before the failure.
    """
    temporary = []
    path = ""
    try:
        for path, write in outputs:
            target = Path(path)
            tmp = target.with_name(f".{target.name}.tmp{target.suffix}")
            temporary.append((tmp, target))
            write(tmp)
        for tmp, target in temporary:
            path = str(target)
            tmp.replace(target)
    except OSError as exc:
        raise CaseError(f"{path}: cannot write ({exc.strerror or exc})") from None
    finally:
        for tmp, _ in temporary:
            tmp.unlink(missing_ok=True)


_COMMANDS = {"modes": _modes, "static": _static, "divergence": _divergence,
             "flutter": _flutter, "vg": _vg}


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status: 0, 2 for a bad case or option (one
    line on stderr), 1 when the solver fails on a valid case (one line, the reason)."""
    parser = _parser()
    args, extra = parser.parse_known_args(argv)
    if args.command is None:
        parser.error(f"no command given; choose from {', '.join(args.commands)}")
    if extra:
        _unrecognized(args.commands[args.command], extra)
    try:
        # Floating-point warnings of a case at the ends of its ranges would be lines of
        # their own; what counts is the answer, and every answer is checked finite.
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            data, table = _COMMANDS[args.command](args)
    except CaseError as exc:
        print(f"wingstore: error: {exc}", file=sys.stderr)
        return 2
    except ImportError as exc:  # the compiled solver not built, or older than its source
        if not str(exc).startswith("wingstore: error:"):
            raise
        print(exc, file=sys.stderr)
        return 1
    # A valid case the solver cannot handle (numbers at the ends of their ranges) is named
    # with the reason, in one line: never a traceback.
    except (ArithmeticError, ValueError, np.linalg.LinAlgError, RuntimeError,
            MemoryError) as exc:
        reason = " ".join(str(exc).split())[:200] or type(exc).__name__
        print(f"wingstore: error: {args.case}: {args.command} failed for this case "
              f"({type(exc).__name__}: {reason})", file=sys.stderr)
        return 1
    text = json.dumps(_json_safe(data), indent=1, default=_json_default, allow_nan=False) \
        if args.json else table
    try:
        print(text)
        sys.stdout.flush()
    except BrokenPipeError:  # `wingstore ... | head`: the reader has what it wanted
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    return 0


def _json_safe(value: Any) -> Any:
    """JSON has no NaN or infinity: they are written as null."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _json_safe(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_json_safe(v) for v in value]
    return value


def _unrecognized(parser: argparse.ArgumentParser, extra: list[str]) -> NoReturn:
    """argparse's "unrecognized arguments", with a did-you-mean and the allowed options."""
    options = [o for a in parser._actions for o in a.option_strings if o.startswith("--")]
    hint = ""
    first = next((e.split("=")[0] for e in extra if e.startswith("-")), None)
    if first is not None:
        close = difflib.get_close_matches(first, options, n=1)
        hint = f" (did you mean {close[0]}?)" if close else ""
    parser.error(f"unrecognized arguments: {' '.join(extra)}{hint}; {parser.prog} takes one "
                 f"case file and the options {', '.join(options)}")


def _json_default(obj: Any) -> Any:
    if isinstance(obj, np.generic):
        return obj.item()
    raise TypeError(type(obj).__name__)


if __name__ == "__main__":
    sys.exit(main())

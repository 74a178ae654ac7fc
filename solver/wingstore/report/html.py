"""The pipeline's report: one self-contained HTML file (figures embedded as data URIs, so
it can be moved or mailed alone), with a table of contents, the paper's claims first, then
every figure with its caption and the claims it bears on, Table 1, and every study's point
status.  Nothing in it points outside the file.

Why not Snakemake's own ``--report``: it needs a second command after the run, packs the
figures into a zip or a page of its own layout, and cannot put the claims table (computed
from the data) at the top; a page written by the pipeline's last rule can.
"""

from __future__ import annotations

import base64
import html
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
import xarray as xr

from .. import __version__
from ..study import STATUS
from .paper_checks import VERDICTS, Claim, check_all

__all__ = ["markdown_to_html", "report_html", "summary_line"]

_STYLE = ("body{font-family:sans-serif;max-width:64em;margin:auto;padding:0 1em;"
          "line-height:1.4}table{border-collapse:collapse;margin:1em 0}"
          "td,th{border:1px solid #999;padding:3px 6px;vertical-align:top;font-size:0.9em}"
          "figure{margin:2em 0}img{max-width:100%}nav li{margin:0.1em 0}"
          ".agrees{background:#e6f2e6}.holds{background:#fff4d6}.not{background:#f8dddd}"
          "figcaption{font-size:0.92em}")
_VERDICT_CLASS = dict(zip(VERDICTS, ("agrees", "holds", "not"), strict=True))


def _rows(head: Sequence[str], rows: Sequence[Sequence[str]],
          classes: Sequence[str] | None = None) -> str:
    body = "".join(
        (f"<tr class='{classes[i]}'>" if classes else "<tr>")
        + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>"
        for i, r in enumerate(rows))
    return ("<table><tr>" + "".join(f"<th>{html.escape(c)}</th>" for c in head) + "</tr>"
            + body + "</table>")


def _markdown_table(lines: list[str]) -> str:
    rows = [[c.strip().replace("**", "") for c in line.strip("|").split("|")]
            for line in lines if not set(line.replace("|", "").strip()) <= {"-"}]
    return _rows(rows[0], rows[1:])


def markdown_to_html(text: str) -> str:
    """The small markdown subset of Table 1: '# ' headings, paragraphs and pipe tables."""
    out, table = [], []
    for line in [*text.splitlines(), ""]:
        if line.startswith("|"):
            table.append(line)
            continue
        if table:
            out.append(_markdown_table(table))
            table = []
        if line.startswith("# "):
            out.append(f"<h2 id='table1'>{html.escape(line[2:])}</h2>")
        elif line.strip():
            out.append(f"<p>{html.escape(line).replace('**', '')}</p>")
    return "\n".join(out)


def _counts(claims: Sequence[Claim]) -> dict[str, int]:
    return {v: sum(c.verdict == v for c in claims) for v in VERDICTS}


#: What the report says of a config (a study of one's own) with none of the claims' studies.
_NO_CLAIMS = "none checked (this config has none of the studies they are checked on)"


def _verdicts(claims: Sequence[Claim]) -> str:
    """"10 agree, 5 hold under a stated choice, 1 does not hold (of 16)"."""
    if not claims:
        return _NO_CLAIMS
    n = _counts(claims)
    return (f"{n[VERDICTS[0]]} {'agrees' if n[VERDICTS[0]] == 1 else 'agree'}, "
            f"{n[VERDICTS[1]]} {'holds' if n[VERDICTS[1]] == 1 else 'hold'} under a stated "
            f"choice, {n[VERDICTS[2]]} {'does' if n[VERDICTS[2]] == 1 else 'do'} not hold "
            f"(of {len(claims)})")


def _dlm_line(claims: Sequence[Claim]) -> str:
    """How many of the flutter claims checked on the doublet lattice hold there ("": none
    was)."""
    checked = [c for c in claims if c.dlm]
    held = sum(c.dlm.startswith("holds") for c in checked)
    return (f"with the doublet lattice: {held} of the {len(checked)} flutter claims checked "
            "hold" if checked else "")


def claims_html(claims: Sequence[Claim]) -> str:
    """The paper's claims against ours: verdicts, numbers and the measured reasons, and
    (where the config has doublet-lattice studies) whether each flutter claim holds with
    lifting-surface aerodynamics too."""
    if not claims:
        return ("<h2 id='claims'>The paper's claims, checked on these results</h2><p>"
                f"{_NO_CLAIMS}.</p>")
    dlm = _dlm_line(claims)
    rows = [(c.item, c.figures, c.paper, c.ours, c.verdict, c.reason, *([c.dlm] * bool(dlm)))
            for c in claims]
    return ("<h2 id='claims'>The paper's claims, checked on these results</h2><p>"
            + _verdicts(claims) + ". Each row is computed from the gathered studies "
            "(wingstore.report.paper_checks): our numbers at the defaults, and where they "
            "differ, the claim tried against the parameters the paper leaves unstated "
            "(the claim_* studies; docs/validation.md section 8)."
            + (" The last column checks the flutter claims again, by the same checks, on "
               "the doublet-lattice studies (docs/theory.md section 7b): "
               + dlm.removeprefix("with the doublet lattice: ") + "." if dlm else "")
            + "</p>"
            + _rows(("item", "figs.", "the paper", "these results (defaults)", "verdict",
                     "why, measured", *(["with the doublet lattice"] * bool(dlm))), rows,
                    [_VERDICT_CLASS[c.verdict] for c in claims]))


def _point_counts(studies: Mapping[str, xr.Dataset]) -> dict[str, dict[str, int]]:
    out = {}
    for name in sorted(studies):
        flags = studies[name]["status"].values.ravel()
        out[name] = {key: int(np.count_nonzero(flags == v)) for key, v in STATUS.items()}
    return out


def status_html(studies: Mapping[str, xr.Dataset]) -> str:
    """How many points of each study ended in each status (failed points are not hidden)."""
    counts = _point_counts(studies)
    rows = [(name, str(sum(c.values())), *(str(c[k]) for k in STATUS))
            for name, c in counts.items()]
    return ("<h2 id='status'>Point status</h2><p>Failed and not-converged points are named, "
            "with the reason, in the solve logs (logs/solve/&lt;study&gt;.log, or "
            "logs/solve/&lt;study&gt;/chunk-NNNN.log for a study of several chunks); the "
            "figures mark them.</p>" + _rows(("study", "points", *STATUS), rows))


def _image(path: Path) -> str:
    data = base64.b64encode(Path(path).read_bytes()).decode("ascii")
    return f"data:image/png;base64,{data}"


def summary_line(claims: Sequence[Claim], studies: Mapping[str, xr.Dataset], page: str) -> str:
    """What ``make figures`` prints at its end: the report, the claims, the odd points."""
    odd = {name: {k: c[k] for k in ("failed", "not_converged") if c[k]}
           for name, c in _point_counts(studies).items()}
    odd = {k: v for k, v in odd.items() if v}
    points = "; ".join(f"{name}: " + ", ".join(f"{n} {k.replace('_', ' ')}"
                                               for k, n in v.items()) for name, v in odd.items())
    dlm = _dlm_line(claims)
    return (f"report: {page}\nclaims of the paper: {_verdicts(claims)}\n"
            + (f"{dlm}\n" if dlm else "") + "points: " + (points or "every point converged"))


def report_html(figures: Mapping[str, Path], plots: Mapping[str, Mapping[str, str]],
                table1: str, studies: Mapping[str, xr.Dataset]) -> tuple[str, str]:
    """The page and the summary (see :func:`summary_line`)."""
    claims = check_all(studies)
    toc = ["<nav><h2>Contents</h2><ol>", "<li><a href='#claims'>The paper's claims</a></li>",
           "<li>Figures<ol>"]
    body = []
    for name in figures:
        spec = plots[name]
        title = spec.get("title", name)
        toc.append(f"<li><a href='#{html.escape(name)}'>{html.escape(title)}</a></li>")
        number = name.removeprefix("fig").lstrip("0") if name.startswith("fig") else name
        shown = [c for c in claims if number in c.figures.replace(" ", "").split(",")
                 or name.removeprefix("claim_") == c.item]
        verdicts = "; ".join(f"claim {c.item}: {c.verdict}" for c in shown)
        body.append(f"<figure id='{html.escape(name)}'><img src='{_image(figures[name])}' "
                    f"alt='{html.escape(title)}'><figcaption><b>{html.escape(title)}.</b> "
                    f"{html.escape(spec['caption'])}"
                    + (f" <i>{html.escape(verdicts)}.</i>" if shown else "")
                    + "</figcaption></figure>")
    toc += ["</ol></li>", *(["<li><a href='#table1'>Table 1</a></li>"] if table1 else []),
            "<li><a href='#status'>Point status</a></li></ol></nav>"]
    parts = ["<!DOCTYPE html>", "<html lang='en'><head><meta charset='utf-8'>",
             "<title>wingstore: figures of Gern &amp; Librescu (1998)</title>",
             f"<style>{_STYLE}</style></head><body>",
             "<h1>Static and dynamic aeroelasticity of wings carrying external stores</h1>",
             f"<p>A reproduction of Gern &amp; Librescu, <i>Static and Dynamic Aeroelasticity "
             f"of Advanced Aircraft Wings Carrying External Stores</i>, AIAA Journal 36(7), "
             f"1998, by wingstore {html.escape(__version__)}. Each caption states the "
             "parameters chosen where the paper is silent (config/config.yaml, CHOICE); the "
             "model is derived in docs/theory.md. Where the results differ from what the "
             "paper says its figures show, the claims table says by how much and why.</p>",
             *toc, claims_html(claims), "<h2 id='figures'>Figures</h2>", *body,
             markdown_to_html(table1), status_html(studies), "</body></html>"]
    return "\n".join(parts) + "\n", summary_line(claims, studies, "reports/index.html")

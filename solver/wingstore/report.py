"""The pipeline's report: one self-contained HTML page with every figure, caption and Table 1."""

from __future__ import annotations

import html
from collections.abc import Mapping, Sequence

import numpy as np
import xarray as xr

from . import __version__
from .paper_checks import Check
from .study import STATUS

__all__ = ["report_html"]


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
            out.append(f"<h2>{html.escape(line[2:])}</h2>")
        elif line.strip():
            out.append(f"<p>{html.escape(line).replace('**', '')}</p>")
    return "\n".join(out)


def _rows(head: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    return ("<table><tr>" + "".join(f"<th>{html.escape(c)}</th>" for c in head) + "</tr>"
            + "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>"
                      for r in rows) + "</table>")


def comparison_html(checks: Sequence[Check]) -> str:
    """The paper's stated behaviours against ours: a table, differences explained."""
    agree = sum(c.agrees for c in checks)
    rows = [(c.item, c.figures, c.paper, c.ours, "yes" if c.agrees else "NO", c.explanation)
            for c in checks]
    return (f"<h2>The paper's stated behaviours, checked on these results</h2><p>{agree} of "
            f"{len(checks)} agree. Items are those of figures.md; each check is computed "
            "from the gathered studies by wingstore.paper_checks, and a difference says why "
            "where we know (docs/validation.md section 8).</p>"
            + _rows(("item", "figs.", "the paper", "these results", "agrees", "why not"),
                    rows))


def status_html(studies: Mapping[str, xr.Dataset]) -> str:
    """How many points of each study ended in each status (failed points are not hidden)."""
    rows = []
    for name in sorted(studies):
        flags = studies[name]["status"].values.ravel()
        rows.append((name, str(flags.size), *(str(int(np.count_nonzero(flags == v)))
                                              for v in STATUS.values())))
    return ("<h2>Point status</h2><p>Failed and not-converged points are named in the solve "
            "logs (logs/solve/).</p>" + _rows(("study", "points", *STATUS), rows))


def report_html(figures: Mapping[str, str], captions: Mapping[str, str], table1: str,
                studies: Mapping[str, xr.Dataset], checks: Sequence[Check]) -> str:
    """HTML with the figures (``{id: relative PNG path}``) in order, their captions and the
    paper's behaviours each shows, Table 1, the paper checks and the point status."""
    parts = ["<!DOCTYPE html>", "<html><head><meta charset='utf-8'>",
             "<title>wingstore: figures of Gern &amp; Librescu</title>",
             "<style>body{font-family:sans-serif;max-width:60em;margin:auto}"
             "table{border-collapse:collapse}td,th{border:1px solid #999;padding:2px 6px;"
             "vertical-align:top}figure{margin:2em 0}</style></head><body>",
             "<h1>Static and dynamic aeroelasticity of wings carrying external stores</h1>",
             f"<p>Reproduction of Gern &amp; Librescu (AIAA J. 36(7), 1998) by wingstore "
             f"{html.escape(__version__)}. Each caption states the parameters chosen where "
             "the paper is silent (config/config.yaml); the model is in docs/theory.md. "
             "Where the results differ from what the paper says its figures show, the "
             "comparison below says so and why.</p>"]
    for figure in sorted(figures):
        number = str(int(figure.removeprefix("fig")))
        shown = [c for c in checks if number in c.figures.replace(" ", "").split(",")]
        verdicts = "; ".join(f"item {c.item}: {'agrees' if c.agrees else 'DIFFERS'}"
                             for c in shown)
        parts.append(f"<figure><img src='{html.escape(figures[figure])}' alt='{figure}' "
                     f"width='640'><figcaption><b>{html.escape(figure)}.</b> "
                     f"{html.escape(captions[figure])}"
                     + (f" <i>The paper's behaviours: {html.escape(verdicts)}.</i>"
                        if shown else "") + "</figcaption></figure>")
    parts += [markdown_to_html(table1), comparison_html(checks), status_html(studies),
              "</body></html>"]
    return "\n".join(parts) + "\n"

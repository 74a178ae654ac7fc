"""The pipeline's report: one self-contained HTML page with every figure, caption and Table 1."""

from __future__ import annotations

import html
from collections.abc import Mapping

from . import __version__

__all__ = ["report_html"]


def _markdown_table(lines: list[str]) -> str:
    rows = [[html.escape(c.strip()).replace("**", "") for c in line.strip("|").split("|")]
            for line in lines if not set(line.replace("|", "").strip()) <= {"-"}]
    head, body = rows[0], rows[1:]
    return ("<table><tr>" + "".join(f"<th>{c}</th>" for c in head) + "</tr>"
            + "".join("<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>" for r in body)
            + "</table>")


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


def report_html(figures: Mapping[str, str], captions: Mapping[str, str], table1: str) -> str:
    """HTML with the figures (``{id: relative PNG path}``) in order, their captions, Table 1."""
    parts = ["<!DOCTYPE html>", "<html><head><meta charset='utf-8'>",
             "<title>wingstore: figures of Gern &amp; Librescu</title>",
             "<style>body{font-family:sans-serif;max-width:60em;margin:auto}"
             "table{border-collapse:collapse}td,th{border:1px solid #999;padding:2px 6px}"
             "figure{margin:2em 0}</style></head><body>",
             "<h1>Static and dynamic aeroelasticity of wings carrying external stores</h1>",
             f"<p>Reproduction of Gern &amp; Librescu (AIAA J. 36(7), 1998) by wingstore "
             f"{html.escape(__version__)}. Each caption states the parameters chosen where "
             "the paper is silent (config/config.yaml); the model is in docs/theory.md.</p>"]
    for figure in sorted(figures):
        parts.append(f"<figure><img src='{html.escape(figures[figure])}' alt='{figure}' "
                     f"width='640'><figcaption><b>{html.escape(figure)}.</b> "
                     f"{html.escape(captions[figure])}</figcaption></figure>")
    parts += [markdown_to_html(table1), "</body></html>"]
    return "\n".join(parts) + "\n"

"""The report document: collected once, rendered to HTML and Markdown (tables, figures)."""

from __future__ import annotations

import base64
import html
import math
from pathlib import Path
from typing import Any

import pandas as pd

__all__ = ["CSS", "Doc", "fmt", "pm", "group_label"]

CSS = """body{font-family:sans-serif;margin:2em;max-width:1300px}
table{border-collapse:collapse;margin:0.5em 0 1.2em}td,th{border:1px solid #bbb;
padding:2px 6px;font-size:13px;text-align:right}th{background:#eee}
td:first-child,th:first-child{text-align:left}img{max-width:100%}
.fail{color:#b00}.pick{margin:0.5em 0}.pick select{margin-right:1em}"""


def fmt(v: Any) -> str:
    """A table cell: yes/no, – for NaN, 4 significant digits."""
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        if math.isnan(v):
            return "–"
        return f"{v:.4g}"
    return str(v)


def pm(mean: float, half: float) -> str:
    """``mean ± half`` (3 decimals), – for no mean."""
    if mean is None or (isinstance(mean, float) and math.isnan(mean)):
        return "–"
    return f"{mean:.3f}" if math.isnan(half) else f"{mean:.3f} ± {half:.3f}"


class Doc:
    """Collects the report once, rendered to both HTML and Markdown."""

    def __init__(self) -> None:
        self.html: list[str] = []
        self.md: list[str] = []

    def heading(self, level: int, text: str, anchor: str | None = None) -> None:
        ident = f' id="{html.escape(anchor)}"' if anchor else ""
        self.html.append(f"<h{level}{ident}>{html.escape(text)}</h{level}>")
        self.md.append(f"\n{'#' * level} {text}\n")

    def para(self, text: str) -> None:
        self.html.append(f"<p>{html.escape(text)}</p>")
        self.md.append(f"{text}\n")

    def table(self, df: pd.DataFrame, ident: str, caption: str = "") -> None:
        cols = [str(c) for c in df.columns]
        rows = [[fmt(v) for v in r] for r in df.itertuples(index=False, name=None)]
        cap = f"<caption>{html.escape(caption)}</caption>" if caption else ""
        head = "".join(f"<th>{html.escape(c)}</th>" for c in cols)
        body = "".join("<tr>" + "".join(f"<td>{html.escape(v)}</td>" for v in r) + "</tr>"
                       for r in rows)
        self.html.append(f'<table id="{html.escape(ident)}" class="stats">{cap}'
                         f"<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>")
        if caption:
            self.md.append(f"*{caption}*\n")
        esc = [[c.replace("|", "\\|") for c in r] for r in [cols, *rows]]
        self.md.append("| " + " | ".join(esc[0]) + " |")
        self.md.append("|" + "---|" * len(cols))
        self.md.extend("| " + " | ".join(r) + " |" for r in esc[1:])
        self.md.append("")

    def raw(self, fragment: str, md_note: str = "") -> None:
        """HTML only (e.g. the interactive figures); ``md_note`` stands for it in Markdown."""
        self.html.append(fragment)
        if md_note:
            self.md.append(f"{md_note}\n")

    def figure(self, png: bytes, name: str, alt: str, fig_dir: Path) -> None:
        fig_dir.mkdir(parents=True, exist_ok=True)
        (fig_dir / f"{name}.png").write_bytes(png)
        b64 = base64.b64encode(png).decode("ascii")
        self.html.append(f'<figure><img alt="{html.escape(alt)}" '
                         f'src="data:image/png;base64,{b64}"><figcaption>'
                         f"{html.escape(alt)}</figcaption></figure>")
        self.md.append(f"![{alt}]({fig_dir.name}/{name}.png)\n")




def group_label(scenario: str, variant: str) -> str:
    """``scenario`` or ``scenario [variant]``."""
    return f"{scenario} [{variant}]" if variant else scenario

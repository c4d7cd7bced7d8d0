"""The HTML report parses, holds a table per scenario and method, and its images decode."""

from __future__ import annotations

import base64
import io
import re
import subprocess
import sys
from html.parser import HTMLParser

import matplotlib.image as mpimg
import pandas as pd
import pytest
from _fixtures import make_batch

from lexsumo.cli.main import main
from lexsumo.report.html import build_report

VOID = {"meta", "img", "br", "hr", "link", "input"}


class _Checker(HTMLParser):
    """Checks that tags nest and close; collects tables (id -> rows) and image sources."""

    def __init__(self) -> None:
        super().__init__()
        self.stack: list[str] = []
        self.errors: list[str] = []
        self.tables: dict[str, list[list[str]]] = {}
        self.images: list[str] = []
        self.alts: list[str] = []
        self._table: str | None = None
        self._cell: list[str] | None = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "img":
            self.images.append(a.get("src", ""))
            self.alts.append(a.get("alt", ""))
        if tag in VOID:
            return
        self.stack.append(tag)
        if tag == "table":
            self._table = a.get("id", f"anon{len(self.tables)}")
            self.tables[self._table] = []
        elif tag == "tr" and self._table:
            self.tables[self._table].append([])
        elif tag in ("td", "th"):
            self._cell = []

    def handle_endtag(self, tag):
        if tag in VOID:
            return
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"unexpected </{tag}>, open: {self.stack[-3:]}")
            return
        self.stack.pop()
        if tag in ("td", "th") and self._table and self._cell is not None:
            self.tables[self._table][-1].append("".join(self._cell).strip())
            self._cell = None
        elif tag == "table":
            self._table = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell.append(data)


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    root = make_batch(tmp_path_factory.mktemp("rep"))
    files = build_report(root, root / "out" / "report.html", baseline="m2")
    return root, files


def _parse(path) -> _Checker:
    p = _Checker()
    p.feed(path.read_text(encoding="utf-8"))
    p.close()
    return p


def test_html_parses_and_holds_a_table_per_scenario_and_method(report):
    _, files = report
    p = _parse(files["html"])
    assert p.errors == [] and p.stack == []
    assert {"rules-s--m1", "rules-s--m2", "overview", "failed-runs",
            "baseline-comparison"} <= set(p.tables)
    header, *rows = p.tables["rules-s--m1"]
    assert header[:2] == ["rule", "violated share"]
    assert [r[0] for r in rows] == ["r1", "r2"]
    assert rows[0][1] == "0.250 ± 3.177"  # 0.25 ± t(.975,1) * 0.25
    failed = p.tables["failed-runs"]
    assert failed[1][0] == "F" and "boom" in failed[1][2]


def test_every_embedded_image_decodes(report):
    _, files = report
    p = _parse(files["html"])
    # map, rank distribution, rule violation, baseline, plan time + a time series per method
    assert len(p.images) == 7
    names = ("map ", "rank distribution", "rule violation", "baseline ", "plan time",
             "time series ")
    assert [next(n for n in names if a.startswith(n)) for a in p.alts].count("time series ") == 2
    assert {n for n in names for a in p.alts if a.startswith(n)} == set(names)
    for src in p.images:
        assert src.startswith("data:image/png;base64,")
        raw = base64.b64decode(src.split(",", 1)[1], validate=True)
        assert raw[:8] == b"\x89PNG\r\n\x1a\n"
        img = mpimg.imread(io.BytesIO(raw), format="png")
        assert img.ndim == 3 and img.shape[0] > 100 and img.shape[1] > 100


def test_markdown_and_csv_tables(report):
    _, files = report
    md = files["md"].read_text()
    assert "### s · m1" in md and "| r1 | 0.250 ± 3.177 |" in md
    for name in ("runs", "summary", "rules", "episodes", "ranks", "plan_time", "baseline",
                 "traffic", "events"):
        assert files[f"csv_{name}"].is_file()
        text = files[f"csv_{name}"].read_text()
        assert not re.search(r"\d\.\d{9,}", text), name  # rounded (no 6.3999999999999995)
        assert not re.search(r"_[xy](,|$)", text.splitlines()[0]), name  # no merge leftovers
    eps = pd.read_csv(files["csv_episodes"])
    assert len(eps) == 4  # A: r1 x2, r2 x1; B: r2 x1
    runs = pd.read_csv(files["csv_runs"])
    assert set(runs["run_id"]) == {"A", "B", "C", "F"}
    assert runs.set_index("run_id").loc["A", "sim_time_s"] == pytest.approx(0.6)  # SI name
    assert "n_steps" in runs and "compile_s" not in runs  # no run.json has compile_s
    pt = pd.read_csv(files["csv_plan_time"])
    assert {"p50_ms", "planned_steps"} <= set(pt.columns)
    ev = pd.read_csv(files["csv_events"])
    assert list(ev["event"]) == ["collision", "collision"]  # A: steps 2-3 and 5
    assert list(ev["time_s"]) == pytest.approx([0.2, 0.5])
    figs = files["html"].parent / "report_figures"
    assert {"map.png", "rank_distribution.png", "baseline.png", "series_A.png",
            "series_B.png"} <= {p.name for p in figs.iterdir()}
    assert "![map of the ego trajectories" in md


def test_report_of_one_run_dir_via_cli(report, tmp_path, capsys):
    root, _ = report
    out = tmp_path / "one.html"
    assert main(["report", str(root / "runs" / "A"), "-o", str(out)]) == 0
    p = _parse(out)
    assert p.errors == [] and "rules-s--m1" in p.tables and "rules-s--m2" not in p.tables
    assert (tmp_path / "one.md").is_file() and (tmp_path / "one_rules.csv").is_file()


def test_bad_report_input_exits_2(report, tmp_path, capsys):
    root, _ = report
    assert main(["report", str(tmp_path / "missing"), "-o", str(tmp_path / "r.html")]) == 2
    assert "no such run or batch directory" in capsys.readouterr().err
    assert main(["report", str(root), "-o", str(tmp_path / "r.html"), "--baseline", "x"]) == 2
    err = capsys.readouterr().err
    assert "--baseline 'x'" in err and "m1, m2" in err and len(err.strip().splitlines()) == 1


def test_plotly_js_inlined_once_and_two_interactive_figures(report):
    _, files = report
    page = files["html"].read_text(encoding="utf-8")
    assert len(re.findall(r"plotly\.js v\d", page)) == 1  # the bundle's banner
    assert 'id="map-interactive"' in page and 'id="series-interactive"' in page
    assert "<script src=" not in page  # nothing fetched from the network
    for ident in ("pick-scenario", "pick-method", "pick-seed"):
        assert f'<select id="{ident}">' in page


def test_empty_tables_are_not_written_and_the_report_says_so(tmp_path):
    root = make_batch(tmp_path / "b", failed=False)
    files = build_report(root, tmp_path / "out" / "r.html", baseline=None)
    assert "csv_baseline" not in files and not (tmp_path / "out" / "r_baseline.csv").exists()
    assert "not written as CSV: baseline" in files["html"].read_text(encoding="utf-8")
    assert not any(p.stat().st_size == 0 for p in (tmp_path / "out").glob("*.csv"))


def test_importing_the_report_loads_no_plotting_library():
    code = ("import sys, lexsumo.report.html, lexsumo.report.sections;"
            "print(sorted({'matplotlib', 'plotly'} & {m.split('.')[0] for m in sys.modules}))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.strip()
    assert out == "[]"

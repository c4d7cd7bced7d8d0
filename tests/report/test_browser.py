"""The HTML report in a real headless browser (Debian's chromium): it loads, every <img>
decodes, no script error, the interactive figures draw and follow the run picker.

A probe script is put at the top of a copy of the page: it records ``window.onerror`` and
``console.error`` and, after load, writes its findings as JSON into ``<pre id="probe">``;
``chromium --dump-dom`` prints the DOM, which is parsed here. Chromium missing is a failure.
"""

from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

import pytest
from _fixtures import make_traffic_batch

from lexsumo.report.html import build_report

CHROMIUM = Path("/usr/bin/chromium")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--virtual-time-budget=10000", "--dump-dom"]

PROBE = """<script>
window.__errors = [];
window.addEventListener('error', e => window.__errors.push('onerror: ' + e.message));
const __ce = console.error;
console.error = function (...a) { window.__errors.push('console.error: ' + a.join(' '));
                                  __ce.apply(console, a); };
function __shown() {
  return [...document.querySelectorAll('.js-plotly-plot')].map(d => ({id: d.id,
    metas: [...new Set(d.data.filter(t => t.visible === true).map(t => t.meta))]}));
}
window.addEventListener('load', () => setTimeout(() => {
  const imgs = [...document.images];
  const res = {images: imgs.length, alts: imgs.map(i => i.alt),
               undecoded: imgs.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.alt),
               before: __shown()};
  const seed = document.getElementById('pick-seed');
  seed.value = seed.options[seed.options.length - 1].value;
  seed.dispatchEvent(new Event('change'));
  const method = document.getElementById('pick-method');
  method.value = 'time-scale';
  method.dispatchEvent(new Event('change'));
  setTimeout(() => {
    res.after = __shown();
    res.msg = document.getElementById('pick-msg').textContent;
    res.errors = window.__errors;
    const out = document.createElement('pre');
    out.id = 'probe';
    out.textContent = JSON.stringify(res);
    document.body.appendChild(out);
  }, 300);
}, 300));
</script>"""


@pytest.fixture(scope="module")
def probed(tmp_path_factory):
    assert CHROMIUM.is_file(), (
        f"{CHROMIUM} is missing: the browser test needs Debian's chromium "
        "(apt-get update && apt-get install -y chromium)")
    tmp = tmp_path_factory.mktemp("browser")
    files = build_report(make_traffic_batch(tmp / "batch"), tmp / "out" / "report.html")
    page = files["html"].read_text(encoding="utf-8").replace("<head>", "<head>" + PROBE, 1)
    probe = tmp / "out" / "probe.html"
    probe.write_text(page, encoding="utf-8")
    proc = subprocess.run([str(CHROMIUM), *FLAGS, f"--user-data-dir={tmp / 'profile'}",
                           probe.as_uri()], capture_output=True, text=True, timeout=60)
    m = re.search(r'<pre id="probe">(.*?)</pre>', proc.stdout, re.S)
    assert proc.returncode == 0 and m, (
        f"chromium exit {proc.returncode}, no probe result; stderr: {proc.stderr[-2000:]}")
    return json.loads(m.group(1).replace("&quot;", '"').replace("&amp;", "&")
                      .replace("&lt;", "<").replace("&gt;", ">"))


def test_page_loads_without_script_errors(probed):
    assert probed["errors"] == []


def test_every_image_decodes(probed):
    assert probed["images"] >= 6  # map, ranks, rules, baseline, plan time, series
    assert probed["undecoded"] == []
    assert any(a.startswith("map ") for a in probed["alts"])


def test_interactive_figures_follow_the_picker(probed):
    before = {f["id"]: f["metas"] for f in probed["before"]}
    after = {f["id"]: f["metas"] for f in probed["after"]}
    assert set(before) == {"map-interactive", "series-interactive"}
    # one run at a time (+ the scenario's lanes on the map): first the first options
    # (sumo, seed 0), then time-scale seed 1
    assert sorted(before["map-interactive"]) == ["S0", "lanes|road"]
    assert before["series-interactive"] == ["S0"]
    assert sorted(after["map-interactive"]) == ["P1", "lanes|road"]
    assert after["series-interactive"] == ["P1"] and probed["msg"] == "P1"

"""The interactive part of the HTML report (plotly, imported lazily): map + time series.

:func:`interactive_html` returns an HTML fragment with three ``<select>`` (scenario, method,
seed) and two plotly figures (the selected run's trajectory over its scenario's lanes; its
speed, rank and rule violations over time), zoomable, with hover values. plotly.js is inlined
once (the first figure), so the page stays a single file that opens without a network.
At most ``MAX_RUNS`` runs (lowest seeds first) of at most ``MAX_POINTS`` points each.
"""

from __future__ import annotations

import html
import json

import numpy as np
import pandas as pd

from lexsumo.report.lanes import lane_outlines
from lexsumo.report.maps import crop_box

__all__ = ["MAX_RUNS", "MAX_POINTS", "pick_runs", "interactive_html"]

MAX_RUNS = 60
MAX_POINTS = 600

SCRIPT = """<script>(function(){
const runs=%s, ids=['pick-scenario','pick-method','pick-seed'];
const figs=['map-interactive','series-interactive'].map(i=>document.getElementById(i));
const msg=document.getElementById('pick-msg');
function show(){
  const [sc,me,se]=ids.map(i=>document.getElementById(i).value);
  const r=runs.find(x=>x.scenario===sc&&x.method===me&&String(x.seed)===se);
  msg.textContent=r?r.id:'no run with this scenario, method and seed';
  if(!r)return;
  for(const d of figs){
    const vis=d.data.map(t=>t.meta===r.id||t.meta==='lanes|'+r.scenario);
    Plotly.restyle(d,{visible:vis});
    const ax={};
    for(const k of Object.keys(d.layout))if(/^[xy]axis\\d*$/.test(k))ax[k+'.autorange']=true;
    Plotly.relayout(d,ax);
  }
}
ids.forEach(i=>document.getElementById(i).addEventListener('change',show));
show();
})();</script>"""


def pick_runs(steps: pd.DataFrame, max_runs: int = MAX_RUNS) -> pd.DataFrame:
    """The runs shown (run_id, scenario, method, seed): lowest seeds first, ``max_runs``."""
    keys = steps[["run_id", "scenario", "method", "seed"]].drop_duplicates("run_id")
    keys = keys.assign(_k=keys.groupby(["scenario", "method"])["seed"].rank(method="first"))
    return keys.sort_values(["_k", "scenario", "method"]).head(max_runs).drop(columns="_k")


def _thin(r: pd.DataFrame, max_points: int) -> pd.DataFrame:
    """Every k-th step (k so that at most ~max_points remain) plus every collision step."""
    k = max(1, -(-len(r) // max_points))
    keep = np.zeros(len(r), bool)
    keep[::k] = True
    keep[-1:] = True
    if "collision" in r:
        keep |= r["collision"].to_numpy(bool)
    return r[keep]


def _map_figure(go, steps, shown, networks):
    fig = go.Figure()
    for sc, g in steps[steps["run_id"].isin(shown["run_id"])].groupby("scenario"):
        net = networks.get(str(sc), "")
        lines = lane_outlines(net, crop_box(g["x"], g["y"])) if net else []
        if lines:
            xs = np.concatenate([np.append(ln[:, 0], np.nan) for ln in lines])
            ys = np.concatenate([np.append(ln[:, 1], np.nan) for ln in lines])
            fig.add_scatter(x=xs, y=ys, mode="lines", line={"color": "#bbb", "width": 1},
                            name="lanes", meta=f"lanes|{sc}", hoverinfo="skip")
    for rid, r in steps.groupby("run_id", sort=False):
        fig.add_scatter(x=r["x"], y=r["y"], mode="lines+markers", marker={"size": 3},
                        name="ego", meta=rid,
                        customdata=np.c_[r["time"], r["speed"], r["rank"]],
                        hovertemplate="t %{customdata[0]:.1f} s<br>v %{customdata[1]:.2f} "
                                      "m/s<br>rank %{customdata[2]}<extra></extra>")
        c = r[r["collision"].to_numpy(bool)] if "collision" in r else r.iloc[:0]
        fig.add_scatter(x=c["x"], y=c["y"], mode="markers", name="collision", meta=rid,
                        marker={"symbol": "x", "size": 10, "color": "black"})
    fig.update_layout(height=420, margin={"l": 50, "r": 10, "t": 30, "b": 40},
                      xaxis_title="x (m)", yaxis_title="y (m)", title="map")
    return fig


def _series_figure(steps, rules):
    from plotly.subplots import make_subplots

    fig = make_subplots(rows=3, cols=1, shared_xaxes=True, vertical_spacing=0.05)
    for rid, r in steps.groupby("run_id", sort=False):
        t = r["time"]
        fig.add_scatter(x=t, y=r["speed"], name="speed", meta=rid, row=1, col=1)
        fig.add_scatter(x=t, y=r["rank"], name="rank", meta=rid, row=2, col=1,
                        line={"shape": "hv"})
        for rule in rules:
            fig.add_scatter(x=t, y=r[rule], name=rule, meta=rid, row=3, col=1)
        c = r[r["collision"].to_numpy(bool)] if "collision" in r else r.iloc[:0]
        fig.add_scatter(x=c["time"], y=c["speed"], mode="markers", name="collision",
                        meta=rid, marker={"symbol": "x", "size": 9, "color": "black"},
                        row=1, col=1)
    fig.update_yaxes(title_text="speed (m/s)", row=1, col=1)
    fig.update_yaxes(title_text="rank", row=2, col=1)
    fig.update_yaxes(title_text="violation", row=3, col=1)
    fig.update_xaxes(title_text="time (s)", row=3, col=1)
    fig.update_layout(height=560, margin={"l": 50, "r": 10, "t": 30, "b": 40},
                      title="time series")
    return fig


def _select(ident: str, label: str, values) -> str:
    opts = "".join(f'<option value="{html.escape(str(v))}">{html.escape(str(v))}</option>'
                   for v in values)
    return f'<label>{label} <select id="{ident}">{opts}</select></label> '


def interactive_html(steps: pd.DataFrame, rules: list[str], networks: dict[str, str]) -> str:
    """The HTML fragment (see the module docstring); plotly.js inlined once, in it."""
    import plotly.graph_objects as go

    shown = pick_runs(steps)
    sub = steps[steps["run_id"].isin(shown["run_id"])]
    sub = pd.concat([_thin(r.sort_values("time"), MAX_POINTS)
                     for _, r in sub.groupby("run_id", sort=True)])
    maps = _map_figure(go, sub, shown, networks)
    series = _series_figure(sub, rules)
    for fig in (maps, series):
        fig.update_traces(visible=False)
    cfg = {"responsive": True, "displaylogo": False}
    parts = [
        "<div class=\"pick\">",
        _select("pick-scenario", "scenario", sorted(shown["scenario"].unique())),
        _select("pick-method", "method", sorted(shown["method"].unique())),
        _select("pick-seed", "seed", sorted(shown["seed"].unique())),
        '<span id="pick-msg"></span></div>',
        maps.to_html(full_html=False, include_plotlyjs=True, div_id="map-interactive",
                     config=cfg),
        series.to_html(full_html=False, include_plotlyjs=False, div_id="series-interactive",
                       config=cfg),
    ]
    payload = shown.assign(id=shown["run_id"])[["id", "scenario", "method", "seed"]]
    parts.append(SCRIPT % json.dumps(payload.to_dict("records"), default=int))
    return "\n".join(parts)

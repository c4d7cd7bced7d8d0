"""``lexsumo bench quality [--json PATH] [--quick] [--scenes N] [--variants V,..]``: decision
quality per method.

Suite: ``lexsumo.bench.quality_suite.make_suite`` (seeded, deterministic; default 204
scenes, 12 per category; --quick 34, 2 per category).

Reference (``reference``), independent of the solver code: per scene, on the planner's
own evaluation (what ``Planner.evaluate`` computes, batched and jitted): a 4 x 4 grid of
(a, δ) per step (4096 decisions) plus ``build_starts`` (brake straight, lane following),
a lexicographic evolution strategy (16 elites in lexicographic order, 20 generations of
128 Gaussian children, σ from 0.2 to 0.02 box widths) and a pattern search (±h per
coordinate plus 52 random directions, h halved on failure, 30 rounds); the result is the
lexicographically best decision seen, a level counting as satisfied only below
``REF_TOL = 1e-9`` (it does not spend the RANK_TOL slack to gain lower levels). About
8600 evaluations per scene, cached in
``~/.cache/lexsumo/quality/<key>.npz`` (``$LEXSUMO_CACHE``), the key hashing the scenes'
arrays, the rules, the vehicle and ``REF_VERSION``.

Per variant (``VARIANTS``; the planner's default config otherwise): ``min_rank_share``
(rank equal to the best rank of the reference and every variant on that scene;
RANK_TOL), ``eq_better_share`` (lexicographically equal or better than the reference,
equal meaning every level within 0.1 %: ``cmp_ref``, relative 1e-3, floor 1e-5),
``better_share``, ``median_cpu_ms`` per plan (process CPU time; compile excluded).
``*+starts`` call the solver on ``lexsumo.driving.starts.build_starts`` directly; since
2026-12-16 the planner's default starts are the same set (each scene planned afresh).
"""

from __future__ import annotations

import hashlib
import json
import os
import pathlib
import time
from typing import Any

import jax
import numpy as np

from lexsumo.bench.quality_suite import CATEGORIES, make_suite
from lexsumo.core.rulebook import RANK_TOL, rank_of_levels
from lexsumo.driving.planner import Planner, PlannerConfig
from lexsumo.driving.starts import build_starts

REF_VERSION = 2
REF_TOL = 1e-9  # the reference counts a level as satisfied only below this (no slack use)
REL, FLOOR = 1e-3, 1e-5  # "equal" per level: within max(REL * |ref|, FLOOR)
# name -> (method, starts, build_starts?, solver options)
VARIANTS: dict[str, tuple[str, int, bool, dict[str, Any]]] = {
    "time-scale": ("time-scale", 8, False, {}),
    "time-scale-1": ("time-scale", 1, False, {}),
    "central-path": ("central-path", 8, False, {}),
    "preemptive": ("preemptive", 2, False, {}),
    "weighted-sum": ("weighted-sum", 8, False, {}),
    "dws": ("dws", 8, False, {}),
    "lex-polish": ("lex-polish", 8, False, {}),
    "lex-polish-violated": ("lex-polish", 8, False, {"polish_when": "violated"}),
    "time-scale+starts": ("time-scale", 8, True, {}),
    "lex-polish+starts": ("lex-polish", 8, True, {}),
}


def lex_order(lv: np.ndarray, tol: float = REF_TOL) -> np.ndarray:
    """Indices sorting level violations ``lv (M, N)`` lexicographically (best first),
    values ``<= tol`` counting as 0."""
    q = np.where(lv <= tol, 0.0, lv)
    return np.lexsort(tuple(q[:, i] for i in reversed(range(q.shape[1]))))


def cmp_ref(lv: np.ndarray, ref: np.ndarray) -> int:
    """-1 / 0 / 1: ``lv (N,)`` lexicographically better / equal / worse than ``ref (N,)``,
    equal at a level meaning within ``max(REL·|ref|, FLOOR)``."""
    for a, b in zip(lv, ref, strict=True):
        t = max(REL * abs(b), FLOOR)
        if a < b - t:
            return -1
        if a > b + t:
            return 1
    return 0


class _Evaluator:
    """Batched violations ``(M, R)`` of decisions ``(M, 2T)`` on one planner's rulebook."""

    def __init__(self, planner: Planner) -> None:
        rb = planner.rulebook
        self.planner, self.lm = planner, rb.level_matrix
        self._f = jax.jit(jax.vmap(lambda u, d: rb.eval_jax(u, d), in_axes=(0, None)))

    def __call__(self, us: np.ndarray, local: Any) -> tuple[np.ndarray, np.ndarray]:
        """(violations (M, R), level violations (M, N)); padded to fixed batch sizes."""
        m = len(us)
        size = 64 if m <= 64 else (128 if m <= 128 else 1024)
        pad = np.concatenate([us, np.repeat(us[:1], (-m) % size, axis=0)])
        v = np.concatenate([np.asarray(self._f(c, local)) for c in np.split(pad, len(pad) // size)])
        v = np.nan_to_num(v[:m], nan=1e12, posinf=1e12)
        return v, v @ self.lm


def _search(ev: _Evaluator, scene: Any, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """The reference decision ``u (2T,)`` and its violations ``(R,)`` on one scene."""
    cfg, pl = ev.planner.config, ev.planner
    lo, hi, width = pl.lo, pl.hi, pl.hi - pl.lo
    local = pl._local(scene)
    g = np.linspace(0.0, 1.0, 4)
    step = np.array([[a, d] for a in g for d in g])  # (16, 2) in box units
    idx = np.indices((16,) * cfg.steps).reshape(cfg.steps, -1).T
    us = lo + width * step[idx].reshape(len(idx), -1)
    us = np.concatenate([us, build_starts(local, cfg.replace(starts=8))])
    pool_u, (pool_v, pool_l) = us, ev(us, local)
    rng = np.random.default_rng(seed)
    for gen in range(20):  # lexicographic evolution strategy
        keep = lex_order(pool_l)[:16]
        pool_u, pool_v, pool_l = pool_u[keep], pool_v[keep], pool_l[keep]
        sigma = 0.2 * 0.1 ** (gen / 19)
        noise = sigma * width * rng.standard_normal((128, lo.size))
        kids = np.clip(pool_u[rng.integers(0, 16, 128)] + noise, lo, hi)
        kv, kl = ev(kids, local)
        pool_u, pool_v, pool_l = (np.concatenate(p) for p in ((pool_u, kids), (pool_v, kv),
                                                             (pool_l, kl)))
    b = lex_order(pool_l)[0]
    u, v, lv, h = pool_u[b], pool_v[b], pool_l[b], 0.02
    eye = np.concatenate([np.eye(lo.size), -np.eye(lo.size)])
    for _ in range(30):  # pattern search
        d = rng.standard_normal((64 - len(eye), lo.size))
        d = np.concatenate([eye, d / np.linalg.norm(d, axis=1, keepdims=True)])
        cand = np.clip(u + h * width * d, lo, hi)
        cv, cl = ev(cand, local)
        j = lex_order(np.concatenate([lv[None], cl]))[0]
        if j == 0 or ev.planner.rulebook.compare(cv[j - 1], v, REF_TOL) >= 0:
            h *= 0.5
            if h < 1e-7:
                break
            continue
        u, v, lv = cand[j - 1], cv[j - 1], cl[j - 1]
    return u, v


def suite_key(planner: Planner, suite: list) -> str:
    """Hash of the suite's scene arrays, the rules, the vehicle and ``REF_VERSION``."""
    h = hashlib.sha256(repr((REF_VERSION, planner.config.rules, planner.config.vehicle,
                             planner.config.horizon, planner.config.dt)).encode())
    for name, _, scene in suite:
        h.update(name.encode())
        for field, a in zip(scene._fields, scene, strict=True):
            if field.startswith("area_") and not np.any(scene.area_mask):
                continue  # no junction polygon: the key of the suites built before them
            h.update(np.ascontiguousarray(np.asarray(a, np.float64)).tobytes())
    return h.hexdigest()[:16]


def reference(planner: Planner, suite: list, cache_dir: Any = None) -> dict[str, np.ndarray]:
    """Reference ``u (S, 2T)``, ``v (S, R)`` for the suite, cached (module doc)."""
    root = pathlib.Path(cache_dir or os.environ.get("LEXSUMO_CACHE")
                        or pathlib.Path.home() / ".cache" / "lexsumo") / "quality"
    path = root / f"ref-{suite_key(planner, suite)}.npz"
    if path.exists():
        with np.load(path) as z:
            return {"u": z["u"], "v": z["v"], "cached": np.asarray(True)}
    ev = _Evaluator(planner)
    out = [_search(ev, scene, i) for i, (_, _, scene) in enumerate(suite)]
    u, v = np.stack([o[0] for o in out]), np.stack([o[1] for o in out])
    root.mkdir(parents=True, exist_ok=True)
    np.savez(path, u=u, v=v)
    return {"u": u, "v": v, "cached": np.asarray(False)}


def run_variant(name: str, suite: list, base: PlannerConfig) -> dict[str, np.ndarray]:
    """Violations ``v (S, R)`` and CPU / wall ms ``(S,)`` of variant ``name`` on the suite."""
    method, starts, own, opts = VARIANTS[name]
    cfg = base.replace(method=method, starts=starts, solver_options=dict(opts))
    pl = Planner(cfg)

    def one(scene: Any) -> np.ndarray:
        if not own:
            pl.reset()  # single plans: no previous plan from another scene
            plan = pl.plan(scene)
            return np.array([plan.violations[n] for n in pl.rule_names])
        local = pl._local(scene)
        res = pl.solver(build_starts(local, cfg), pl.lo, pl.hi, data=local, seed=cfg.seed)
        return np.asarray(res.violations)

    one(suite[0][2])  # compile outside the timing
    vs, cpu, wall = [], [], []
    for _, _, scene in suite:
        t0, c0 = time.perf_counter(), time.process_time()
        vs.append(one(scene))
        cpu.append((time.process_time() - c0) * 1e3)
        wall.append((time.perf_counter() - t0) * 1e3)
    return {"v": np.stack(vs), "cpu_ms": np.asarray(cpu), "wall_ms": np.asarray(wall)}


def run_quality(n: int, variants: Any = None, seed: int = 0, cache_dir: Any = None,
                verbose: bool = False) -> dict[str, Any]:
    """The whole bench: ``{"suite": {...}, "rows": [per variant]}`` (module doc)."""
    suite = make_suite(n, seed)
    base = PlannerConfig()
    ref_pl = Planner(base)
    t0 = time.perf_counter()
    ref = reference(ref_pl, suite, cache_dir)
    lm = ref_pl.rulebook.level_matrix
    ref_l = ref["v"] @ lm
    runs = {}
    for name in variants or VARIANTS:
        runs[name] = run_variant(name, suite, base)
        if verbose:
            print(f"  ran {name}", flush=True)
    ranks = {k: rank_of_levels(r["v"] @ lm, RANK_TOL) for k, r in runs.items()}
    ref_rank = rank_of_levels(ref_l, RANK_TOL)
    best = np.max(np.stack([ref_rank, *ranks.values()]), axis=0)
    cats = np.array([c for _, c, _ in suite])
    rows = []
    for k, r in runs.items():
        cmp = np.array([cmp_ref(a, b) for a, b in zip(r["v"] @ lm, ref_l, strict=True)])
        rows.append({
            "variant": k, "method": VARIANTS[k][0], "starts": VARIANTS[k][1],
            "build_starts": VARIANTS[k][2], "n": len(suite),
            "min_rank_share": float(np.mean(ranks[k] == best)),
            "eq_better_share": float(np.mean(cmp <= 0)),
            "better_share": float(np.mean(cmp < 0)),
            "median_cpu_ms": float(np.median(r["cpu_ms"])),
            "median_wall_ms": float(np.median(r["wall_ms"])),
            "eq_better_by_category": {c: float(np.mean(cmp[cats == c] <= 0))
                                      for c in CATEGORIES if np.any(cats == c)},
        })
    info = {"n": len(suite), "seed": seed, "key": suite_key(ref_pl, suite),
            "ref_cached": bool(ref["cached"]), "ref_s": time.perf_counter() - t0,
            "ref_min_rank_share": float(np.mean(ref_rank == best))}
    return {"suite": info, "rows": rows, "ref_v": ref["v"]}


def main(args: Any) -> int:
    quick = bool(getattr(args, "quick", False))
    n = getattr(args, "scenes", None) or (2 if quick else 12) * len(CATEGORIES)
    names = getattr(args, "variants", None)
    names = names.split(",") if names else None
    bad = sorted(set(names or ()) - set(VARIANTS))
    if bad:
        raise SystemExit(f"--variants: unknown {bad}; valid: {', '.join(VARIANTS)}")
    out = run_quality(int(n), variants=names, verbose=True)
    s = out["suite"]
    print(f"suite: {s['n']} scenes, key {s['key']}, reference at min rank "
          f"{s['ref_min_rank_share']:.3f} (cached={s['ref_cached']})")
    print(f"{'variant':>18} {'K':>2} {'min-rank':>8} {'eq|better':>9} {'better':>7} {'cpu ms':>8}")
    for r in out["rows"]:
        print(f"{r['variant']:>18} {r['starts']:>2} {r['min_rank_share']:8.3f} "
              f"{r['eq_better_share']:9.3f} {r['better_share']:7.3f} {r['median_cpu_ms']:8.2f}")
    if getattr(args, "json", None):
        with open(args.json, "w") as fh:
            json.dump({"suite": s, "rows": out["rows"]}, fh, indent=1)
    return 0

"""Rules, rulebooks, rank, lexicographic comparison and the rule registry (generic core).

A *rule* is a named pure JAX function ``fn(x) -> violation >= 0`` (or ``fn(x, data)``
when a solve is given ``data``); 0 means satisfied. A *rulebook* is an ordered
sequence of *levels*, most important first; a level holds one rule or a tuple of
rules of equal priority whose violations are summed for ordering.

Numerical tolerance (``RANK_TOL = 1e-6``, absolute, in the rules' own units): a level
whose summed violation is ``<= tol`` counts as satisfied (so a value exactly at the
tolerance is satisfied), and two level violations whose difference is ``<= tol``
count as equal. The same tolerance is used by ``rank``, ``compare`` and the
multi-start selection in ``lexsumo.core.solvers``.

This module knows nothing of driving or SUMO.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

RANK_TOL = 1e-6

__all__ = [
    "RANK_TOL",
    "Rule",
    "Rulebook",
    "register_rule",
    "get_rule",
    "rule_names",
    "rule_parameters",
    "rank_of_levels",
    "select_best",
]


@dataclass(frozen=True, eq=False)
class Rule:
    """A named violation function ``fn(x) -> scalar >= 0`` or ``fn(x, data) -> scalar >= 0``.

    ``x`` is the decision, a float64 array ``(n,)``; ``data`` is any pytree passed to
    ``solve(..., data=...)``. ``fn`` must be traceable by JAX (pure ``jax.numpy``).
    """

    name: str
    fn: Callable[..., Any]

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name:
            raise ValueError(f"Rule name: expected a non-empty string, got {self.name!r}")
        if not callable(self.fn):
            raise ValueError(f"rule {self.name!r}: fn must be callable, got {type(self.fn)}")

    def __call__(self, x: Any, data: Any = None) -> Any:
        return self.fn(x) if data is None else self.fn(x, data)


def rank_of_levels(lv: Any, tol: float = RANK_TOL) -> Any:
    """Rank from level violations ``lv (..., N)``: first level with ``lv > tol``, N if none.

    Works on numpy and JAX arrays (traceable); returns an integer array of shape ``(...)``.
    """
    xp = jnp if isinstance(lv, jax.Array) else np
    lv = xp.asarray(lv)
    n = lv.shape[-1]
    bad = lv > tol
    return xp.where(xp.any(bad, axis=-1), xp.argmax(bad, axis=-1), n)


def select_best(lv: Any, f: Any, tol: float = RANK_TOL, rel: float = 0.0) -> Any:
    """Index of the lexicographically best row of ``lv (K, N)``; ties -> lower ``f (K,)``,
    then lower index. At each level the rows within ``tol + rel · |best|`` of the best
    are tied (``rel > 0``: the slack a lexicographic polish may spend). Traceable."""
    xp = jnp if isinstance(lv, jax.Array) else np
    keep = xp.ones(lv.shape[0], dtype=bool)
    for j in range(lv.shape[1]):
        col = xp.where(keep, lv[:, j], xp.inf)
        best = xp.min(col)
        keep = keep & (lv[:, j] <= best + tol + rel * xp.abs(best))
    return xp.argmin(xp.where(keep, f, xp.inf))


class Rulebook:
    """An ordered sequence of levels, most important first.

    ``Rulebook([Rule("a", fa), (Rule("b", fb), Rule("c", fc)), Rule("d", fd)])`` has
    4 rules in 3 levels; the tuple is one level of equal priority.

    ``prepare`` (optional, traceable) maps the decision to what the rules see:
    ``z = prepare(x)`` or ``prepare(x, data)``, then every rule is called on ``z``
    instead of ``x`` (e.g. one shared trajectory rollout instead of one per rule; XLA
    does not reliably merge the duplicates). All methods still take the decision x.

    Attributes: ``rules`` (flat, rulebook order), ``names``, ``levels`` (rule indices
    per level), ``n_rules``, ``n_levels``, ``level_matrix`` ``(n_rules, n_levels)``
    0/1 matrix mapping rule violations to level sums, ``prepare``.
    """

    def __init__(
        self,
        levels: Sequence[Rule | Sequence[Rule]],
        prepare: Callable[..., Any] | None = None,
    ) -> None:
        if prepare is not None and not callable(prepare):
            raise ValueError(f"Rulebook: prepare must be callable or None, got {prepare!r}")
        self.prepare = prepare
        if isinstance(levels, Rule) or not isinstance(levels, Sequence) or not levels:
            raise ValueError("Rulebook: expected a non-empty sequence of levels (Rule or tuple)")
        rules: list[Rule] = []
        idx: list[tuple[int, ...]] = []
        for k, level in enumerate(levels):
            if not isinstance(level, Rule | Sequence):
                raise ValueError(
                    f"Rulebook: level {k} is {type(level).__name__}, expected Rule or tuple of Rule"
                )
            members = (level,) if isinstance(level, Rule) else tuple(level)
            if not members:
                raise ValueError(f"Rulebook: level {k} is empty; expected at least one Rule")
            for r in members:
                if not isinstance(r, Rule):
                    raise ValueError(f"Rulebook: level {k} holds {type(r).__name__}, expected Rule")
            idx.append(tuple(range(len(rules), len(rules) + len(members))))
            rules.extend(members)
        names = [r.name for r in rules]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise ValueError(f"Rulebook: duplicate rule names {dup}; names must be unique")
        self.rules: tuple[Rule, ...] = tuple(rules)
        self.names: tuple[str, ...] = tuple(names)
        self.levels: tuple[tuple[int, ...], ...] = tuple(idx)
        self.n_rules = len(rules)
        self.n_levels = len(idx)
        m = np.zeros((self.n_rules, self.n_levels))
        for j, members_idx in enumerate(idx):
            m[list(members_idx), j] = 1.0
        self.level_matrix = m
        self._viol_jit = jax.jit(self._raw)
        self._solver_cache: dict[Any, Any] = {}  # lexsumo.core.solvers caches Solvers here

    def __repr__(self) -> str:
        lv = ["(" + ", ".join(self.names[i] for i in lev) + ")" for lev in self.levels]
        return f"Rulebook([{', '.join(lv)}])"

    def __len__(self) -> int:
        return self.n_levels

    # -- evaluation ---------------------------------------------------------------
    def _prepared(self, x: Any, data: Any) -> Any:
        if self.prepare is None:
            return x
        return self.prepare(x) if data is None else self.prepare(x, data)

    def _raw(self, x: Any, data: Any = None) -> tuple[Any, ...]:
        z = self._prepared(x, data)
        return tuple(r(z, data) for r in self.rules)

    def eval_jax(self, x: Any, data: Any = None) -> jax.Array:
        """Traceable per-rule violations ``(n_rules,)`` float64 (use inside jit).

        Checks, at trace time, that each rule returns a floating scalar and raises a
        ValueError naming the rule otherwise.
        """
        outs = []
        z = self._prepared(x, data)
        for r in self.rules:
            out = r(z, data)
            shape = jnp.shape(out)
            dtype = jnp.result_type(out)
            if shape != ():
                raise ValueError(f"rule {r.name!r} returned shape {shape}, expected a scalar")
            if not jnp.issubdtype(dtype, jnp.floating):
                raise ValueError(
                    f"rule {r.name!r} returned dtype {dtype}, expected a floating scalar"
                )
            outs.append(jnp.asarray(out, dtype=jnp.float64))
        return jnp.stack(outs)

    def check(self, x: Any, data: Any = None) -> np.ndarray:
        """Evaluate every rule once at ``x`` (outside jit) and validate it.

        Returns the violations ``(n_rules,)``. Raises ValueError naming the rule if it
        returns a non-scalar, a non-floating dtype, NaN/inf or a negative value.
        """
        outs = jax.device_get(self._viol_jit(jnp.asarray(x, dtype=jnp.float64), data))
        vals = []
        for r, out in zip(self.rules, outs, strict=True):
            a = np.asarray(out)
            if a.shape != ():
                raise ValueError(f"rule {r.name!r} returned shape {a.shape}, expected a scalar")
            if not np.issubdtype(a.dtype, np.floating):
                raise ValueError(
                    f"rule {r.name!r} returned dtype {a.dtype}, expected a floating scalar"
                )
            if not np.isfinite(a):
                raise ValueError(f"rule {r.name!r} returned {float(a)}, expected a finite value")
            if a < 0:
                raise ValueError(f"rule {r.name!r} returned {float(a)}, expected a violation >= 0")
            vals.append(float(a))
        return np.asarray(vals)

    def violations(self, x: Any, data: Any = None) -> np.ndarray:
        """Per-rule violations at ``x``: numpy ``(n_rules,)`` in rulebook order."""
        outs = self._viol_jit(jnp.asarray(x, dtype=jnp.float64), data)
        return np.asarray(jax.device_get(outs), dtype=np.float64).reshape(self.n_rules)

    def level_violations(self, v: Any) -> Any:
        """Sum per-rule violations ``v (..., n_rules)`` into levels ``(..., n_levels)``."""
        if isinstance(v, jax.Array):
            return v @ jnp.asarray(self.level_matrix)
        v = self._as_viol(v, "v")
        return v @ self.level_matrix

    # -- ordering -----------------------------------------------------------------
    def _as_viol(self, v: Any, what: str) -> np.ndarray:
        a = np.asarray(v, dtype=np.float64)
        if a.shape[-1:] != (self.n_rules,):
            raise ValueError(
                f"{what}: expected per-rule violations of shape (..., {self.n_rules}), "
                f"got {a.shape}"
            )
        if np.isnan(a).any():
            raise ValueError(f"{what}: violations contain NaN")
        return a

    def rank(self, v: Any, tol: float = RANK_TOL) -> int:
        """Index of the first level whose summed violation exceeds ``tol``; ``n_levels`` if none.

        ``v``: per-rule violations ``(n_rules,)``.
        """
        lv = self.level_violations(self._as_viol(v, "v"))
        return int(rank_of_levels(lv, tol))

    def compare(self, v: Any, w: Any, tol: float = RANK_TOL) -> int:
        """Lexicographic comparison of per-rule violation vectors ``v``, ``w`` ``(n_rules,)``.

        Returns -1 if ``v`` is better (smaller at the first level where the summed
        violations differ by more than ``tol``), 1 if worse, 0 if tied at every level.
        """
        lv = self.level_violations(self._as_viol(v, "v"))
        lw = self.level_violations(self._as_viol(w, "w"))
        for a, b in zip(lv, lw, strict=True):
            if abs(a - b) > tol:
                return -1 if a < b else 1
        return 0


# -- registry ---------------------------------------------------------------------------
_REGISTRY: dict[str, Callable[..., Callable[..., Any]]] = {}


def register_rule(
    name: str, factory: Callable[..., Callable[..., Any]] | None = None, *, replace: bool = False
) -> Any:
    """Register ``factory(**params) -> fn`` under ``name``; usable as a decorator.

    A duplicate name raises ValueError unless ``replace=True``.
    """

    def _do(f: Callable[..., Callable[..., Any]]) -> Callable[..., Callable[..., Any]]:
        if not isinstance(name, str) or not name:
            raise ValueError(f"register_rule: name must be a non-empty string, got {name!r}")
        if not callable(f):
            raise ValueError(f"register_rule({name!r}): factory must be callable")
        if name in _REGISTRY and not replace:
            raise ValueError(f"register_rule: rule {name!r} is already registered (replace=True)")
        _REGISTRY[name] = f
        return f

    return _do if factory is None else _do(factory)


def rule_names() -> list[str]:
    """Sorted names of the registered rule factories."""
    return sorted(_REGISTRY)


def rule_factory(name: str) -> Callable[..., Callable[..., Any]] | None:
    """The registered factory of ``name`` (for introspecting its parameters), or None."""
    return _REGISTRY.get(name)


def rule_parameters(name: str) -> Mapping[str, inspect.Parameter]:
    """The parameters of ``name``'s registered factory (``inspect.Parameter``: name,
    default); empty if ``name`` is not registered or its factory cannot be inspected."""
    factory = _REGISTRY.get(name)
    try:
        return inspect.signature(factory).parameters if factory is not None else {}
    except (TypeError, ValueError):
        return {}


def get_rule(name: str, **params: Any) -> Rule:
    """Build ``Rule(name, factory(**params))`` from the registry.

    Unknown names raise ValueError listing the valid names; a factory rejecting its
    parameters (TypeError/ValueError) raises ValueError naming the rule.
    """
    if name not in _REGISTRY:
        valid = ", ".join(rule_names()) or "(none registered)"
        raise ValueError(f"unknown rule {name!r}; valid names: {valid}")
    try:
        fn = _REGISTRY[name](**params)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"rule {name!r}: bad parameters {sorted(params)}: {exc}") from exc
    return Rule(name, fn)

"""Compare two snapshot trees: steps.parquet identical apart from plan_ms (heading mod 2π).

usage: python compare.py BASE NEW   (exit 1 if any run differs or is missing)
"""

import pathlib
import sys

import numpy as np
import pandas as pd


def same(c: str, u: np.ndarray, v: np.ndarray) -> bool:
    if c == "heading":
        u, v = np.remainder(u + np.pi, 2 * np.pi), np.remainder(v + np.pi, 2 * np.pi)
        return bool(np.allclose(u, v, rtol=0, atol=1e-12))
    return bool(np.array_equal(u, v, equal_nan=u.dtype.kind == "f"))


def main(a: pathlib.Path, b: pathlib.Path) -> int:
    bad = n = 0
    for d in sorted(p for p in a.iterdir() if p.is_dir()):
        fa, fb = d / "steps.parquet", b / d.name / "steps.parquet"
        if not fa.exists():
            continue
        if not fb.exists():
            print("MISSING", d.name)
            bad += 1
            continue
        x, y = pd.read_parquet(fa), pd.read_parquet(fb)
        n += 1
        missing = [c for c in x.columns if c not in y.columns]
        if len(x) != len(y) or missing:
            print("DIFF", d.name, len(x), len(y), missing)
            bad += 1
            continue
        diffs = [c for c in x.columns
                 if c != "plan_ms" and not same(c, x[c].to_numpy(), y[c].to_numpy())]
        if diffs:
            print("DIFF", d.name, diffs)
            bad += 1
    print(f"{n} compared, {bad} differ")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])))

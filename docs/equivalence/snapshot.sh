#!/usr/bin/env bash
# Snapshot of every shipped scenario x method (see README.md beside this file).
# usage: snapshot.sh REPO_DIR OUT_DIR [scenarios...] -- every shipped scenario x method, briefly
set -u
repo=$1; out=$2; shift 2; mkdir -p "$out"
cd "$repo"
scen=${*:-jaywalker_infeasible jaywalker_feasible post_overtake straight_traffic rural_traffic grid_traffic arterial_traffic}
declare -A dep=([straight_traffic]=10 [rural_traffic]=15 [grid_traffic]=10 [arterial_traffic]=20)
for s in $scen; do
  for m in time-scale central-path weighted-sum dws sumo preemptive; do
    d0=${dep[$s]:-0}; d=$((d0+6)); [ $m = preemptive ] && d=$((d0+3))
    PYTHONPATH="$repo" ${PYTHON:-.venv/bin/python} -c "import sys; from lexsumo.cli import main; sys.exit(main())" run scenarios/$s.toml --method $m --out "$out/$s-$m" --quiet --duration $d > "$out/$s-$m.log" 2>&1
    echo "$s $m rc=$?" >> "$out/index.txt"
  done
done
echo done >> "$out/index.txt"

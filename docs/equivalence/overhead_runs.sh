#!/usr/bin/env bash
# The runs that checked the `sumo` method's overhead round kept steps.parquet (README.md):
# arterial_traffic sumo / time-scale at 0.1 s and 1 s, jaywalker_infeasible sumo /
# time-scale, and `-c` runs with --method sumo: fkk_in at 0.1 s, grid6 x6 at 0.1 s and 1 s.
# usage: overhead_runs.sh REPO_DIR OUT_DIR   (then: compare.py BASE_OUT NEW_OUT)
set -u
repo=$1; out=$2; mkdir -p "$out"; cd "$repo"
PY=${PYTHON:-.venv/bin/python}
run() {
  name=$1; shift
  PYTHONPATH="$repo" $PY -c "import sys; from lexsumo.cli.main import main; sys.exit(main())" \
    run --out "$out/$name" --quiet "$@" > "$out/$name.log" 2>&1
  echo "$name rc=$?" >> "$out/index.txt"
}
G=$(PYTHONPATH="$repo" $PY -c "from lexsumo.sumo.session import sumo_home; print(sumo_home()/'tools'/'game')")
run art-sumo-01 scenarios/arterial_traffic.toml --method sumo --duration 40
run art-sumo-1 scenarios/arterial_traffic.toml --method sumo --duration 40 --set scenario.step_length=1
run art-ts-01 scenarios/arterial_traffic.toml --method time-scale --duration 26
run art-ts-1 scenarios/arterial_traffic.toml --method time-scale --duration 30 --set scenario.step_length=1
run jw-sumo scenarios/jaywalker_infeasible.toml --method sumo --duration 8
run jw-ts scenarios/jaywalker_infeasible.toml --method time-scale --duration 6
run fkk-sumo -c "$G/fkk_in.sumocfg" --ego auto --begin 100 --duration 40 --method sumo -- --step-length 0.1
run grid6-sumo-01 -c "$G/grid6.sumocfg" --ego bottomTop.100 --begin 150 --duration 20 --method sumo -- --step-length 0.1 --scale 6 --seed 7
run grid6-sumo-1 -c "$G/grid6.sumocfg" --ego auto --begin 150 --duration 40 --method sumo -- --step-length 1 --scale 6 --seed 7
echo done >> "$out/index.txt"

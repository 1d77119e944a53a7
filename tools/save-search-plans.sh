#!/usr/bin/env bash
# Makes a fixed set of search-planner plans that can be executed again without replanning
# (docs/execution.md, "What it achieves"): for every generator kind and seed, the scenario
# OUT/KIND/NAME.yaml and, when the planner solved it, its plan OUT/KIND/plans/NAME.csv.
# Execute them with: fleetbed batch OUT/KIND/*.yaml --plans OUT/KIND/plans --out DIR
# Usage: tools/save-search-plans.sh FLEETBED OUT [COUNT [SEED [VEHICLES [KIND...]]]]
# PLANNER=chomp (or straight) saves that planner's plans instead.
set -euo pipefail
fleetbed=${1:?usage: $0 FLEETBED OUT [COUNT [SEED [VEHICLES [KIND...]]]]}
out=${2:?usage: $0 FLEETBED OUT [COUNT [SEED [VEHICLES [KIND...]]]]}
count=${3:-40}
seed=${4:-1000000}
vehicles=${5:-4}
shift $(($# < 5 ? $# : 5))
kinds=("$@")
[ ${#kinds[@]} -gt 0 ] || kinds=(random intersection antipodal)
for kind in "${kinds[@]}"; do
  mkdir -p "$out/$kind/plans" "$out/$kind/runs"
  for ((i = 0; i < count; ++i)); do
    s=$((seed + i))
    name="$kind-$s"
    [ -f "$out/$kind/$name.yaml" ] && [ -e "$out/$kind/runs/$name.done" ] && continue
    "$fleetbed" generate "$kind" -n "$vehicles" --seed "$s" -o "$out/$kind/$name.yaml"
    run="$out/$kind/runs/$name"
    rc=0
    "$fleetbed" run "$out/$kind/$name.yaml" --planner "${PLANNER:-search}" --out "$run" >"$run.log" 2>&1 ||
      rc=$?
    if [ -f "$run/plan.csv" ] && [ ! -e "$run/INCOMPLETE" ] && [ "$rc" -ne 2 ]; then
      cp "$run/plan.csv" "$out/$kind/plans/$name.csv"
    fi
    echo "$rc" >"$run.done"
    echo "$name rc=$rc"
  done
done

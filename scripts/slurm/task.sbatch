#!/usr/bin/env bash
# One Slurm array task of a SMART sweep (scripts/slurm/submit): shard SLURM_ARRAY_TASK_ID of N,
# written to OUT/parts/K. Its log says when it started and ended and on which node.
set -euo pipefail
out=$1
source "$out/slurm/command"
k=${SLURM_ARRAY_TASK_ID:?not run as a Slurm array task}
echo "task $k/$parts on $(hostname) start $(date +%s.%N)"
status=0
"$smart" "${args[@]}" --shard "$k/$parts" --out "$out/parts/$k" || status=$?
echo "task $k/$parts end $(date +%s.%N) exit $status"
exit "$status"

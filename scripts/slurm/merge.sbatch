#!/usr/bin/env bash
# The merge job of a SMART sweep (scripts/slurm/submit): every shard's part into OUT, as one
# process over the whole work would have written it.
set -euo pipefail
out=$1
source "$out/slurm/command"
mapfile -t files < <(find "$out/parts" -name "*-part-*-of-$parts.json" | sort)
"$smart" eval merge "$out" "${files[@]}"
echo "merged ${#files[@]} parts into $out"

# Shared by scripts/slurm/submit, resubmit and status: the sweep folder's record and submission.
slurm_die() { echo "slurm: $*" >&2; exit 2; }

# Loads OUT/slurm/command: smart, parts, at_once, sbatch_opts, workdir, args.
slurm_load() {
  [ -f "$1/slurm/command" ] || slurm_die "$1: not a sweep folder (no slurm/command; see scripts/slurm/submit)"
  # shellcheck disable=SC1091
  source "$1/slurm/command"
}

# Submits the shards in $2 (an --array index list: "0-5" or "1,4") of sweep $1 and a merge job
# that runs after all of them ended well; records both job ids.
slurm_submit_shards() {
  local out=$1 list=$2 here array merge
  here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
  slurm_load "$out"
  local eval=${args[1]:-eval}
  # shellcheck disable=SC2086
  array=$(sbatch --parsable --job-name "smart-$eval" --array "$list%$at_once" --cpus-per-task 1 \
            --chdir "$workdir" --output "$out/logs/task-%a-job-%A.log" $sbatch_opts \
            "$here/task.sbatch" "$out")
  array=${array%%;*}
  # Replaces a merge job of an earlier submission that waits for shards that failed.
  if [ -f "$out/slurm/merge_job" ]; then scancel "$(cat "$out/slurm/merge_job")" 2>/dev/null || true; fi
  # shellcheck disable=SC2086
  merge=$(sbatch --parsable --job-name "smart-$eval-merge" --dependency "afterok:$array" \
            --cpus-per-task 1 --chdir "$workdir" --output "$out/logs/merge-job-%j.log" $sbatch_opts \
            "$here/merge.sbatch" "$out")
  merge=${merge%%;*}
  echo "$array" >> "$out/slurm/array_jobs"
  echo "$merge" > "$out/slurm/merge_job"
  echo "submitted shards $list of $parts as array job $array (at most $at_once at once), merge job $merge"
  echo "watch: squeue -j $array,$merge; then scripts/slurm/status $out"
}

# The part file shard $2 of sweep $1 wrote, if any.
slurm_part_file() {
  local f
  for f in "$1/parts/$2"/*-part-"$2"-of-"$parts".json; do [ -f "$f" ] && { echo "$f"; return 0; }; done
  return 1
}

# Shard indices of sweep $1 still pending or running, one per line.
slurm_queued_shards() {
  local jobs
  jobs=$(paste -sd, "$1/slurm/array_jobs")
  squeue -h -r -j "$jobs" -o '%K' 2>/dev/null | grep -E '^[0-9]+$' || true
}

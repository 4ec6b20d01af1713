#!/usr/bin/env bash
#SBATCH --job-name=hollow-shard
#SBATCH --requeue
#SBATCH --open-mode=append
# One task of submit.sh's job array: renders samples [task * SPP / SHARDS, (task + 1) * SPP / SHARDS)
# to OUT_DIR/shard-TASK.film, copying the film every CHECKPOINT seconds. A task started again (requeued
# by the cluster, or by itself after a failure) resumes from that copy, so no finished sample is
# rendered twice and the result is the same. Argument: the job.env submit.sh wrote.
set -u
. "${1:?usage: render_shard.sbatch JOB_ENV}"
task=${SLURM_ARRAY_TASK_ID:?render_shard.sbatch runs as a task of a job array}
first=$((task * SPP / SHARDS))
end=$(((task + 1) * SPP / SHARDS))
film="$OUT_DIR/shard-$task.film"
done_mark="$OUT_DIR/shard-$task.done"
echo "shard $task: samples $first to $((end - 1)) on $(hostname), start ${SLURM_RESTART_COUNT:-0}"
[ -e "$done_mark" ] && { echo "shard $task: already done"; exit 0; }
args=(render "$SCENE" --samples "$first:$end" --film "$film" --out "$OUT_DIR/shard-$task.exr"
  --checkpoint-every "$CHECKPOINT" --quiet)
[ -s "$film" ] && args+=(--resume "$film") && echo "shard $task: resuming $film"
# shellcheck disable=SC2086  # RENDER_ARGS is a list of options
"$HOLLOW" "${args[@]}" $RENDER_ARGS
status=$?
if [ $status -eq 0 ]; then
  touch "$done_mark"
  exit 0
fi
# A failure (not a kill by the cluster, which requeues the task itself): back into the queue, to resume
# from the film, at most RETRIES times. Slurm holds a requeued task back a couple of minutes first.
if [ "${SLURM_RESTART_COUNT:-0}" -lt "$RETRIES" ]; then
  echo "shard $task: hollow exited $status; requeueing"
  scontrol requeue "${SLURM_ARRAY_JOB_ID}_${task}"
fi
exit $status

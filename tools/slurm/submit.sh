#!/usr/bin/env bash
# submit.sh SCENE --spp N --shards K [--out-dir DIR] [--render "ARGS"] [--checkpoint-every S]
#           [--retries R] [--hollow PATH] [sbatch options...]
#
# Renders SCENE on a Slurm cluster: a job array of K tasks, each rendering its share of the N samples
# per pixel to its own film (hollow render --samples A:B --film), then a merge job that runs once every
# task has succeeded (--dependency=afterok) and writes DIR/SCENE.exr, .png and .film. DIR (default
# ./farm-SCENE) must be on storage every node sees. Any option this script does not know goes to both
# sbatch calls (e.g. --partition=render --time=2:00:00). A task that fails, or is requeued by the
# cluster (node failure, preemption, scontrol requeue), resumes from its film's last copy; the merged
# image is bit-identical to one uninterrupted render on the CPU backend.
#
# Prints the array job's and the merge job's ids.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
usage() { sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
[ $# -ge 1 ] || usage
scene=$1
shift
spp='' shards='' out_dir='' render_args='' checkpoint=30 retries=3
hollow=$(command -v hollow || echo "$here/../../build/host/hollow")
sbatch_args=()
while [ $# -gt 0 ]; do
  case $1 in
    --spp) spp=$2; shift 2 ;;
    --shards) shards=$2; shift 2 ;;
    --out-dir) out_dir=$2; shift 2 ;;
    --render) render_args=$2; shift 2 ;;
    --checkpoint-every) checkpoint=$2; shift 2 ;;
    --retries) retries=$2; shift 2 ;;
    --hollow) hollow=$2; shift 2 ;;
    -h|--help) usage ;;
    *) sbatch_args+=("$1"); shift ;;
  esac
done
number() { [[ $2 =~ ^[0-9]+$ ]] && [ "$2" -gt 0 ] || { echo "submit.sh: $1 $2: expected a positive integer" >&2; exit 2; }; }
number --spp "$spp"
number --shards "$shards"
[ "$shards" -le "$spp" ] || { echo "submit.sh: --shards $shards: more shards than the $spp samples per pixel" >&2; exit 2; }
[ -f "$scene" ] || { echo "submit.sh: $scene: no such scene file" >&2; exit 2; }
[ -x "$hollow" ] || { echo "submit.sh: $hollow: not an executable hollow (give --hollow PATH)" >&2; exit 2; }
name=$(basename "${scene%.*}")
out_dir=${out_dir:-farm-$name}
mkdir -p "$out_dir/logs"
out_dir=$(cd "$out_dir" && pwd)
# Both jobs read the render from this file, so that arguments with spaces or commas survive sbatch.
env_file="$out_dir/job.env"
{
  printf 'HOLLOW=%q\n' "$(cd "$(dirname "$hollow")" && pwd)/$(basename "$hollow")"
  printf 'SCENE=%q\n' "$(cd "$(dirname "$scene")" && pwd)/$(basename "$scene")"
  printf 'NAME=%q\nSPP=%q\nSHARDS=%q\nOUT_DIR=%q\n' "$name" "$spp" "$shards" "$out_dir"
  printf 'RENDER_ARGS=%q\nCHECKPOINT=%q\nRETRIES=%q\n' "$render_args" "$checkpoint" "$retries"
} >"$env_file"
array=$(sbatch --parsable --array=0-$((shards - 1)) --output="$out_dir/logs/shard-%a.log" "${sbatch_args[@]}" \
  "$here/render_shard.sbatch" "$env_file")
array=${array%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$array" --kill-on-invalid-dep=yes \
  --output="$out_dir/logs/merge.log" "${sbatch_args[@]}" "$here/merge.sbatch" "$env_file")
merge=${merge%%;*}
echo "array job $array ($shards shards), merge job $merge; output in $out_dir"

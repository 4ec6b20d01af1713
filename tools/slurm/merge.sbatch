#!/usr/bin/env bash
#SBATCH --job-name=hollow-merge
# submit.sh's merge job, run once every shard has succeeded: adds the shards' films (hollow merge refuses
# missing or overlapping samples) and writes OUT_DIR/NAME.exr, .png and .film. Argument: job.env.
set -eu
. "${1:?usage: merge.sbatch JOB_ENV}"
shopt -s nullglob
films=("$OUT_DIR"/shard-*.film)
"$HOLLOW" merge "${films[@]}" --spp "$SPP" --out "$OUT_DIR/$NAME.exr" --out "$OUT_DIR/$NAME.png" \
  --film "$OUT_DIR/$NAME.film"

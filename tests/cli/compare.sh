#!/usr/bin/env bash
# compare.sh HOLLOW SCENE OUTDIR: `hollow compare` measures a render against a reference as the bench does:
# an image against itself is 0, the error falls as the samples grow, the halves' floor is taken off, and a
# reference of another size is refused naming both files.
set -eu
. "$(dirname "$0")/common.sh"
hollow=$1
scene=$2
out=$3
fresh_dir "$out"
render() { HOLLOW_CACHE_DIR="$out/cache" "$hollow" render "$scene" --backend cpu --sampler bsdf --quiet "$@" 2>>"$out/render.log"; }
render --res 16x16 --spp 256 --seed 7 --out "$out/ref.exr"
render --res 16x16 --spp 128 --seed 8 --out "$out/half-a.exr"
render --res 16x16 --spp 128 --seed 9 --out "$out/half-b.exr"
render --res 16x16 --spp 1 --out "$out/spp1.exr"
render --res 16x16 --spp 16 --out "$out/spp16.exr"
render --res 8x8 --spp 1 --out "$out/small.exr"
report=$("$hollow" compare "$out/ref.exr" "$out/spp1.exr" "$out/spp16.exr" --reference "$out/ref.exr" \
  --halves "$out/half-a.exr" "$out/half-b.exr")
echo "$report"
rel() { awk -v f="$1" '$1 == f":" {print $7}' <<<"$report" | tr -d ','; }
[ "$(rel "$out/ref.exr")" = "0" ] || fail "the reference against itself is not 0"
awk -v a="$(rel "$out/spp1.exr")" -v b="$(rel "$out/spp16.exr")" 'BEGIN { exit !(a > 4 * b && b > 0) }' ||
  fail "1 spp should be over 4x the relative MSE of 16 spp"
grep -q "noise floor 8-bit MSE" <<<"$report" || fail "no noise floor from the halves"
grep -q "against the truth" <<<"$report" || fail "no error against the truth"
if "$hollow" compare "$out/small.exr" --reference "$out/ref.exr" 2>"$out/err.txt"; then fail "a smaller image was accepted"; fi
grep -q "small.exr: size: 8x8, but .*ref.exr is 16x16" "$out/err.txt" || { cat "$out/err.txt"; fail "wrong message"; }
echo "ok"

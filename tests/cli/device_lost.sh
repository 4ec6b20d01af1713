#!/usr/bin/env bash
# device_lost.sh HOLLOW SCENE OUTDIR: a GPU render whose device is lost (injected before sample 6, after
# safety copies of the film at every sample) exits 4 naming the error, with the image and film of the 5
# samples read back before it; resumed to 10 samples its film equals an uninterrupted render's. Without
# safety copies it says that nothing was saved and writes no image.
set -u
. "$(dirname "$0")/common.sh"
hollow=$1
scene=$2
out=$3
fresh_dir "$out"
common=(render "$scene" --backend gpu --res 32x32 --max-depth 4 --seed 3 --quiet --validate)
HOLLOW_INJECT_DEVICE_LOST=6 "$hollow" "${common[@]}" --spp 10 --checkpoint-every 1e-9 --out "$out/lost.exr" \
  --film "$out/lost.film" 2>"$out/lost.log"
status=$?
[ "$status" -eq 4 ] || { cat "$out/lost.log"; fail "lost device: exit $status, expected 4"; }
grep -q "VK_ERROR_DEVICE_LOST\|device loss" "$out/lost.log" || { cat "$out/lost.log"; fail "error not named"; }
grep -q "hold the 5 samples" "$out/lost.log" || { cat "$out/lost.log"; fail "saved sample count not 5"; }
[ -s "$out/lost.exr" ] && [ -s "$out/lost.film" ] || fail "no image or film after the device loss"
"$hollow" "${common[@]}" --resume "$out/lost.film" --spp 10 --out "$out/resumed.exr" --film "$out/resumed.film" \
  2>"$out/resume.log" || { cat "$out/resume.log"; fail "resume failed"; }
"$hollow" "${common[@]}" --spp 10 --out "$out/whole.exr" --film "$out/whole.film" 2>/dev/null || fail "whole render failed"
cmp "$out/resumed.film" "$out/whole.film" || fail "resumed film differs from the uninterrupted one"
HOLLOW_INJECT_DEVICE_LOST=3 "$hollow" "${common[@]}" --spp 10 --checkpoint-every 0 --out "$out/none.exr" \
  2>"$out/none.log"
status=$?
[ "$status" -eq 4 ] || { cat "$out/none.log"; fail "lost device without copies: exit $status, expected 4"; }
grep -q "nothing written" "$out/none.log" || { cat "$out/none.log"; fail "no word that nothing was saved"; }
[ ! -e "$out/none.exr" ] || fail "an image of no samples was written"
echo "ok: device lost before sample 6 saved 5 samples, resumed to 10 = uninterrupted; without copies nothing written"

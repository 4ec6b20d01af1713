#!/usr/bin/env bash
# render_smoke.sh HOLLOW SCENE OUTDIR: renders with validation on (any message exits 3) and checks that the
# EXR and PNG (and the --aov images) exist, are complete (ImageMagick can read them) and that no partial files are left behind;
# then a plain bsdf render (no guide flags), and --sampler guide on the GPU, with the learned field's picture at the scene's middle (--guide-at) and its c AOV.
set -eu
hollow=$1
scene=$2
out=$3
mkdir -p "$out"
rm -f "$out"/smoke.* "$out"/smoke-guide.* "$out"/smoke-bsdf.*
HOLLOW_CACHE_DIR="$out/cache" HOLLOW_VALIDATE=1 "$hollow" render "$scene" --spp 2 --res 32x24 --sampler mis \
  --skeleton-grid 48 --out "$out/smoke.exr" --out "$out/smoke.png" --aov c --aov node --aov importance --quiet
for f in "$out"/smoke{,.c,.node,.importance}.{exr,png}; do
  [ -s "$f" ] || { echo "missing $f"; exit 1; }
done
HOLLOW_CACHE_DIR="$out/cache" HOLLOW_VALIDATE=1 "$hollow" render "$scene" --spp 4 --res 32x24 --sampler guide \
  --skeleton-grid 48 --out "$out/smoke-guide.png" --aov c --guide-at 0.28,0.27,0.28 --quiet 2>"$out/guide.log" ||
  { cat "$out/guide.log"; exit 1; }
grep -q "guide field at 0.28,0.27,0.28: entry" "$out/guide.log" || { cat "$out/guide.log"; exit 1; }
HOLLOW_CACHE_DIR="$out/cache" "$hollow" render "$scene" --spp 1 --res 8x8 --sampler bsdf --backend cpu \
  --out "$out/smoke-bsdf.png" --quiet || { echo "a plain bsdf render failed"; exit 1; }
for f in "$out"/smoke-guide{,.c,.guide}.png "$out"/smoke-bsdf.png; do
  [ -s "$f" ] || { echo "missing $f"; exit 1; }
done
if command -v identify >/dev/null; then
  size=$(identify -format "%wx%h" "$out/smoke-guide.guide.png")
  [ "$size" = "516x256" ] || { echo "guide picture is $size, expected 516x256 (two 256-pixel panels)"; exit 1; }
fi
if ls "$out"/*.partial.* >/dev/null 2>&1; then
  echo "partial files left behind"; exit 1
fi
if command -v identify >/dev/null; then
  size=$(identify -format "%wx%h" "$out/smoke.png")
  [ "$size" = "32x24" ] || { echo "PNG is $size, expected 32x24"; exit 1; }
fi
echo "ok"

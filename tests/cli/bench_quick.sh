#!/usr/bin/env bash
# bench_quick.sh HOLLOW OUTDIR: `hollow bench --quick` on two scenes with validation on, then checks that
# every output exists and parses (not the values): the CSVs have a row of numbers per checkpoint for all
# six samplers, the report has both tables and every scene, the images are readable PNGs.
set -eu
. "$(dirname "$0")/common.sh"
hollow=$1
out=$2
rm -rf "$out"
HOLLOW_CACHE_DIR="$out/cache" "$hollow" bench corridor-1 cornell-box --quick --out "$out" --validate
for scene in corridor-1 cornell-box; do
  csv="$out/$scene/convergence.csv"
  [ -s "$csv" ] || fail "missing $csv"
  head -1 "$csv" | grep -qx "scene,sampler,nee,c,s,samples,seconds,mse_8bit,relative_mse" || fail "$csv header"
  awk -F, -v scene="$scene" 'NR > 1 {
      if (NF != 9 || $1 != scene) { bad = 1 }
      for (i = 3; i <= 9; ++i) if ($i !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/ && !((i == 4 || i == 5) && $i == "auto")) bad = 1
      seen[$2] = 1 }
    END { exit bad || !("pt" in seen) || !("pt+nee" in seen) || !("skeleton" in seen) || !("mis" in seen) ||
                 !("mis+nee" in seen) || !("auto+nee" in seen) }' "$csv" || fail "$csv rows do not parse or miss a sampler"
  grep -q "^| $scene | mis+nee | [0-9]" "$out/report.md" || fail "report.md has no Table 1 row for $scene"
  grep -q "^| $scene | [0-9]*x[0-9]*x[0-9]* |" "$out/report.md" || fail "report.md has no Table 2 row for $scene"
  grep -q '"spp": 256' "$out/reference/$scene.json" || fail "reference record of $scene"
  for png in "$out/$scene/figure.png" "$out/$scene/convergence.png"; do
    [ -s "$png" ] || fail "missing $png"
    if command -v identify >/dev/null; then identify "$png" >/dev/null || fail "unreadable $png"; fi
  done
done
grep -q "## Table 1" "$out/report.md" && grep -q "## Table 2" "$out/report.md" || fail "report.md tables"
echo "ok"

#!/usr/bin/env bash
# interrupt_resume.sh HOLLOW SCENE OUTDIR: a CPU render interrupted by SIGINT writes its image and film and
# exits 130; resumed to N samples its film is byte-identical to an uninterrupted render of N samples; and
# two shards merged with `hollow merge` give the same image, byte for byte; overlapping and missing sample
# ranges are refused, and --allow-partial merges what exists.
set -u
. "$(dirname "$0")/common.sh"
hollow=$1
scene=$2
out=$3
fresh_dir "$out"
common=(render "$scene" --backend cpu --res 32x32 --max-depth 4 --seed 7 --quiet)
# The film's safety copies show that rendering has begun: interrupt only then, however loaded the machine
# (a fixed sleep once fired before the first sample on a busy one).
"$hollow" "${common[@]}" --spp 1000000 --out "$out/cut.exr" --film "$out/cut.film" --checkpoint-every 0.2 \
  2>"$out/cut.log" &
pid=$!
for _ in $(seq 600); do
  [ -s "$out/cut.film" ] && break
  kill -0 $pid 2>/dev/null || break
  sleep 0.1
done
[ -s "$out/cut.film" ] || { cat "$out/cut.log"; fail "no film copy within 60 s of starting the render"; }
sleep 0.5
kill -INT $pid
wait $pid
status=$?
[ "$status" -eq 130 ] || { cat "$out/cut.log"; fail "interrupted render exited $status, expected 130"; }
[ -s "$out/cut.exr" ] && [ -s "$out/cut.film" ] || fail "no image or film after the interrupt"
done_samples=$(sed -n 's/.*after \([0-9]*\) samples.*/\1/p' "$out/cut.log")
[ -n "$done_samples" ] && [ "$done_samples" -gt 0 ] || { cat "$out/cut.log"; fail "no samples before the interrupt"; }
n=$((done_samples + 3))
"$hollow" "${common[@]}" --resume "$out/cut.film" --spp $n --out "$out/resumed.exr" --film "$out/resumed.film" \
  2>/dev/null || fail "resume failed"
"$hollow" "${common[@]}" --spp $n --out "$out/whole.exr" --film "$out/whole.film" 2>/dev/null || fail "whole render failed"
cmp "$out/resumed.film" "$out/whole.film" || fail "resumed film differs from the uninterrupted one"
half=$((n / 2))
"$hollow" "${common[@]}" --samples 0:$half --out "$out/a.exr" --film "$out/a.film" 2>/dev/null || fail "shard a"
"$hollow" "${common[@]}" --samples $half:$n --out "$out/b.exr" --film "$out/b.film" 2>/dev/null || fail "shard b"
"$hollow" merge "$out/b.film" "$out/a.film" --out "$out/merged.exr" --film "$out/merged.film" 2>/dev/null || fail "merge"
cmp "$out/merged.exr" "$out/whole.exr" || fail "merged image differs from the uninterrupted one"
"$hollow" merge "$out/a.film" "$out/a.film" --out "$out/bad.exr" 2>"$out/overlap.log" && fail "overlapping shards merged"
grep -q "overlap" "$out/overlap.log" || { cat "$out/overlap.log"; fail "overlap not explained"; }
# A missing range is named and refused; --allow-partial merges what exists and says how much that is.
"$hollow" merge "$out/a.film" --spp $n --out "$out/part.exr" 2>"$out/missing.log" && fail "a shard short merged"
grep -q "samples $half to $((n - 1)) in no shard" "$out/missing.log" || { cat "$out/missing.log"; fail "missing range not named"; }
"$hollow" merge "$out/b.film" --out "$out/part.exr" 2>"$out/missing.log" && fail "shards without samples 0 to $((half - 1)) merged"
"$hollow" merge "$out/a.film" --spp $n --allow-partial --out "$out/part.exr" 2>"$out/partial.log" || fail "--allow-partial"
grep -q "$half of $n samples per pixel" "$out/partial.log" || { cat "$out/partial.log"; fail "partial merge did not say how many samples"; }
cmp "$out/part.exr" "$out/a.exr" || fail "the partial merge differs from its one shard's image"
echo "ok: interrupted after $done_samples samples, resumed to $n; shards 0:$half and $half:$n merged; all equal"

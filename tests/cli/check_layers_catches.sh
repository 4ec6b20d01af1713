#!/usr/bin/env bash
# check_layers_catches.sh CHECK_LAYERS DIR: the layering check must fail on a tree where the scene layer
# includes the skeleton layer, naming the file and line, and on an include that is not folder-qualified.
set -u
source "$(dirname "$0")/common.sh"
check=$1
dir=$2
fresh_dir "$dir"
mkdir -p "$dir/precompute/scene" "$dir/precompute/skeleton" "$dir/host/film"
printf '#pragma once\n#include "skeleton/thinning.h"\n' >"$dir/precompute/scene/scene.h"
printf '#pragma once\n#include "scene/scene.h"\n' >"$dir/precompute/skeleton/thinning.h"
printf '#include "film.h"\n' >"$dir/host/film/film.cpp"
out=$("$check" "$dir" 2>&1) && fail "an upward include passed the check: $out"
grep -q 'precompute/scene/scene.h:2: precompute/scene may not include skeleton/thinning.h' <<<"$out" || fail "no upward-include report: $out"
grep -q 'host/film/film.cpp:1: #include "film.h" is not folder-qualified' <<<"$out" || fail "no folder report: $out"
grep -q 'precompute/skeleton/thinning.h' <<<"$out" && fail "a downward include was reported: $out"
echo "ok: the check reports upward and unqualified includes, and only those"

#!/usr/bin/env bash
# Fails when a lower layer includes a higher one, or when an include is not folder-qualified.
# Usage: tools/check_layers.sh [ROOT]   (default: the repository this script is in)
# Each folder below may include only from the folders listed after it (quoted includes; <...> are
# system headers). The order is the pipeline's: shared headers, scene, skeleton, then the host's stack.
set -euo pipefail
root=${1:-"$(cd "$(dirname "$0")/.." && pwd)"}
declare -A allowed=(
  [shaders/shared]="shared"
  [shaders/lib]="shared lib"
  [shaders]="shared lib"
  [precompute/scene]="shared scene"
  [precompute/skeleton]="shared scene skeleton"
  [host/vk]="vk"
  [host/film]="shared scene skeleton film"
  [host/guide]="shared scene skeleton film guide"
  [host/cpu]="shared scene skeleton film guide cpu"
  [host/gpu]="shared scene skeleton vk film guide gpu spirv"
  [host/app]="shared scene skeleton vk film guide cpu gpu app spirv"
  [tools]="tools shared scene film"
)
# The layer of a file: the longest folder of `allowed` that holds it; tests may include any layer.
layer_of() {
  local dir=$1 best=""
  for l in "${!allowed[@]}"; do
    if [[ $dir == "$l" || $dir == "$l"/* ]] && ((${#l} > ${#best})); then best=$l; fi
  done
  echo "$best"
}
failures=0
report() {
  echo "$1:$2: $3" >&2
  failures=$((failures + 1))
}
while IFS= read -r -d '' file; do
  rel=${file#"$root"/}
  dir=$(dirname "$rel")
  layer=$(layer_of "$dir")
  [[ $rel == tests/* ]] && layer=tests
  [[ -z $layer ]] && continue
  while IFS=: read -r line include; do
    target=$(sed -E 's/.*#[[:space:]]*include[[:space:]]+"([^"]+)".*/\1/' <<<"$include")
    folder=${target%%/*}
    if [[ $target != */* ]]; then
      report "$rel" "$line" "#include \"$target\" is not folder-qualified (e.g. \"scene/scene.h\")"
    elif [[ $layer != tests && " ${allowed[$layer]} " != *" $folder "* ]]; then
      report "$rel" "$line" "$layer may not include $target (it may include: ${allowed[$layer]})"
    fi
  done < <(grep -nE '^[[:space:]]*#[[:space:]]*include[[:space:]]+"' "$file" || true)
done < <(find "$root/shaders" "$root/precompute" "$root/host" "$root/tools" "$root/tests" \
           -type f \( -name '*.h' -o -name '*.cpp' -o -name '*.comp' -o -name '*.glsl' \) -print0 2>/dev/null)
if ((failures)); then
  echo "check_layers: $failures include(s) break the layering" >&2
  exit 1
fi
echo "check_layers: every include points down the layers"

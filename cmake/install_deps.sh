#!/usr/bin/env bash
# Installs every Debian 12 package Hollow needs to build, test and benchmark. Run as root. With --farm
# also Slurm and munge, for tools/slurm and the farm test (CI passes it; on a workstation they would
# install daemons it may not want, and the farm test skips without them).
set -euo pipefail
farm=false
for arg in "$@"; do
  case $arg in
    --farm) farm=true ;;
    *) echo "install_deps.sh: unknown option $arg (only --farm)" >&2; exit 2 ;;
  esac
done
packages=(
  build-essential cmake ninja-build pkg-config
  mesa-vulkan-drivers libvulkan-dev vulkan-validationlayers vulkan-tools glslang-tools spirv-tools
  libglm-dev libtinygltf-dev libstb-dev nlohmann-json3-dev libopenexr-dev
  libembree-dev libtbb-dev libcli11-dev libgtest-dev
  gnuplot-nox imagemagick assimp-testmodels
)
if $farm; then
  packages+=(slurm-wlm munge)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages already installed"
  exit 0
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y --no-install-recommends "${missing[@]}"

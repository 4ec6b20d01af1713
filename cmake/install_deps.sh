#!/usr/bin/env bash
# Installs every Debian 12 package Hollow needs to build, test and benchmark (Slurm and munge for the
# farm test, tools/slurm). Run as root.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  mesa-vulkan-drivers libvulkan-dev vulkan-validationlayers vulkan-tools glslang-tools spirv-tools
  libglm-dev libtinygltf-dev libstb-dev nlohmann-json3-dev libopenexr-dev
  libembree-dev libtbb-dev libcli11-dev libgtest-dev
  gnuplot-nox imagemagick assimp-testmodels
  slurm-wlm munge
)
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

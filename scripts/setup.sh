#!/usr/bin/env bash
# Installs exactly the Debian 12 packages glim's build, tests and samples need.
# Idempotent: asks dpkg what is installed first and calls apt-get only for what is missing.
# Works as root without sudo, or as a user with sudo.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  clang libclang-rt-14-dev          # libFuzzer + sanitizer runtimes for the fuzz targets
  libglm-dev                        # maths
  libtinygltf-dev nlohmann-json3-dev libstb-dev   # glTF import/export (header-only)
  libdraco-dev                      # KHR_draco_mesh_compression
  libopenimageio-dev                # image I/O (PNG, EXR, HDR)
  libegl-dev libgles-dev libgl-dev libosmesa6-dev # headless GL contexts
  libegl-mesa0 libgl1-mesa-dri      # Mesa's llvmpipe driver behind EGL
  libgtest-dev libgmock-dev libbenchmark-dev      # tests and benchmarks
  libxml2-dev                       # tests parse the sweep report's SVG as XML
  libembree-dev                     # CPU ray tracing for the bake
  libeigen3-dev                     # least-squares fitting (skin)
  glslang-tools                     # validates every ESSL 1.00 / GLSL 330 shader
  libxxhash-dev                     # content keys of the distributed bake's work files
  slurm-wlm munge                   # the distributed bake's test on a one-node Slurm cluster
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Installs the Debian packages btfx builds and tests with; skips what is present.
# Idempotent: `apt-get update` runs only when something is missing; a held dpkg lock is waited for.
set -euo pipefail

packages=(
  cmake g++ pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-tools vulkan-validationlayers
  glslang-tools spirv-tools
  libglfw3-dev libglm-dev libopenmesh-dev libopencv-dev libopenexr-dev
  doctest-dev libeigen3-dev nlohmann-json3-dev libcli11-dev libtbb-dev
  xvfb
  libtinygltf-dev # glTF 2.0 meshes in scenes (scene/gltf_mesh.cpp)
  zlib1g-dev # CRC-32 of the file formats (format/crc32.cpp)
  libzstd-dev # zstd-coded factor blocks of compressed models (btfx compress --zstd, format/model_format.cpp)
  libopenmpi-dev openmpi-bin # mpirun -np N btfx compress (cluster/): polygons split across ranks
  clang-14 libfuzzer-14-dev # scripts/fuzz.sh only (fuzz/): libFuzzer targets with ASan + UBSan
  ccache # compiler cache: a build of files compiled before (a CI run after another) takes them from it
  gnuplot-nox # btfx bench report (bench/report_plots.cpp): the plots, drawn by gnuplot from the report's CSV files
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get -o DPkg::Lock::Timeout=300 update -q
$sudo apt-get -o DPkg::Lock::Timeout=300 install -y -q --no-install-recommends "${missing[@]}"
echo "setup: done"

#!/usr/bin/env bash
# Installs the Debian packages lanevm builds with, skipping those already present.
# A fresh machine has empty package lists, so `apt-get update` runs before any install.
# Mesa (llvmpipe) with EGL and GLES headers is in the base set: the
# rasterizer's test draws the demo scene on it too and compares.
# `--bench` adds what make bench uses besides: python3 and gnuplot for the report.
# `--arm64` adds what make test-arm64 uses: the AArch64 cross compiler and
# qemu-user.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  glslang-dev glslang-tools spirv-tools spirv-headers
  libglm-dev libbenchmark-dev libgtest-dev libgmock-dev
  nlohmann-json3-dev libcli11-dev libpng-dev
  libegl-dev libgles-dev libgl1-mesa-dri
  clang libclang-rt-14-dev   # libFuzzer, for make fuzz
)
if [ "${1:-}" = "--bench" ]; then
  packages+=(python3 gnuplot-nox)
fi
if [ "${1:-}" = "--arm64" ]; then
  packages+=(g++-aarch64-linux-gnu qemu-user)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

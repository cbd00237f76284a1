#!/usr/bin/env bash
# Installs every Debian 12 package bhadyn needs to build, test and render, by explicit name.
# Idempotent: when everything is installed it only checks (about a second) and exits.
# Run as root (or with sudo) on Debian 12 "bookworm".
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git clang-format
  # numerics: Eigen, SuiteSparse (CHOLMOD), Spectra
  libeigen3-dev libsuitesparse-dev libspectra-dev
  # LAPACK through its C interface (the forced solver's complex banded LU, zgbtrf / zgbtrs)
  liblapacke-dev
  # file formats and CLI
  nlohmann-json3-dev libcli11-dev
  # time-domain output (bhadyn simulate): HDF5
  libhdf5-dev
  # WITSML import (XML)
  libpugixml-dev
  # design sweeps across machines (mpirun -np N bhadyn sweep): OpenMPI
  libopenmpi-dev openmpi-bin
  # rendering and GUI: OSMesa, OpenGL (+ Mesa's software DRI driver for the Xvfb window tests),
  # GLFW, Dear ImGui (+ stb for PNG), assimp, fonts
  libosmesa6-dev libgl-dev libgl1-mesa-dri libglfw3-dev libimgui-dev libstb-dev libassimp-dev
  fonts-dejavu-core
  # bhadyn report: cairo draws the PDF report (PDF surface, text in DejaVu Sans); nettle hashes the
  # case file (SHA-256 on the cover) and base64-encodes the HTML report's inline images
  libcairo2-dev nettle-dev
  # report tests: pdftotext / pdftoppm read the PDF back, headless Chromium renders the HTML
  poppler-utils chromium
  # tests: GoogleTest, a virtual X server for the windowed GUI test, xdotool to click in it
  libgtest-dev libgmock-dev xvfb xauth xdotool
  # independent FE cross-check (CalculiX)
  calculix-ccx
  # faster rebuilds
  ccache
  # reliability: clang + libFuzzer and sanitizer runtimes
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-debian: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup-debian: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup-debian: done"

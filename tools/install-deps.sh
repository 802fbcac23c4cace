#!/usr/bin/env bash
# Installs the Debian packages tsun needs, only those missing. Idempotent; prints nothing
# when everything is there. Usage: tools/install-deps.sh [extra packages...]
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libopenimageio-dev openimageio-tools libopenexr-dev
  libopencolorio-dev opencolorio-tools
  libosd-dev libopenmesh-dev libtbb-dev
  libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev libtiff-dev libtinygltf-dev
  libisal-dev libdeflate-dev zlib1g-dev  # the EXR's zip blocks (src/tsun/output/zip_deflate.h)
  libgtest-dev libgmock-dev libbenchmark-dev
  fonts-dejavu-core  # labels on the contact sheets (tools/contact-sheet.sh)
  blender python3-numpy  # the DCC tests run Blender headless; its glTF exporter needs numpy
  slurmctld slurmd slurm-client munge procps  # the farm test runs a one-node Slurm (and pkill)
  "$@"
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "tsun: installing missing packages: ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
$sudo env DEBIAN_FRONTEND=noninteractive apt-get update -q
$sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"

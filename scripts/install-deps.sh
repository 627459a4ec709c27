#!/usr/bin/env bash
# Installs the Debian 12 packages gravelsph needs, if any is missing (run as root, or with sudo).
set -euo pipefail
packages=(cmake make g++ pkg-config libeigen3-dev libsuitesparse-dev libpetsc-real-dev libhdf5-dev libgtest-dev
          libtomlplusplus-dev libcli11-dev libfmt-dev python3-matplotlib python3-h5py python3-numpy python3-pandas)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "installing: ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

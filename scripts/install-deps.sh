#!/usr/bin/env bash
# Installs the Debian 12 packages the build needs, only those that are missing.
# Runs apt-get as root (directly, or through sudo when not root).
set -euo pipefail

# libopenmpi-dev and openmpi-bin: planner-mpi and its tests (optional for the build,
# which makes planner-mpi a stub that says MPI is missing without them).
packages=(build-essential cmake bison flex nlohmann-json3-dev libgtest-dev libcli11-dev libxxhash-dev librsvg2-bin jq
  libopenmpi-dev openmpi-bin)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "installing: ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Installs the Debian 12 packages rainslide needs, only those missing (apt-get as root or sudo).
set -euo pipefail
packages=(build-essential cmake pkg-config libeigen3-dev liblua5.4-dev libncurses-dev catch2
          libgnuplot-iostream-dev libboost-iostreams-dev libboost-filesystem-dev gnuplot-nox
          libcli11-dev nlohmann-json3-dev tmux parallel python3)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "rainslide: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
# gnuplot-nox in the same install as libgnuplot-iostream-dev keeps Qt out.
$sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
$sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null

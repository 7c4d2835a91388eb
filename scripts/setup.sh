#!/usr/bin/env bash
# Installs every Debian package SAND needs. Idempotent: safe to rerun.
set -euo pipefail
PKGS=(build-essential cmake pkg-config
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev
  liblua5.4-dev libeigen3-dev catch2 libcli11-dev
  xvfb xauth imagemagick)
# scripts/peers.sh also runs LAMMPS side by side (issue #8's benchmark).
[ "${SAND_PEERS:-}" = "1" ] && PKGS+=(lammps)
# scripts/check-format.sh (CI) checks the sources against .clang-format.
[ "${SAND_FORMAT:-}" = "1" ] && PKGS+=(clang-format)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PKGS[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO=sudo
echo "setup: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# SAND and LAMMPS side by side on the identical settled pile (bench/peers/bench_peers.cpp):
# installs what SAND needs plus the Debian package `lammps`, builds, and prints both codes'
# throughputs, the ratio, and their final kinetic energies and contact counts.
# Usage: scripts/peers.sh [N=40000] [steps=10000]      (writes the LAMMPS input to out/peers)
set -euo pipefail
cd "$(dirname "$0")/.."
SAND_PEERS=1 scripts/setup.sh
scripts/build.sh
mkdir -p out/peers
cd out/peers
exec ../../build/bench/bench_peers "${1:-40000}" "${2:-10000}" --dir lammps

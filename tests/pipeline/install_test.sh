#!/usr/bin/env bash
# The installed toolkit: `cmake --install` of this build, then a vehicle of one's own built in
# a separate project with find_package(Bumpwave) and bumpwave_add_vehicle from a model file
# alone (no C++, nothing of this tree), run to its static equilibrium: the tyre carries the
# whole weight and the suspension the sprung weight, (m_s + m_u) g and m_s g.
# Usage: install_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source=${1:?usage: install_test.sh SOURCE_DIR BUILD_DIR}
build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cmake --install "$build" --prefix "$work/prefix" >/dev/null
for program in mbsgen soilfe fl6-sim; do
  grep -q '^\.TH "'"${program^^}"'" 1' "$work/prefix/share/man/man1/$program.1" ||
    fail "no man page for $program"
done
mkdir -p "$work/project"
# A heavier quarter car under another name: 600 kg on 80 kg.
sed -e 's/^model quarter_car .*/model my_corner "A corner of my vehicle"/' \
  -e 's/^param m_s = 400 /param m_s = 600 /' -e 's/^param m_u = 50 /param m_u = 80 /' \
  "$source/models/quarter_car.mbs" >"$work/project/my_corner.mbs"
cat >"$work/project/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(my_vehicle LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(Bumpwave 0.7 REQUIRED)
bumpwave_add_vehicle(NAME corner MODEL my_corner.mbs)
CMAKE
cmake -S "$work/project" -B "$work/project/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
  >"$work/configure.log" 2>&1 || fail "configure: $(tail -20 "$work/configure.log")"
cmake --build "$work/project/build" >"$work/build.log" 2>&1 || fail "build: $(tail -30 "$work/build.log")"
"$work/project/build/corner-sim" --version | grep -q "Bumpwave" || fail "corner-sim --version"
"$work/project/build/corner-sim" --statics >"$work/statics"
awk '$1 == "tyre" {t = $2} $1 == "suspension" {s = $2}
     END {exit !(t > 0 && (t - 680 * 9.81) ^ 2 < 1e-4 && (s - 600 * 9.81) ^ 2 < 1e-4)}' \
  "$work/statics" || fail "statics: $(cat "$work/statics")"
echo "install: a vehicle built against the installed toolkit stands on its tyre ($(awk '$1 == "tyre" {print $2}' "$work/statics") N)"

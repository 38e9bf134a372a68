#!/usr/bin/env bash
# Every model mbsgen accepts must give C++ that compiles warning-free. A corpus of edge cases:
# names one step from a reserved one (Int, NaN, inf, t_s, M_s, L1), backslashes and UTF-8 in
# units and descriptions (a trailing backslash would continue a // comment onto the next line),
# numbers near a double's limits, and each model of the project's own reserved-name list
# refused (exit 1, nothing written).
# Usage: compile_corpus.sh MBSGEN CXX RUNTIME_INCLUDE EIGEN_INCLUDE
set -euo pipefail
mbsgen=${1:?usage: compile_corpus.sh MBSGEN CXX RUNTIME_INCLUDE EIGEN_INCLUDE}
cxx=$2 runtime=$3 eigen=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

accepted() {  # NAME TEXT: generated, then compiled with the project's warnings as errors
  printf '%s' "$2" >"$work/$1.mbs"
  "$mbsgen" "$work/$1.mbs" --out "$work/$1" >/dev/null || fail "$1: refused"
  "$cxx" -std=c++20 -Wall -Wextra -Werror -fsyntax-only -I"$runtime" -I"$eigen" \
    "$work/$1/$1_model.cpp" || fail "$1: generated code does not compile"
}

accepted near_misses 'model near_misses "names next to reserved ones"
param Int = 1 [m] "a length with a backslash \\ inside and at the end\"
param NaN = 2 [kg\] "unit with a backslash"
param inf = 3 [m] "description ending in a backslash \"
param t_s = 1.7976931348623157e308 "largest double"
param M_s = 4.9e-324 "smallest denormal"
param L1 = 1e-300
param e = 2.718281828459045 [kg·m²] "e is a name here — not a constant (µ, ß, °)"
param Linux = 1 "trailing spaces and a backslash \   "
coord q free "a coordinate \"
body EI parent ground
  transform Tdisp(Int*sin(q), NaN*L1, inf) * Trotz(q*t_s*M_s*e*Linux)
  mass Int
  inertia NaN, NaN, inf
  point tip Tdisp(0, 0, -Int)
end
'
# Refused: exit 1, a message with file:line:col, nothing written.
for name in int mutable constexpr nullptr true goto typename M_PI INFINITY NAN NULL EOF errno \
  HUGE_VAL and_eq co_await char8_t assert stdin offsetof INT_MAX evaluate parameters; do
  printf 'model m\nparam %s = 1\ncoord q free\nbody b parent ground\n  transform Trotz(q)\nend\n' \
    "$name" >"$work/r.mbs"
  if "$mbsgen" "$work/r.mbs" --out "$work/r" 2>"$work/err"; then fail "param $name accepted"; fi
  grep -q "r.mbs:2:7: error: '$name' cannot name a parameter" "$work/err" ||
    fail "param $name: $(cat "$work/err")"
  [[ ! -e "$work/r" ]] || fail "param $name: output written"
done
echo "corpus: compiled and refused as expected"

# Sourced by tools/predict: read_scenario FILE sets predict's variables from a scenario file
# (docs/scenario-format.md), naming the field and its valid values on any error. Uses jq.
# shellcheck shell=bash

scenario_fail() { echo "predict: $scenario: $*" >&2; exit 2; }

# The JSON value at PATH (a jq path such as .soil.fmax), or empty when absent.
scenario_value() { jq -c "$1 // empty" "$scenario"; }

# Fields of the object at PATH must be among the names given.
scenario_fields() {
  local path=$1
  shift
  local allowed
  allowed=$(printf '"%s",' "$@")
  local unknown
  unknown=$(jq -r "($path // {}) | if type == \"object\" then keys[] | select(IN(${allowed%,}) | not) else \"(not an object)\" end" "$scenario")
  local where=${path#.}
  [ -z "$unknown" ] || scenario_fail "${where:-top level}: unknown field '$(head -1 <<<"$unknown")' (expected one of: $*)"
}

# A number at PATH, or empty; NAME is predict's variable.
scenario_number() {
  local v
  v=$(scenario_value "$1")
  [ -z "$v" ] || [[ $v =~ ^-?[0-9.eE+-]+$ ]] || scenario_fail "${1#.}: must be a number, got $v"
  printf '%s' "$v"
}

read_scenario() {
  scenario=$1
  command -v jq >/dev/null || { echo "predict: jq is needed to read scenario files (tools/setup installs it)" >&2; exit 2; }
  [ -f "$scenario" ] || { echo "predict: $scenario: no such scenario file" >&2; exit 2; }
  local error
  error=$(jq empty "$scenario" 2>&1) || scenario_fail "not valid JSON: ${error#jq: error (at *): }"
  [ "$(jq -r type "$scenario")" = object ] || scenario_fail "must be a JSON object"
  scenario_fields . vehicle speed_kmh road site receivers soil description study
  local v
  v=$(jq -r '.vehicle // empty' "$scenario"); [ -z "$v" ] || vehicle=$v  # predict checks it
  v=$(scenario_number .speed_kmh); [ -z "$v" ] || speed=$v
  scenario_fields .road bump shape height receivers_x
  v=$(jq -r '.road.bump // empty' "$scenario"); [ -z "$v" ] || bump=$v
  v=$(jq -r '.road.shape // empty' "$scenario"); [ -z "$v" ] || shape=$v
  v=$(scenario_number .road.height); [ -z "$v" ] || height=$v
  v=$(scenario_number .road.receivers_x); [ -z "$v" ] || receivers_x=$v
  scenario_fields .soil fmax radius duration centre coarsening_depth
  v=$(scenario_number .soil.fmax); [ -z "$v" ] || fmax=$v
  v=$(scenario_number .soil.radius); [ -z "$v" ] || radius=$v
  v=$(scenario_number .soil.duration); [ -z "$v" ] || duration=$v
  v=$(scenario_number .soil.centre); [ -z "$v" ] || centre=$v
  v=$(scenario_number .soil.coarsening_depth); [ -z "$v" ] || coarsening=$v
  # The site and the receivers in soilfe's own format (docs/soil-run-format.md), which soilfe
  # checks field by field; their description for the report.
  if [ -n "$(scenario_value .site)" ]; then
    [ "$(jq -r '.site | type' "$scenario")" = object ] || scenario_fail "site: must be an object (layers, halfspace)"
    site=scenario
    site_json=$(jq -c '.site' "$scenario")
    site_json=${site_json#\{}
    site_json=${site_json%\}}
    site_text=$(jq -r 'def m: "c_s \(.cs) m/s (nu \(.nu * 1000 | round / 1000), rho \(.rho), damping \(.damping * 1000 | round / 10) %)";
      .site | ((.layers // []) | map("\(.thickness) m of " + m) | join(" over ")) as $l
      | (.halfspace | "a half-space of " + m) as $h
      | if $l == "" then $h else $l + " over " + $h end' "$scenario" 2>/dev/null) ||
      scenario_fail "site: needs a halfspace with cs, nu, rho, damping"
  fi
  if [ -n "$(scenario_value .receivers)" ]; then
    receivers_json=$(jq -c '.receivers' "$scenario")
  fi
}

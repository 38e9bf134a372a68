# Sourced by the sw4 comparisons' run.sh (tools/bench/sw4_block, sw4_embankment): builds sw4 from
# a snapshot of its repository (SW4_GIT names its git directory, e.g. the workplace's
# `fetch github:geodynamics/sw4`) into ./build-sw4 unless built there; sets SW4 to its binary.
# Also the comparisons' work directory: sw4_workspace HERE ROOT copies the comparison's and the
# common Python files and its soilfe run files there and enters it.
sw4_workspace() {
  mkdir -p "$2/soilfe" "$2/sw4runs"
  cp "$1"/*.py "$1"/../sw4_common/*.py "$2/" && cp "$1"/soilfe/*.json "$2/soilfe/"
  cd "$2"
}

find_sw4() {
  SW4=$(ls "$PWD/build-sw4/bin/sw4" 2>/dev/null || ls "$PWD/build-sw4/sw4")
}

build_sw4() {
  if [ ! -x build-sw4/sw4 ] && [ ! -x build-sw4/bin/sw4 ]; then
    local G=${SW4_GIT:-/work/.mirror/geodynamics+sw4/repo}
    mkdir -p sw4 build-sw4
    git --git-dir="$G" archive HEAD src CMakeLists.txt configs wave.txt >/tmp/sw4src.$$.tar || true
    tar -x -C sw4 -f /tmp/sw4src.$$.tar
    rm -f /tmp/sw4src.$$.tar
    (cd build-sw4 && cmake ../sw4 -DCMAKE_BUILD_TYPE=Release >cmake.log && make -j2 >make.log)
  fi
  find_sw4
}

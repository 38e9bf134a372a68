# How the tools start soilfe (sourced by tools/predict and tools/study): as one MPI process
# per core, one thread each, when mpirun is there; on the reference case that stepped 1.4x
# faster than one process with a thread per core (docs/benchmarks.md: the threads meet at
# several barriers a step, the processes at one exchange). BUMPWAVE_SOIL_PROCESSES=N chooses
# (1: one process, its threads on every core).
# soil_launcher BUILD_DIR: sets the array `soilfe` to the command.
soil_launcher() {
  local processes=${BUMPWAVE_SOIL_PROCESSES:-$(nproc)}
  [[ $processes =~ ^[1-9][0-9]*$ ]] ||
    { echo "BUMPWAVE_SOIL_PROCESSES must be a whole number of processes, got '$processes'" >&2; exit 2; }
  soilfe=("$1/soil/soilfe")
  if [ "$processes" -gt 1 ] && command -v mpirun >/dev/null; then
    local as_root=()
    [ "$(id -u)" != 0 ] || as_root=(--allow-run-as-root)
    soilfe=(mpirun "${as_root[@]}" --oversubscribe -np "$processes" -x OMP_NUM_THREADS=1 "$1/soil/soilfe")
  fi
}

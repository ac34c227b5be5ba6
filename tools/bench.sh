#!/usr/bin/env bash
# The benchmark: renders the suite of bench/scenes at a ladder of sample
# counts with imaginc --jit and the compiled executables, measures time,
# memory and error against converged references (RMSE, relMSE, FLIP), races
# POV-Ray when it is installed, and writes bench/RESULTS.md with its plots.
#
#   tools/bench.sh                 the whole benchmark (writes bench/RESULTS.md)
#   tools/bench.sh --smoke         the smallest sizes of everything (the CTest test)
#   tools/bench.sh --help          every option (scenes, sizes, ladder, threads...)
#
# Builds what it needs first (imaginc, imgcompare) in ./build (override with BUILD_DIR).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
# A --build-dir given on the command line wins (and is passed on once).
build_arg=(--build-dir "$build")
args=("$@")
for ((i = 0; i < ${#args[@]}; i++)); do
  if [ "${args[i]}" = "--build-dir" ] && [ $((i + 1)) -lt ${#args[@]} ]; then
    build="${args[i + 1]}"
    build_arg=()
  fi
done
jobs="${JOBS:-$(nproc)}"
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
ninja -C "$build" -j "$jobs" imaginc imgcompare
results=()
case " $* " in
  *" --smoke "*|*" --help "*|*" -h "*|*" --results-md "*) ;;
  *) results=(--results-md "$root/bench/RESULTS.md") ;;
esac
exec python3 "$root/bench/run_bench.py" "${build_arg[@]}" "${results[@]}" "$@"

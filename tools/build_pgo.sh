#!/usr/bin/env bash
# A profile-guided build of gap8sim (GCC's -fprofile-generate / -fprofile-use): the simulator is
# built instrumented, runs a training set of GAP8 programs, and is built again with the profile
# those runs left, which lays out and inlines its hot paths by what they did. The simulated results
# are those of the plain release build (checked at the end, program by program); only the host's
# work changes (docs/performance.md gives the figures).
#
#   tools/build_pgo.sh [BUILD_DIR] [RELEASE_DIR]
# Defaults: build/pgo, and build/release, whose GAP8 programs (workloads/) train the profile and
# whose gap8sim the result is checked against: build it first (`cmake --preset release && cmake
# --build --preset release`). Leaves BUILD_DIR/gap8sim and BUILD_DIR/tools/bench/gap8sim-bench.
#
# Each run trains afresh, on the sources as they are: run it again after changing them.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/pgo}
rel=${2:-build/release}
[ -x "$rel/gap8sim" ] || { echo "build_pgo: no $rel/gap8sim: build the release preset first" >&2; exit 66; }
# The training set: the benchmark suite's programs (FC, 8 contending cores, cluster DMA) and the
# PULP-Dronet frame, each with the cycle limit its benchmark uses (0: run to its end), then shorter
# runs of the traced loop (a cycle window: every instruction is stepped with the tracer), of a trace
# gated by a PC range (superblocks outside it) and of the function profile: a program, its limit,
# gap8sim's options.
training=(
  "bench/fc_compute.elf 20000000"
  "bench/cl_compute.elf 600000"
  "bench/cl_dma.elf 0"
  "dronet/dronet.elf 0"
  "bench/cl_compute.elf 100000 --trace /dev/null --trace-cycles 0:1"
  "bench/cl_compute.elf 100000 --trace /dev/null --trace-pc 0:4"
  "bench/cl_dma.elf 0 --profile-functions=5"
)
for t in "${training[@]}"; do
  set -- $t
  [ -f "$rel/workloads/$1" ] || { echo "build_pgo: no $rel/workloads/$1 (the release build makes it)" >&2; exit 66; }
done
profile=$(realpath -m "$out/profile")
configure() {
  cmake -S . -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=Release -DGAP8SIM_BUILD_TESTS=OFF \
    -DGAP8SIM_BUILD_WORKLOADS=OFF "-DCMAKE_CXX_FLAGS=$1" >/dev/null
}
run_each() {  # run_each GAP8SIM: the summary of each training program, one after the other
  for t in "${training[@]}"; do
    set -- $t
    local limit=()
    [ "$2" -ne 0 ] && limit=(--max-cycles "$2")
    # Exit 124 is the cycle limit asked for; anything else but 0 is an error.
    local summary rc=0
    local elf=$1
    shift 2
    summary=$("$GAP8SIM" --summary "${limit[@]}" "$@" "$rel/workloads/$elf" 2>/dev/null) || rc=$?
    [ "$rc" -eq 0 ] || [ "$rc" -eq 124 ] || { echo "build_pgo: $GAP8SIM failed on $elf (exit $rc)" >&2; return 1; }
    grep -v '^host time' <<<"$summary"
  done
}

echo "build_pgo: 1/3 the instrumented build ($out)"
rm -rf "$profile"
configure "-fprofile-generate=$profile -fprofile-update=single"
cmake --build "$out" -j2 --target gap8sim
echo "build_pgo: 2/3 training runs"
GAP8SIM=$out/gap8sim run_each >/dev/null
echo "build_pgo: 3/3 the build with the profile"
configure "-fprofile-use=$profile -fprofile-partial-training -Wno-missing-profile"
cmake --build "$out" -j2 --target gap8sim gap8sim-bench
# The same simulated results as the plain build, program by program (the host time aside); a run
# that fails ends the script here.
expected=$(GAP8SIM=$rel/gap8sim run_each)
got=$(GAP8SIM=$out/gap8sim run_each)
if [ "$got" != "$expected" ]; then
  echo "build_pgo: $out/gap8sim does not give the summaries of $rel/gap8sim" >&2
  exit 1
fi
echo "build_pgo: $out/gap8sim (the same summaries as $rel/gap8sim on the training programs)"

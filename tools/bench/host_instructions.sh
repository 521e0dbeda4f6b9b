#!/usr/bin/env bash
# Host instructions per simulated instruction, counted by valgrind's callgrind (repeatable, unlike
# wall time): runs gap8sim on a program for a bounded number of FC cycles and divides the host
# instruction count by the simulated instructions that gap8sim reports. Start-up is included.
#
#   tools/bench/host_instructions.sh [GAP8SIM] [PROGRAM.elf] [FC_CYCLES] [GAP8SIM OPTIONS...]
# Defaults: build/release/gap8sim, build/release/workloads/bench/cl_compute.elf, 600000. Options
# after the three are passed to gap8sim beside --summary (the cost of --timeline FILE, --power-csv
# FILE, --profile-functions=20, ...).
set -euo pipefail
sim=${1:-build/release/gap8sim}
elf=${2:-build/release/workloads/bench/cl_compute.elf}
cycles=${3:-600000}
shift $(( $# < 3 ? $# : 3 ))
command -v valgrind >/dev/null || { echo "host_instructions: valgrind is not installed" >&2; exit 69; }
out=$(mktemp)
trap 'rm -f "$out" "$out.cg"' EXIT
# Exit 124 is the cycle limit we asked for; anything else but 0 is an error.
set +e
valgrind --tool=callgrind --callgrind-out-file="$out.cg" "$sim" --summary --max-cycles "$cycles" "$@" \
  "$elf" >"$out" 2>"$out.err"
rc=$?
set -e
if [ "$rc" -ne 0 ] && [ "$rc" -ne 124 ]; then cat "$out.err" >&2; rm -f "$out.err"; exit "$rc"; fi
host=$(sed -n 's/.*refs: *//p' "$out.err" | tr -d ',')
rm -f "$out.err"
sim_insns=$(sed -n 's/^instructions *\([0-9]*\).*/\1/p' "$out")
[ -n "$host" ] && [ -n "$sim_insns" ] && [ "$sim_insns" -gt 0 ] ||
  { echo "host_instructions: could not read the counts" >&2; exit 70; }
awk -v h="$host" -v s="$sim_insns" -v e="$elf" -v c="$cycles" 'BEGIN {
  printf "%s (%s FC cycles): %.0f host instructions / %.0f simulated = %.1f per simulated instruction\n",
         e, c, h, s, h / s }'

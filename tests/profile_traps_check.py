#!/usr/bin/env python3
"""Runs gap8sim --profile-functions on workloads/tests/sdk_irq.elf, whose FC takes four interrupts
through vector slots that jump to its handlers (sdk_isr, sdk_isr_b; each returns with mret), and
checks the function profile: each trap is entered as a frame of the vector table's, the jump to
sdk_isr is a tail call inside it, and mret closes them, so the handlers' inclusive cycles are
their own and not the rest of the run.  usage: profile_traps_check.py GAP8SIM ELF OUTDIR"""
import json, os, subprocess, sys

sim, elf, out = sys.argv[1:4]
os.makedirs(out, exist_ok=True)
rj = os.path.join(out, "report.json")
p = subprocess.run([sim, "--report-json", rj, "--profile-functions=40", elf], capture_output=True, text=True)
assert p.returncode == 0, p.stderr
r = json.load(open(rj))
fc = {f["name"]: f for f in r["functions"] if f["core"] == "FC"}
total = r["total"]["fc_cycles"]
errors = []
def check(cond, what):
    if not cond: errors.append(what)

vec, isr = fc.get("__gap8_vectors"), fc.get("sdk_isr")
check(vec is not None and vec["calls"] == 4, f"__gap8_vectors: one frame per interrupt, 4 ({vec})")
check(isr is not None and isr["calls"] == 2, f"sdk_isr: entered by 2 of the vector slots ({isr})")
for name in ("__gap8_vectors", "sdk_isr", "sdk_irq"):
    f = fc.get(name)
    check(f is not None and f["exclusive_cycles"] <= f["inclusive_cycles"] < total // 4,
          f"{name}: inclusive cycles are the handler's own ({f}, run {total})")
check(fc["main"]["inclusive_cycles"] < total and fc["main"]["calls"] == 1, f"main's frame closed ({fc['main']})")
check(sum(f["exclusive_cycles"] for f in fc.values()) == total, "FC functions' exclusive cycles != FC cycles")
if errors:
    print("\n".join(errors))
    sys.exit(1)
print(f"trap frames OK ({vec['calls']} traps)")

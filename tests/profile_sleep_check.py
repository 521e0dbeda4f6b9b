#!/usr/bin/env python3
"""profile_sleep_check.py SIM OUTDIR ELF... - the timeline's sleep periods against the report: for
each program and each core, the "sleep" events of the core's track follow each other without
overlapping, none is empty, two that touch are one, and together they last exactly the cycles the
report counts as sleep and DMA wait (at the core's clock, --report-json's configuration)."""
import json, os, subprocess, sys

sim, out, elfs = sys.argv[1], sys.argv[2], sys.argv[3:]
os.makedirs(out, exist_ok=True)
errors = []
for elf in elfs:
    name = os.path.splitext(os.path.basename(elf))[0]
    tl, rj = os.path.join(out, name + ".timeline.json"), os.path.join(out, name + ".report.json")
    p = subprocess.run([sim, "--timeline", tl, "--report-json", rj, elf], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{elf}: exit {p.returncode}\n{p.stderr}")
    events = json.load(open(tl))["traceEvents"]
    report = json.load(open(rj))
    mhz = {"fc": report["configuration"]["fc_mhz"], "cl": report["configuration"]["cl_mhz"]}
    tracks = {e["tid"]: e["args"]["name"] for e in events if e.get("ph") == "M" and e.get("name") == "thread_name"}
    cores = {c["core"]: c for c in report["cores"]}
    periods = 0
    for tid, core in tracks.items():
        if core not in cores:
            continue  # a DMA engine's track
        sleeps = sorted((e["ts"], e["ts"] + e["dur"]) for e in events if e.get("cat") == "sleep" and e["tid"] == tid)
        periods += len(sleeps)
        for (a0, a1), (b0, b1) in zip(sleeps, sleeps[1:]):
            if b0 <= a1 + 1e-9:
                errors.append(f"{name} {core}: sleep periods [{a0}, {a1}) and [{b0}, {b1}) overlap or touch")
                break
        if any(d <= 0 for d in (e1 - e0 for e0, e1 in sleeps)):
            errors.append(f"{name} {core}: an empty sleep period")
        clock = mhz["fc"] if core == "FC" else mhz["cl"]
        cycles = sum(e1 - e0 for e0, e1 in sleeps) * clock
        want = cores[core]["stalls"]["sleep"] + cores[core]["stalls"]["dma_wait"]
        if abs(cycles - want) > 1e-6 * max(1, want) + 1e-3:
            errors.append(f"{name} {core}: sleep periods last {cycles:.3f} cycles, the report counts {want}")
    if periods == 0:
        errors.append(f"{name}: no sleep period at all")

if errors:
    sys.exit("\n".join(errors))
print(f"PASS: the sleep periods of {len(elfs)} programs add up to their reports")

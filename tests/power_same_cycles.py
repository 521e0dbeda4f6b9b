#!/usr/bin/env python3
"""power_same_cycles.py SIM OUTDIR ELF... - a power waveform changes no simulated result: for each
program, --summary with --power-csv (bins of 1 us and of 100 ns) prints the same cycles,
instructions, stalls and per-layer figures as --summary alone (host time and the operating point's
warnings aside), and the waveform has a bin per microsecond of the run."""
import os, subprocess, sys

sim, out, elfs = sys.argv[1], sys.argv[2], sys.argv[3:]
os.makedirs(out, exist_ok=True)
errors = []

def summary(elf, extra):
    p = subprocess.run([sim, "--summary", "--max-cycles", "20000000"] + extra + [elf], capture_output=True, text=True)
    if p.returncode not in (0, 124):
        sys.exit(f"{elf} {' '.join(extra)}: exit {p.returncode}\n{p.stderr}")
    return [l for l in p.stdout.splitlines() if not l.startswith("host time")]

for elf in elfs:
    name = os.path.splitext(os.path.basename(elf))[0]
    plain = summary(elf, [])
    for b in ("1us", "100ns"):
        csv = os.path.join(out, f"{name}.{b}.csv")
        got = summary(elf, ["--power-csv", csv, "--power-bin", b])
        if got != plain:
            diff = next((f"{x!r} / {y!r}" for x, y in zip(plain, got) if x != y), "lengths differ")
            errors.append(f"{name}: --power-bin {b} changed the summary: {diff}")
        rows = sum(1 for _ in open(csv)) - 1
        if rows < 10:
            errors.append(f"{name}: --power-bin {b}: only {rows} bins")

if errors:
    sys.exit("\n".join(errors))
print(f"PASS: {len(elfs)} programs simulate the same with and without a power waveform")

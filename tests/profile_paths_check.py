#!/usr/bin/env python3
"""The function profile is the same from both of its paths: alone, the profiler takes the fast loop's
runs of instructions (superblocks that end at every symbol's start and end); beside a tracer it takes
every retired instruction from the traced loop. The tracer here matches no PC, so it writes nothing.

  profile_paths_check.py GAP8SIM OUTDIR [--cycles N] [--expect FUNCTION:CALLS:INSTRUCTIONS]... PROGRAM.elf...

For each program: `--summary --profile-functions` both ways, the same output but the host time, and
a function table with calls in it; each --expect names a function of the FC's table, with its calls
and instructions, in the program after it; --cycles N runs the programs after it for N FC cycles
at most (a prefix of a long program: the same cut in both runs).
"""
import os
import re
import subprocess
import sys


def run(sim, elf, cycles, extra):
    p = subprocess.run([sim, "--summary", "--profile-functions=100000", "--max-cycles", str(cycles), *extra, elf],
                       capture_output=True, text=True, timeout=300)
    lines = [l for l in (p.stdout + p.stderr).splitlines() if not l.startswith("host time")]
    return p.returncode, lines


def main():
    sim, outdir, args = sys.argv[1], sys.argv[2], sys.argv[3:]
    os.makedirs(outdir, exist_ok=True)
    failed = False
    expects = []
    cycles = 300000000
    while args:
        arg = args.pop(0)
        if arg == "--cycles":
            cycles = int(args.pop(0))
            continue
        if arg == "--expect":
            fn, ncalls, ninstr = args.pop(0).split(":")
            expects.append((fn, int(ncalls), int(ninstr)))
            continue
        elf = arg
        name = os.path.basename(elf)
        rc_a, a = run(sim, elf, cycles, [])
        rc_b, b = run(sim, elf, cycles, ["--trace", os.path.join(outdir, name + ".trace"), "--trace-pc", "0:4"])
        calls = sum(1 for l in a if re.match(r"^\S+\s+[1-9]\d*\s+\d+\s+\d+\s+[\d.]+%\s+\d+$", l))
        if rc_a != rc_b or a != b:
            failed = True
            print(f"FAIL {name}: the profile differs between the fast loop (exit {rc_a}) and the traced loop (exit {rc_b})")
            for x, y in zip(a, b):
                if x != y:
                    print(f"  fast:   {x}\n  traced: {y}")
                    break
        elif calls < 3:
            failed = True
            print(f"FAIL {name}: only {calls} functions with calls in the profile")
        else:
            print(f"ok {name}: {calls} functions with calls, the same from both loops")
        fc_table = []
        for l in a:
            if l.startswith("--- functions on"):
                if fc_table:
                    break
                fc_table.append(l)
            elif fc_table:
                fc_table.append(l)
        for fn, ncalls, ninstr in expects:
            row = next((l.split() for l in fc_table if l.split()[:1] == [fn]), None)
            if row is None or int(row[1]) != ncalls or int(row[2]) != ninstr:
                failed = True
                print(f"FAIL {name}: {fn} should have {ncalls} calls and {ninstr} instructions on the FC: {row}")
            else:
                print(f"ok {name}: {fn} {ncalls} calls, {ninstr} instructions")
        expects = []
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()

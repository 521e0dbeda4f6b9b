#!/usr/bin/env python3
"""Runs gap8sim on workloads/profile/prof_regions.elf with every profiler output and checks them:
the JSON report against its schema (README.md "Profiling", version 3), the known cycle counts,
that each region's stall buckets add up to each core's cycles, the CSV header, and the timeline
(trace-event JSON with the regions on the FC track), and --profile-functions with and without N.  usage: profile_check.py GAP8SIM ELF OUTDIR"""
import json, os, subprocess, sys

sim, elf, out = sys.argv[1:4]
os.makedirs(out, exist_ok=True)
rj, rc, tl = (os.path.join(out, n) for n in ("report.json", "report.csv", "timeline.json"))
p = subprocess.run([sim, "--report-json", rj, "--report-csv", rc, "--timeline", tl, "--profile-functions=20", elf],
                   capture_output=True, text=True)
assert p.returncode == 0, p.stderr
errors = []
def check(cond, what):
    if not cond: errors.append(what)

BUCKETS = ["exec", "load_use", "branch", "jump", "multicycle", "misaligned", "tcdm_conflict",
           "icache_miss", "memory", "event_wait", "dma_wait", "sleep"]
def typed(obj, fields, where):
    for k, t in fields.items():
        check(k in obj, f"{where}: missing '{k}'")
        if k in obj: check(isinstance(obj[k], t) and not (t is int and isinstance(obj[k], bool)), f"{where}.{k}: type {type(obj[k]).__name__}")
def stalls(s, where):
    typed(s, {b: int for b in BUCKETS}, where)
    check(set(s) == set(BUCKETS), f"{where}: keys {sorted(s)}")

r = json.load(open(rj))
typed(r, {"schema": str, "version": int, "gap8sim_version": str, "program": str, "configuration": dict,
          "total": dict, "cores": list, "regions": list, "functions": list, "warnings": list, "timeline": dict}, "report")
check(r["schema"] == "gap8sim-profile" and r["version"] == 3, "schema/version")
typed(r["configuration"], {"fc_mhz": (int, float), "cl_mhz": (int, float), "fc_icache": dict, "cluster_icache": dict,
                           "timing": dict, "latency": dict}, "configuration")
typed(r["total"], {"cluster_cycles": int, "fc_cycles": int, "instructions": int, "macs": int,
                   "mac_per_cycle": (int, float), "time_us": (int, float), "stalls": dict}, "total")
stalls(r["total"]["stalls"], "total.stalls")
for c in r["cores"]:
    typed(c, {"core": str, "cycles": int, "instructions": int, "ipc": (int, float), "stalls": dict}, "cores[]")
    check(sum(c["stalls"].values()) == c["cycles"], f"core {c['core']}: stalls do not add up to cycles")
regions = {x["name"]: x for x in r["regions"]}
for x in r["regions"]:
    w = f"region {x['name']}"
    typed(x, {"name": str, "parent": str, "owner": str, "calls": int, "cycles": int, "macs": int,
              "mac_per_cycle": (int, float), "instructions": int, "ipc": (int, float), "imbalance": (int, float),
              "stalls": dict, "dma": dict, "cores": list}, w)
    stalls(x["stalls"], w + ".stalls")
    check(sum(x["stalls"].values()) == sum(c["cycles"] for c in x["cores"]), w + ": stalls do not add up")
    for c in x["cores"]:
        check(sum(c["stalls"].values()) == c["cycles"], f"{w} core {c['core']}: stalls do not add up")
        if c["core"] == x["owner"]:
            check(c["cycles"] == x["cycles"], f"{w}: owner's cycles {c['cycles']} != region cycles {x['cycles']}")
check(set(regions) == {"outer", "cold", "warm"}, f"regions {sorted(regions)}")
warm = regions.get("warm", {})
check(warm.get("cycles") == 100 and warm.get("macs") == 100 and warm.get("instructions") == 100,
      f"warm: {warm.get('cycles')} cycles, {warm.get('macs')} MACs, {warm.get('instructions')} instructions; expected 100 each")
check(warm.get("stalls", {}).get("exec") == 100 and sum(warm.get("stalls", {}).values()) == 100, "warm: stalls other than exec")
check(warm.get("mac_per_cycle") == 1.0, "warm: MAC/cycle")
cold = regions.get("cold", {})
check(cold.get("instructions") == 100 and cold.get("cycles", 0) == 100 + cold.get("stalls", {}).get("icache_miss", -1),
      "cold: 100 instructions plus icache misses")
check(cold.get("stalls", {}).get("icache_miss", 0) > 0, "cold: no icache miss")
outer = regions.get("outer", {})
check(warm.get("parent") == "outer" and outer.get("parent") == "", "nesting")
check(outer.get("cycles", 0) >= cold.get("cycles", 0) + warm.get("cycles", 0), "outer includes cold and warm")
check(r["total"]["macs"] == 0, "total MACs count top-level regions only (outer: 0)")
# timeline (version 3): the top-level regions' executions and the DMA bytes over time.
tl_r = r["timeline"]
typed(tl_r, {"end_us": (int, float), "regions": list, "regions_dropped": int, "dma": dict}, "timeline")
spans = tl_r["regions"]
check([s["name"] for s in spans] == ["outer"], f"timeline.regions: the top-level executions {spans}")
for s in spans:
    typed(s, {"name": str, "core": str, "start_us": (int, float), "end_us": (int, float)}, "timeline.regions[]")
    check(s["core"] == "FC" and 0 <= s["start_us"] <= s["end_us"] <= tl_r["end_us"], f"timeline span {s}")
if spans and "warm" in regions and "cold" in regions:
    # outer's span on the FC clock (50 MHz): its cycles / 50 us.
    check(abs((spans[0]["end_us"] - spans[0]["start_us"]) - outer["cycles"] / 50) < 1e-9, "timeline: outer's span is its cycles")
dma = tl_r["dma"]
typed(dma, {"bin_us": (int, float), "series": list}, "timeline.dma")
check([s["key"] for s in dma["series"]] == ["cluster_dma_l2_to_l1", "cluster_dma_l1_to_l2", "micro_dma_to_l2", "micro_dma_from_l2"],
      "timeline.dma.series keys")
for s in dma["series"]:
    typed(s, {"key": str, "label": str, "transfers": int, "bytes": int, "bytes_per_bin": list}, "timeline.dma.series[]")
    check(s["bytes"] == 0 and s["transfers"] == 0 and set(s["bytes_per_bin"]) <= {0}, f"prof_regions moves no DMA byte: {s['key']}")
    check(len(s["bytes_per_bin"]) * dma["bin_us"] >= tl_r["end_us"] - 1e-9, f"{s['key']}: the bins cover the run")
fc = [f for f in r["functions"] if f["core"] == "FC"]
check(sum(f["exclusive_cycles"] for f in fc) == r["total"]["fc_cycles"], "FC functions' exclusive cycles != FC cycles")
nops = [f for f in fc if f["name"] == "prof_nops"]
check(bool(nops) and nops[0]["calls"] == 2 and nops[0]["inclusive_cycles"] >= nops[0]["exclusive_cycles"],
      f"prof_nops: 2 calls (one of them a tail call) holding its own cycles ({nops[0] if nops else None})")
# prof_nops_tail jumps to prof_nops, which returns for both: the second run of the nops is inside
# prof_nops_tail's inclusive cycles, and main's frame closes at main's own return.
tail = [f for f in fc if f["name"] == "prof_nops_tail"]
check(bool(tail) and tail[0]["calls"] == 1 and tail[0]["inclusive_cycles"] >= 100 + tail[0]["exclusive_cycles"],
      f"prof_nops_tail: a call whose inclusive cycles hold the warm nops ({tail[0] if tail else None})")
# Each call runs its 100 single-cycle instructions inside prof_nops: they and their cycles are its own.
check(bool(nops) and nops[0]["instructions"] >= 200 and nops[0]["exclusive_cycles"] >= 200,
      f"prof_nops: its 200 instructions and cycles attributed to it ({nops[0] if nops else None})")
mains = [f for f in fc if f["name"] == "main"]
check(bool(mains) and mains[0]["instructions"] > 0, "main: instructions attributed to it")
if mains and nops and tail:
    check(mains[0]["inclusive_cycles"] >= nops[0]["inclusive_cycles"] + mains[0]["exclusive_cycles"],
          "main's inclusive cycles hold prof_nops' (its frame stayed open until its return)")
    check(mains[0]["inclusive_cycles"] < r["total"]["fc_cycles"], "main's frame closed at its return")

header = open(rc).readline().strip().split(",")
check(header[:8] == ["region", "core", "calls", "cycles", "instructions", "ipc", "macs", "mac_per_cycle"] and header[8:] == BUCKETS,
      f"CSV header {header}")

t = json.load(open(tl))
check(isinstance(t.get("traceEvents"), list), "timeline: traceEvents")
ev = t.get("traceEvents", [])
for e in ev:
    check(e.get("ph") in ("X", "M") and "pid" in e and "tid" in e and "name" in e, f"timeline event {e}")
    if e.get("ph") == "X":
        check(isinstance(e.get("ts"), (int, float)) and isinstance(e.get("dur"), (int, float)) and e["dur"] >= 0, f"timeline X event {e}")
names = {e["name"] for e in ev if e.get("ph") == "X" and e.get("cat") == "region" and e.get("tid") == 0}
check(names == {"outer", "cold", "warm"}, f"timeline regions on the FC track: {names}")
warm_ev = [e for e in ev if e.get("name") == "warm" and e.get("ph") == "X"]
check(len(warm_ev) == 1 and abs(warm_ev[0]["dur"] - 100 * 0.02) < 1e-9, "timeline: warm lasts 100 FC cycles (2 us at 50 MHz)")
check(any(e.get("ph") == "M" and e.get("name") == "thread_name" and e.get("args", {}).get("name") == "CL7" for e in ev),
      "timeline: a track per core")

# --profile-functions with its value left out and the program next ("--profile-functions prog.elf"):
# the default 20 functions; with a number next, that many.
for args, top in ((["--profile-functions", elf], 20), (["--profile-functions", "3", elf], 3)):
    q = subprocess.run([sim] + args, capture_output=True, text=True)
    check(q.returncode == 0 and f"--- functions on FC (top {top} by exclusive cycles" in q.stdout,
          f"{' '.join(args)}: exit {q.returncode}, {q.stderr.strip()}")

if errors:
    print("\n".join(errors))
    sys.exit(1)
print(f"profile report, CSV and timeline OK ({len(r['regions'])} regions, {len(ev)} events)")

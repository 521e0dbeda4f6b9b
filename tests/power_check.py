#!/usr/bin/env python3
"""Power-model checks on a program run by gap8sim (tests/power.cmake).

  power_check.py GAP8SIM ELF WORKDIR conservation   the waveform integrates to the reported energy
  power_check.py GAP8SIM ELF WORKDIR scaling        fixed program: V^2 / V^alpha / f as the model says
  power_check.py GAP8SIM ELF WORKDIR vcd            the VCD passes GTKWave's vcd2fst (and back)
  power_check.py GAP8SIM ELF WORKDIR html           headless Chromium renders one trace per domain
"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys

SIM, ELF, WORK, WHAT = sys.argv[1:5]
os.makedirs(WORK, exist_ok=True)
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def close(a, b, rel, what):
    check(abs(a - b) <= rel * max(abs(a), abs(b), 1e-30), f"{what}: {a} vs {b} (rel {rel})")


def run(name, *args):
    rep = os.path.join(WORK, name + ".json")
    cmd = [SIM, *args, "--report-json", rep, ELF]
    res = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if res.returncode != 0:
        sys.exit(f"{' '.join(cmd)} exited {res.returncode}:\n{res.stderr}")
    return json.load(open(rep))["power"], res


if WHAT == "conservation":
    out = os.path.join(WORK, "w.csv")
    p, _ = run("conservation", "--power-csv", out, "--power-bin", "2us")
    rows = list(csv.DictReader(open(out)))
    check(len(rows) > 100, f"only {len(rows)} bins")
    # mW x us = nJ
    total_mj = sum(float(r["total_mw"]) * float(r["bin_us"]) for r in rows) * 1e-6
    close(total_mj, p["energy_mj"]["total"], 1e-6, "waveform vs reported total energy")
    for d in ("cluster", "dram"):
        close(sum(float(r[d + "_mw"]) * float(r["bin_us"]) for r in rows) * 1e-6, p["energy_mj"][d], 1e-6, d)
    close(sum(float(r["bin_us"]) for r in rows) * 1e-6, p["time_s"], 1e-9, "bins cover the run")
    check(all(abs(float(r["bin_us"]) - 2) < 1e-9 for r in rows[:-1]), "2 us bins")
    # Every domain shows up, in the phase that drives it.
    by_region = {}
    for r in rows:
        by_region.setdefault(r["region"], []).append(r)
    peak = lambda reg, col: max(float(r[col]) for r in by_region[reg])
    check(peak("cluster_mac", "cluster_mw") > 5 * peak("fc_loop", "cluster_mw") + 1, "cluster power in cluster_mac")
    check(peak("hyperram", "dram_mw") > 100, "HyperRAM power while it transfers")
    check(max(float(r["cluster_mw"]) for r in by_region["fc_loop"]) == 0, "the cluster is off before it starts")
    names = [r["name"] for r in p["regions"]]
    check(names == ["fc_loop", "cluster_mac", "cluster_dma", "hyperram"], f"regions {names}")
    check(p["activity"]["cluster_dma_bytes"] == 16384, "DMA bytes")
    check(p["activity"]["hyperram_bytes"] == 8192, "HyperRAM bytes")
    for k in ("soc_mw", "cluster_mw", "dram_mw", "total_mw", "energy_per_frame_mj"):
        check(k in p, f"power.{k}")
    close(p["soc_mw"], p["fabric_mw"] + p["cluster_mw"], 1e-12, "soc_mw is the chip")
    close(p["energy_per_frame_mj"], p["energy_mj"]["total"], 1e-12, "one frame")

elif WHAT == "scaling":
    lo, _ = run("v10", "--op", "50/100")
    hi, _ = run("v12", "--op", "50/100", "--vdd", "1.2")
    fast, _ = run("f2", "--fc-mhz", "100", "--cl-mhz", "200", "--vdd", "1.2")
    check(lo["activity"] == hi["activity"], "the voltage changes no activity")
    alpha = 3.0  # gap8_power.json model.leakage_alpha
    c_lo, c_hi, c_f = lo["components_mw"], hi["components_mw"], fast["components_mw"]
    for k in ("soc_background", "fc_core", "l2", "cluster_background", "cluster_cores", "tcdm", "cluster_dma"):
        close(c_hi[k], c_lo[k] * 1.44, 1e-9, f"{k} x (1.2/1.0)^2")
    for k in ("soc_leakage", "cluster_leakage"):
        close(c_hi[k], c_lo[k] * 1.2 ** alpha, 1e-9, f"{k} x 1.2^alpha")
    close(c_hi["dram_active"], c_lo["dram_active"], 1e-9, "HyperRAM (1.8 V) does not scale with VDD")
    # Both clocks doubled: the same cycles in half the time (a compute program with no timer).
    a_f, a_h = dict(fast["activity"]), dict(hi["activity"])
    for d in (a_f, a_h):
        d.pop("cluster_powered_ps"), d.pop("hyperram_busy_ps")
    # Nearly the same counts: the FC and the cluster see each other's stores and events within one
    # sync quantum, which is absolute time (1 us), so doubling both clocks changes where the
    # cross-domain handshakes land by a few cycles (and the shared icache's order with them; see
    # cluster/cluster.hpp). Seen: 7 of 145,516 cluster instructions. Energies follow within 1e-3.
    for k in a_h:
        close(a_f[k], a_h[k], 1e-3, f"doubled clocks: event count {k}")
    close(fast["time_s"], hi["time_s"] / 2, 1e-3, "half the time")
    for k in ("soc_background", "cluster_background"):
        close(c_f[k], 2 * c_hi[k], 1e-3, f"{k} x f")
    for k in ("fc_core", "cluster_cores", "tcdm"):
        close(c_f[k], 2 * c_hi[k], 1e-3, f"{k}: same energy in half the time")
    close(c_f["soc_leakage"], c_hi["soc_leakage"], 1e-9, "leakage power does not depend on f")

elif WHAT == "vcd":
    vcd, fst, back = (os.path.join(WORK, n) for n in ("w.vcd", "w.fst", "back.vcd"))
    run("vcd", "--power-vcd", vcd)
    for tool in ("vcd2fst", "fst2vcd"):
        check(shutil.which(tool) is not None, f"{tool} (Debian gtkwave) is installed")
    res = subprocess.run(["vcd2fst", vcd, fst], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    check(res.returncode == 0 and os.path.getsize(fst) > 0, f"vcd2fst: {res.returncode} {res.stdout}")
    res = subprocess.run(["fst2vcd", fst], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    check(res.returncode == 0, f"fst2vcd: {res.stderr}")
    text = res.stdout
    for sig in ("soc_mw", "cluster_mw", "dram_mw", "total_mw", "fc_loop_FC", "cluster_mac_FC", "hyperram_FC"):
        check(re.search(rf"\$var \w+ \d+ \S+ {sig} ", text) is not None, f"signal {sig} survives vcd2fst")
    check(len(re.findall(r"^r[0-9.eE+-]+ ", text, re.M)) > 1000, "real-valued samples")

elif WHAT == "html":
    html, png = os.path.join(WORK, "w.html"), os.path.join(WORK, "w.png")
    run("html", "--power-html", html)
    page = open(html).read()
    check("http://" not in page.replace("http://www.w3.org/2000/svg", "") and "https://" not in page,
          "self-contained (no network)")
    chrome = shutil.which("chromium") or shutil.which("chromium-browser")
    check(chrome is not None, "chromium is installed")
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files"]
    res = subprocess.run([chrome, *flags, "--dump-dom", "file://" + os.path.abspath(html)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=120)
    dom = res.stdout
    traces = re.findall(r'<polyline class="trace" data-domain="(\w+)"', dom)
    check(traces == ["soc", "cluster", "dram"], f"one trace per domain in the rendered DOM: {traces}")
    check(len(re.findall(r'<rect class="region', dom)) == 4, "four region bands")
    res = subprocess.run([chrome, *flags, "--screenshot=" + png, "--window-size=1200,700",
                          "file://" + os.path.abspath(html)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         timeout=120)
    check(os.path.exists(png) and os.path.getsize(png) > 10000, "a screenshot with content")
else:
    sys.exit(f"unknown check {WHAT}")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print(f"power {WHAT}: ok")

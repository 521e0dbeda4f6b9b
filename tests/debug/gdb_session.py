#!/usr/bin/env python3
"""Runs gap8sim --gdb 0 on a program and drives it with a client, then checks the outcome.

  gdb_session.py --sim gap8sim --elf prog.elf MODE [options]

Modes:
  --gdb-script FILE   run `gdb-multiarch -batch -x FILE` (after replacing @PORT@ and @ELF@);
                      every line `# expect: REGEX` of the script must match GDB's output, every
                      `# reject: REGEX` must not.
  --raw               speak the protocol directly with malformed and odd packets (no GDB).
  --port-in-use       occupy a port first; gap8sim must refuse it (exit 69) with a clear message.
Options:
  --exit N            gap8sim's expected exit status (default 0)
  --interrupt-after S send SIGINT to GDB S seconds after it printed @@CONTINUE (GDB sends Ctrl-C)
  --kill-gdb-after S  the same with SIGKILL: the connection breaks while the program runs
  --same-cycles       also run the program without the debugger, both with --summary, and require
                      the same simulated time, cycles and per-core counts
  --sim-arg ARG       an extra gap8sim option (repeatable)
  --timeout S         the time limit of each step (default 60 s)
Every step has a time limit; gap8sim is killed if it outlives the test.
"""
import argparse
import os
import pty
import re
import select
import signal
import socket
import subprocess
import sys
import tempfile
import time

TIMEOUT = 60  # seconds for each wait (--timeout)


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def start_sim(args, extra):
    cmd = [args.sim, "--gdb", "0"] + extra + args.sim_arg + [args.elf]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + TIMEOUT
    line = ""
    while time.time() < deadline:
        line = proc.stderr.readline()
        m = re.search(r"GDB server listening on 127\.0\.0\.1:(\d+)", line)
        if m:
            return proc, int(m.group(1))
        if not line and proc.poll() is not None:
            break
    proc.kill()
    fail("gap8sim did not report its port: " + line)


def finish_sim(proc):
    try:
        out, err = proc.communicate(timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, err = proc.communicate()
        fail("gap8sim did not end:\n" + err)
    return proc.returncode, out, err


def summary_numbers(text):
    """The lines of --summary that carry simulated quantities (not host time)."""
    keep = []
    for line in text.splitlines():
        if line.startswith(("simulated time", "instructions", "FC ", "CL", "exit status", "FC loads")):
            keep.append(line)
    return keep


def run_gdb(args, port):
    script = open(args.gdb_script).read()
    expects = re.findall(r"^# expect: (.*)$", script, re.M)
    rejects = re.findall(r"^# reject: (.*)$", script, re.M)
    script = script.replace("@PORT@", str(port)).replace("@ELF@", args.elf)
    with tempfile.NamedTemporaryFile("w", suffix=".gdb", delete=False) as f:
        f.write(script)
        path = f.name
    cmd = [args.gdb, "-nx", "-iex", "set style enabled off", "-batch", "-x", path]
    try:
        if args.interrupt_after:
            out = run_gdb_interrupted(cmd, args.interrupt_after, signal.SIGINT)
        elif args.kill_gdb_after:
            out = run_gdb_interrupted(cmd, args.kill_gdb_after, signal.SIGKILL)
        else:
            gdb = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                   stderr=subprocess.STDOUT, text=True)
            try:
                out, _ = gdb.communicate(timeout=TIMEOUT)
            except subprocess.TimeoutExpired:
                gdb.kill()
                out, _ = gdb.communicate()
                fail("gdb did not end:\n" + out)
    finally:
        os.unlink(path)
    print("---- gdb ----\n" + out)
    for e in expects:
        if not re.search(e, out, re.M):
            fail("GDB's output does not match: " + e)
    for r in rejects:
        if re.search(r, out, re.M):
            fail("GDB's output matches what it must not: " + r)


def run_gdb_interrupted(cmd, delay, sig):
    """Runs GDB on a terminal (so that its output is not held in a buffer); once it has printed
    @@CONTINUE (the script's `echo` just before `continue`), waits `delay` seconds and sends it
    `sig`: SIGINT, as Ctrl-C would (GDB then sends 0x03 to gap8sim), or SIGKILL (the connection
    breaks while the program runs)."""
    master, slave = pty.openpty()
    gdb = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=slave, stderr=slave)
    os.close(slave)
    out = b""
    sent = False
    marker_at = None
    deadline = time.time() + TIMEOUT
    while time.time() < deadline:
        if marker_at is not None and not sent and time.time() >= marker_at + delay:
            gdb.send_signal(sig)
            sent = True
        ready, _, _ = select.select([master], [], [], 0.1)
        if ready:
            try:
                chunk = os.read(master, 4096)
            except OSError:  # the terminal is closed: GDB has ended
                break
            if not chunk:
                break
            out += chunk
            if marker_at is None and b"@@CONTINUE" in out:
                marker_at = time.time()
        elif gdb.poll() is not None:
            break
    os.close(master)
    try:
        gdb.wait(timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        gdb.kill()
        fail("gdb did not end:\n" + out.decode(errors="replace"))
    if not sent:
        fail("GDB never printed @@CONTINUE:\n" + out.decode(errors="replace"))
    return out.decode(errors="replace").replace("\r\n", "\n")


def packet(payload):
    return ("$%s#%02x" % (payload, sum(payload.encode()) & 0xFF)).encode()


def run_raw(port):
    s = socket.create_connection(("127.0.0.1", port), timeout=TIMEOUT)
    buf = b""

    def read_until(pred):
        nonlocal buf
        while not pred(buf):
            chunk = s.recv(4096)
            if not chunk:
                fail("gap8sim closed the connection; got so far: %r" % buf)
            buf += chunk

    def expect_nack(data, what):
        nonlocal buf
        s.sendall(data)
        read_until(lambda b: b"-" in b)
        i = buf.index(b"-")
        buf = buf[i + 1:]
        print("ok: %s -> '-'" % what)

    def request(payload, what):
        """Sends a packet, returns the reply's payload (acks skipped)."""
        nonlocal buf
        if payload:
            s.sendall(packet(payload) if isinstance(payload, str) else payload)
        read_until(lambda b: re.search(rb"\$([^#]*)#[0-9a-f]{2}", b) is not None)
        m = re.search(rb"\$([^#]*)#([0-9a-f]{2})", buf)
        body = m.group(1)
        if int(m.group(2), 16) != sum(body) & 0xFF:
            fail("reply with a bad checksum: %r" % buf)
        buf = buf[m.end():]
        s.sendall(b"+")
        print("ok: %s -> %r" % (what, body.decode()))
        return body.decode()

    expect_nack(b"$qSupported#00", "bad checksum")
    expect_nack(b"$qSupported#zz", "non-hex checksum")
    s.sendall(b"$g$g#67")  # the first packet is cut short by the second, which is good
    read_until(lambda b: b"-" in b)
    buf = buf[buf.index(b"-") + 1:]
    print("ok: packet cut by a new one -> '-'")
    if not re.fullmatch(r"[0-9a-f]{264}", request(b"", "then the complete one: g")):
        fail("g: expected 33 registers")
    s.sendall(b"garbage outside packets ++")
    if request("qFoo", "unknown query") != "":
        fail("unknown query: expected an empty reply")
    for bad in ["m", "m1c000000", "mzz,4", "m1c000000,", "M1c000000,4:12", "M1c000000,2:zzzz",
                "p", "pzz", "p999", "P1=12", "Pzz=00000000", "Z0", "Z9,0,4", "Z2,100,0", "Hgzz",
                "Hg63", "T63", "vCont;x", "vCont;", "qXfer:features:read:target.xml:zz"]:
        r = request(bad, "malformed '%s'" % bad)
        if not r.startswith("E"):
            fail("'%s': expected an error reply, got %r" % (bad, r))
    if request("m30000000,4", "unmapped memory") != "E14":
        fail("unmapped memory: expected E14")
    if request("m1a10b000,4", "event unit (refused)") != "E14":
        fail("event unit read: expected E14 (refused)")
    r = request("m1c000000,4", "L2 read")
    if not re.fullmatch(r"[0-9a-f]{8}", r):
        fail("L2 read: %r" % r)
    r = request("qXfer:features:read:target.xml:0,4000", "target description")
    if "riscv:rv32" not in r or "lpcount0" not in r or not r.startswith("l"):
        fail("target description: %r" % r[:200])
    if request("?", "stop reason") != "T05thread:1;":
        fail("initial stop reason")
    s.sendall(packet("k"))
    s.close()


def run_lose_connection(port):
    """The connection breaks while the program runs, whatever the host's speed: the client sends
    `continue` and closes its side in the same breath, so the end of the stream is already waiting
    when gap8sim starts the run, and its first poll of the socket during the run finds it."""
    s = socket.create_connection(("127.0.0.1", port), timeout=TIMEOUT)
    s.sendall(b"+" + packet("qSupported:swbreak+") + packet("vCont;c"))
    s.shutdown(socket.SHUT_WR)
    while s.recv(4096):  # gap8sim's acks and replies, until it closes
        pass
    s.close()
    print("ok: continue sent and the connection closed")


def main():
    global TIMEOUT
    ap = argparse.ArgumentParser()
    ap.add_argument("--sim", required=True)
    ap.add_argument("--elf", required=True)
    ap.add_argument("--gdb", default="gdb-multiarch")
    ap.add_argument("--gdb-script")
    ap.add_argument("--raw", action="store_true")
    ap.add_argument("--lose-connection", action="store_true")
    ap.add_argument("--expect-stderr", default="")
    ap.add_argument("--port-in-use", action="store_true")
    ap.add_argument("--exit", type=int, default=0)
    ap.add_argument("--interrupt-after", type=float, default=0)
    ap.add_argument("--kill-gdb-after", type=float, default=0)
    ap.add_argument("--same-cycles", action="store_true")
    ap.add_argument("--sim-arg", action="append", default=[])
    ap.add_argument("--timeout", type=float, default=TIMEOUT,
                    help="seconds for each wait: gap8sim's port, GDB's end, gap8sim's end")
    args = ap.parse_args()
    TIMEOUT = args.timeout

    if args.port_in_use:
        busy = socket.socket()
        busy.bind(("127.0.0.1", 0))
        busy.listen(1)
        port = busy.getsockname()[1]
        r = subprocess.run([args.sim, "--gdb", str(port), args.elf], capture_output=True, text=True,
                           timeout=TIMEOUT)
        busy.close()
        print(r.stderr)
        if r.returncode != 69 or "cannot listen on 127.0.0.1:%d" % port not in r.stderr or \
                "in use" not in r.stderr:
            fail("port in use: exit %d, stderr %r" % (r.returncode, r.stderr))
        print("ok: port in use -> exit 69")
        return

    extra = ["--summary"] if args.same_cycles else []
    proc, port = start_sim(args, extra)
    try:
        if args.raw:
            run_raw(port)
        elif args.lose_connection:
            run_lose_connection(port)
        else:
            run_gdb(args, port)
    except SystemExit:
        proc.kill()
        print(finish_sim(proc)[2])
        raise
    rc, out, err = finish_sim(proc)
    print("---- gap8sim stdout ----\n" + out + "---- gap8sim stderr ----\n" + err)
    if rc != args.exit:
        fail("gap8sim exited %d, expected %d" % (rc, args.exit))
    if args.expect_stderr and not re.search(args.expect_stderr, err):
        fail("gap8sim's stderr does not match %r" % args.expect_stderr)
    if args.same_cycles:
        ref = subprocess.run([args.sim, "--summary"] + args.sim_arg + [args.elf], capture_output=True,
                             text=True, timeout=TIMEOUT)
        a, b = summary_numbers(out), summary_numbers(ref.stdout)
        if not a or a != b:
            fail("simulated counts differ with the debugger:\n%s\nwithout:\n%s" % ("\n".join(a), "\n".join(b)))
        print("ok: same simulated time, cycles and counts with and without the debugger:\n" + "\n".join(a))
    print("PASS")


if __name__ == "__main__":
    main()

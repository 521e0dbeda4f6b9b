#!/usr/bin/env python3
"""convert.py - PULP-Dronet V2 integer ONNX model -> the weight image the GAP8 program links.

Usage: convert.py MODEL.onnx OUT_DIR [--input input.txt]
Writes OUT_DIR/dronet_weights.bin (the image, linked with .incbin), OUT_DIR/dronet_model.h (offsets
and constants) and, with --input, OUT_DIR/input.pgm (the text input as a binary 200x200 PGM).
Needs Debian's python3-onnx and python3-numpy (tools/setup.sh). Run it with /usr/bin/python3.

The graph (print it with --print): per DORY layer, a Conv with float-typed integer weights, then
  Mul(kappa) Add(lambda) Cast(int64) Mul(M) Div(2^24) Cast Clip(0, 255)
the adds are Mul(32) Mul(32) Add Div(32) Floor (plus, after the last ResBlock, Mul(32) Div(32)
Clip(0, 255)), and the head is Flatten (CHW order) MatMul(6272x2) Gather / Sigmoid.

Requantization written to the image: out = clip_u8((kappa' * acc + lambda') >> 24) with int64
kappa' = kappa * M and lambda' = lambda * M. This is the graph's ((kappa*acc + lambda) * M) / 2^24,
exactly: the product distributes over the sum in int64, and for the values that survive the clip
(>= 0) the graph's truncating division equals the arithmetic shift (negative values clip to 0
either way).

Image layout (every block starts on an 8-byte boundary, little-endian):
  conv layer L:  int8  W[cout][ky][kx][cin], each cout row zero-padded to K4 = roundup(k*k*cin, 4)
                 int64 kappa'[cout], int64 lambda'[cout]
  fc (layer 14): int8  W[2][6272], the 6272 inputs in HWC order (the graph's Flatten is CHW; the
                 rows are permuted so the program reads its HWC activations in place)
dronet_model.h gives each block's offset, the shift, and the add constants.
"""
import argparse
import os
import sys

import numpy as np
import onnx
from onnx import numpy_helper

# DORY layer number -> (weight, bn prefix) for the convolutions, in graph order.
CONV_LAYERS = {
    0: ("first_conv.weight", "bn1"),
    2: ("resBlock1.conv1.weight", "resBlock1.bn1"),
    3: ("resBlock1.conv2.weight", "resBlock1.bn2"),
    4: ("resBlock1.bypass.weight", "resBlock1.bn_bypass"),
    6: ("resBlock2.conv1.weight", "resBlock2.bn1"),
    7: ("resBlock2.conv2.weight", "resBlock2.bn2"),
    8: ("resBlock2.bypass.weight", "resBlock2.bn_bypass"),
    10: ("resBlock3.conv1.weight", "resBlock3.bn1"),
    11: ("resBlock3.conv2.weight", "resBlock3.bn2"),
    12: ("resBlock3.bypass.weight", "resBlock3.bn_bypass"),
}
SHIFT = 24


def const_value(node):
    for a in node.attribute:
        if a.name == "value":
            return numpy_helper.to_array(a.t)
    raise ValueError(node.name)


def analyse(model):
    """Returns ({bn prefix: M}, divisor, add constants) read from the graph, checking its pattern."""
    g = model.graph
    producers = {o: n for n in g.node for o in n.output}
    consts = {n.output[0]: const_value(n) for n in g.node if n.op_type == "Constant"}
    mults = {}
    for n in g.node:
        if n.op_type == "Mul" and any(i.endswith(".kappa") for i in n.input):
            prefix = [i for i in n.input if i.endswith(".kappa")][0][: -len(".kappa")]
            # follow Add -> Cast -> Mul(M) -> Div(D)
            chain = [n]
            cur = n
            while len(chain) < 5:
                nxt = [m for m in g.node if cur.output[0] in m.input]
                cur = nxt[0]
                chain.append(cur)
            ops = [c.op_type for c in chain]
            if ops != ["Mul", "Add", "Cast", "Mul", "Div"]:
                raise SystemExit(f"unexpected requantization pattern after {prefix}: {ops}")
            m = int(consts[[i for i in chain[3].input if i in consts][0]].ravel()[0])
            d = int(consts[[i for i in chain[4].input if i in consts][0]].ravel()[0])
            if d != 1 << SHIFT:
                raise SystemExit(f"{prefix}: divisor {d} is not 2^{SHIFT}")
            mults[prefix] = m
    # The adds: Mul(a, c1), Mul(b, c2), Add, Div(c3), Floor.
    adds = []
    for n in g.node:
        if n.op_type == "Add" and all(i in producers and producers[i].op_type == "Mul" for i in n.input):
            ins = [producers[i] for i in n.input]
            if any(x.endswith(".kappa") for p in ins for x in p.input):
                continue
            c = [float(consts[[x for x in p.input if x in consts][0]]) for p in ins]
            div = [m for m in g.node if n.output[0] in m.input][0]
            c3 = float(consts[[x for x in div.input if x in consts][0]])
            adds.append((int(c[0]), int(c[1]), int(c3)))
    return mults, adds


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("model")
    ap.add_argument("out_dir")
    ap.add_argument("--input")
    ap.add_argument("--print", action="store_true", help="print the graph's nodes")
    args = ap.parse_args()
    model = onnx.load(args.model)
    init = {i.name: numpy_helper.to_array(i) for i in model.graph.initializer}
    if args.print:
        for n in model.graph.node:
            print(n.op_type, list(n.input), "->", list(n.output))
    mults, adds = analyse(model)
    if len(adds) != 3 or len(set(adds)) != 1:
        raise SystemExit(f"unexpected adds: {adds}")
    a1, a2, adiv = adds[0]
    if adiv & (adiv - 1):
        raise SystemExit("add divisor is not a power of two")
    add_shift = adiv.bit_length() - 1

    blob = bytearray()
    header = []

    def align():
        while len(blob) % 8:
            blob.append(0)

    for layer, (wname, bn) in CONV_LAYERS.items():
        w = init[wname]
        if not np.array_equal(w, np.round(w)) or w.min() < -128 or w.max() > 127:
            raise SystemExit(f"{wname} is not int8")
        cout, cin, kh, kw = w.shape
        k = kh * kw * cin
        k4 = (k + 3) // 4 * 4
        rows = np.zeros((cout, k4), np.int8)
        rows[:, :k] = w.astype(np.int8).transpose(0, 2, 3, 1).reshape(cout, k)
        kappa = init[bn + ".kappa"].ravel()
        lamda = init[bn + ".lamda"].ravel()
        for v in (kappa, lamda):
            if not np.array_equal(v, np.round(v)):
                raise SystemExit(f"{bn}: kappa/lambda not integer")
        m = mults[bn]
        kq = kappa.astype(np.int64) * m
        lq = lamda.astype(np.int64) * m
        align()
        header.append(f"#define DRONET_L{layer}_W {len(blob)}u  /* int8 [{cout}][{kh}][{kw}][{cin}], rows of {k4} B */")
        blob += rows.tobytes()
        align()
        header.append(f"#define DRONET_L{layer}_KAPPA {len(blob)}u  /* int64 [{cout}] = kappa * {m} */")
        blob += kq.astype("<i8").tobytes()
        header.append(f"#define DRONET_L{layer}_LAMBDA {len(blob)}u  /* int64 [{cout}] = lambda * {m} */")
        blob += lq.astype("<i8").tobytes()
    fc = init["238"]  # [6272, 2], rows in CHW order (C=128, H=W=7)
    fc_hwc = fc.reshape(128, 7, 7, 2).transpose(1, 2, 0, 3).reshape(6272, 2)
    align()
    header.append(f"#define DRONET_L14_W {len(blob)}u  /* int8 [2][6272], inputs in HWC order */")
    blob += fc_hwc.T.astype(np.int8).tobytes()
    align()

    os.makedirs(args.out_dir, exist_ok=True)
    with open(os.path.join(args.out_dir, "dronet_weights.bin"), "wb") as f:
        f.write(blob)
    with open(os.path.join(args.out_dir, "dronet_model.h"), "w") as f:
        f.write("/* Generated by tools/dronet/convert.py from model_int.onnx: do not edit.\n"
                " * Offsets into dronet_weights.bin (the layout is described in convert.py). */\n")
        f.write("#ifndef DRONET_MODEL_H\n#define DRONET_MODEL_H\n")
        f.write(f"#define DRONET_WEIGHTS_SIZE {len(blob)}u\n")
        f.write(f"#define DRONET_REQ_SHIFT {SHIFT}  /* out = clip_u8((kappa' * acc + lambda') >> shift) */\n")
        f.write(f"#define DRONET_ADD_MUL1 {a1}\n#define DRONET_ADD_MUL2 {a2}\n"
                f"#define DRONET_ADD_SHIFT {add_shift}  /* out = clip_u8((a * MUL1 + b * MUL2) >> SHIFT) */\n")
        f.write("\n".join(header) + "\n#endif\n")
    if args.input:
        vals = [float(l.strip().rstrip("\\").rstrip(",")) for l in open(args.input) if not l.startswith("#")]
        if len(vals) != 40000:
            raise SystemExit("input.txt: expected 40000 values")
        with open(os.path.join(args.out_dir, "input.pgm"), "wb") as f:
            f.write(b"P5\n200 200\n255\n" + bytes(int(v) for v in vals))
    print(f"convert.py: {len(blob)} B image, requant mults {mults}, add {adds[0]}", file=sys.stderr)


if __name__ == "__main__":
    main()

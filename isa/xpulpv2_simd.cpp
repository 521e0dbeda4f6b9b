// Xpulpv2 packed-SIMD rows (pv.*: 2x16 ".h" and 4x8 ".b" lanes) and the Xgap8 additions (cplxmul,
// cplxconj, subrotmj, add/sub div2/div4, vitop, pack.h.h / pack.l.h).
//
// Second operand per form: rs2's lanes; ".sc" rs2[15:0] or rs2[7:0] in every lane; ".sci" the
// 6-bit immediate (signed or unsigned as the row's format says) in every lane, truncated to the lane.
//
// Decisions where the TSV leaves room (tested in tests/unit/xpulpv2_simd_test.cpp):
// - pv.avg and pv.avgu: the lane adder wraps to the lane width before the shift (the TSV says so
//   for avg; RTL18 uses the same lane adder for avgu), arithmetic shift for avg, logical for avgu.
// - Shifts use the low 4 (.h) or 3 (.b) bits of each lane's shift amount.
// - Dot products sum into 32 bits, wrapping; sdot* add rD.
// - pv.extract/extractu/insert use Imm6 & 1 (.h) or Imm6 & 3 (.b) as the lane index.
// - Xgap8 div2/div4 forms (add, sub, subrotmj, cplxmul): the exact (not lane-wrapped) sum or
//   product sum is shifted arithmetically, then truncated to the lane, as gvsoc computes them in int.
// - pv.cplxmul.sc.s / .sci.s: the .sc/.sci rule, i.e. b = {s, s} with s = rs2[15:0] or Imm6.
// - pv.vitop.max/sel: the hidden flags vf0/vf1 are Hart::vitop_flags; they start at 0.
#include <cstdlib>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "isa/bits.hpp"
#include "isa/xpulpv2_sem.hpp"

namespace gap8::isa::xpulpv2 {

namespace {

using H = Hart;
using D = DecodedInsn;

template <unsigned W>
constexpr uint32_t kLaneMask = W == 16 ? 0xFFFFu : 0xFFu;
template <unsigned W>
constexpr unsigned kLanes = 32 / W;

template <unsigned W>
uint32_t lane(uint32_t v, unsigned i) {
  return (v >> (i * W)) & kLaneMask<W>;
}
template <unsigned W>
int32_t slane(uint32_t v, unsigned i) {
  return sext(lane<W>(v, i), W);
}
template <unsigned W>
uint32_t splat(uint32_t x) {
  x &= kLaneMask<W>;
  return W == 16 ? (x | (x << 16)) : x * 0x01010101u;
}
template <unsigned W>
uint32_t put_lane(uint32_t v, unsigned i, uint32_t x) {
  const uint32_t m = kLaneMask<W> << (i * W);
  return (v & ~m) | ((x << (i * W)) & m);
}

enum class Src { kVec, kSc, kSci };
template <unsigned W, Src S>
uint32_t operand2(const H& h, const D& d) {
  if constexpr (S == Src::kVec) return h.x[d.rs2];
  else if constexpr (S == Src::kSc) return splat<W>(h.x[d.rs2]);
  else return splat<W>(static_cast<uint32_t>(d.imm));
}

/// Applies Op lane by lane; Op::f<W>(x, y) gets the raw (zero-extended) lanes.
template <class Op, unsigned W>
uint32_t map_lanes(uint32_t x, uint32_t y) {
  uint32_t r = 0;
  for (unsigned i = 0; i < kLanes<W>; ++i)
    r |= (static_cast<uint32_t>(Op::template f<W>(lane<W>(x, i), lane<W>(y, i))) & kLaneMask<W>) << (i * W);
  return r;
}
template <class Op, unsigned W, Src S>
void vop(H& h, const D& d) {
  h.x[d.rd] = map_lanes<Op, W>(h.x[d.rs1], operand2<W, S>(h, d));
}

template <unsigned W>
int32_t s(uint32_t x) {
  return sext(x, W);
}
constexpr uint32_t kTrue = 0xFFFFFFFFu;

struct Add { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return x + y; } };
struct Sub { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return x - y; } };
struct Avg {
  template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) {
    return static_cast<uint32_t>(s<W>(x + y) >> 1);
  }
};
struct Avgu {
  template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return ((x + y) & kLaneMask<W>) >> 1; }
};
struct Min { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return s<W>(x) < s<W>(y) ? x : y; } };
struct Minu { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return x < y ? x : y; } };
struct Max { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return s<W>(x) > s<W>(y) ? x : y; } };
struct Maxu { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return x > y ? x : y; } };
struct Srl { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return x >> (y & (W - 1)); } };
struct Sra {
  template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) {
    return static_cast<uint32_t>(s<W>(x) >> (y & (W - 1)));
  }
};
struct Sll { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return x << (y & (W - 1)); } };
struct Or { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return x | y; } };
struct Xor { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return x ^ y; } };
struct And { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return x & y; } };
struct Eq { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return x == y ? kTrue : 0; } };
struct Ne { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return x != y ? kTrue : 0; } };
struct Gt { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return s<W>(x) > s<W>(y) ? kTrue : 0; } };
struct Ge { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return s<W>(x) >= s<W>(y) ? kTrue : 0; } };
struct Lt { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return s<W>(x) < s<W>(y) ? kTrue : 0; } };
struct Le { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return s<W>(x) <= s<W>(y) ? kTrue : 0; } };
struct Gtu { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return x > y ? kTrue : 0; } };
struct Geu { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return x >= y ? kTrue : 0; } };
struct Ltu { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return x < y ? kTrue : 0; } };
struct Leu { template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) { return x <= y ? kTrue : 0; } };
/// Xgap8 div2/div4: exact sum or difference, arithmetic shift.
template <int Sign, unsigned Sh>
struct AddDiv {
  template <unsigned W> static uint32_t f(uint32_t x, uint32_t y) {
    return static_cast<uint32_t>((s<W>(x) + Sign * s<W>(y)) >> Sh);
  }
};

/// The sum of the lanes' products (S1/S2: x's / y's lanes signed), modulo 2^32. On SSE2 hosts one
/// pmaddwd multiplies 16-bit lanes and sums them in pairs, for bytes sign- or zero-extended to 16
/// bits and for signed halfwords: exact modulo 2^32, since each product fits 32 bits and only the
/// pair sum -32768 * -32768 * 2 wraps, to the same word. (Unsigned halfwords do not fit a signed 16-bit
/// lane: they take the generic loop.) These are the convolutions' inner loops (pv.sdotusp.b).
template <bool S1, bool S2, unsigned W>
uint32_t lane_dot(uint32_t x, uint32_t y) {
#if defined(__SSE2__)
  if constexpr (W == 8 || (S1 && S2)) {
    auto widen = [](uint32_t v, bool is_signed) {
      const __m128i r = _mm_cvtsi32_si128(static_cast<int>(v));
      if (W == 16) return r;
      return is_signed ? _mm_srai_epi16(_mm_unpacklo_epi8(r, r), 8) : _mm_unpacklo_epi8(r, _mm_setzero_si128());
    };
    const __m128i m = _mm_madd_epi16(widen(x, S1), widen(y, S2));
    if constexpr (W == 16) return static_cast<uint32_t>(_mm_cvtsi128_si32(m));
    return static_cast<uint32_t>(_mm_cvtsi128_si32(_mm_add_epi32(m, _mm_shuffle_epi32(m, 1))));
  }
#endif
  uint32_t sum = 0;
  for (unsigned i = 0; i < kLanes<W>; ++i) {
    int64_t p = int64_t{S1 ? slane<W>(x, i) : static_cast<int32_t>(lane<W>(x, i))} *
                int64_t{S2 ? slane<W>(y, i) : static_cast<int32_t>(lane<W>(y, i))};
    sum += static_cast<uint32_t>(p);
  }
  return sum;
}

/// Dot products: S1/S2 say whether rs1's / op2's lanes are signed; Acc adds rD.
template <bool S1, bool S2, bool Acc, unsigned W, Src S>
void dot(H& h, const D& d) {
  const uint32_t x = h.x[d.rs1], y = operand2<W, S>(h, d);
  h.x[d.rd] = (Acc ? h.x[d.rd] : 0) + lane_dot<S1, S2, W>(x, y);
}

/// Complex multiply, Q15 (re in [15:0], im in [31:16]), shifted by Sh.
template <Src S, unsigned Sh>
void cplxmul(H& h, const D& d) {
  const uint32_t x = h.x[d.rs1], y = operand2<16, S>(h, d);
  const int64_t ar = slane<16>(x, 0), ai = slane<16>(x, 1), br = slane<16>(y, 0), bi = slane<16>(y, 1);
  const uint32_t re = static_cast<uint32_t>((ar * br - ai * bi) >> Sh);
  const uint32_t im = static_cast<uint32_t>((ar * bi + ai * br) >> Sh);
  h.x[d.rd] = (re & 0xFFFF) | (im << 16);
}

/// (a - b) * -j: re' = a.im - b.im, im' = b.re - a.re, each shifted by Sh (exact difference).
template <unsigned Sh>
void subrotmj(H& h, const D& d) {
  const uint32_t x = h.x[d.rs1], y = h.x[d.rs2];
  const uint32_t re = static_cast<uint32_t>((slane<16>(x, 1) - slane<16>(y, 1)) >> Sh);
  const uint32_t im = static_cast<uint32_t>((slane<16>(y, 0) - slane<16>(x, 0)) >> Sh);
  h.x[d.rd] = (re & 0xFFFF) | (im << 16);
}


}  // namespace

#define XPULPV2_VEC6(name, Op)                                                                        \
  void pv_##name##_h(H& h, const D& d) { vop<Op, 16, Src::kVec>(h, d); }                            \
  void pv_##name##_sc_h(H& h, const D& d) { vop<Op, 16, Src::kSc>(h, d); }                          \
  void pv_##name##_sci_h(H& h, const D& d) { vop<Op, 16, Src::kSci>(h, d); }                        \
  void pv_##name##_b(H& h, const D& d) { vop<Op, 8, Src::kVec>(h, d); }                             \
  void pv_##name##_sc_b(H& h, const D& d) { vop<Op, 8, Src::kSc>(h, d); }                           \
  void pv_##name##_sci_b(H& h, const D& d) { vop<Op, 8, Src::kSci>(h, d); }
XPULPV2_VEC6(add, Add)
XPULPV2_VEC6(sub, Sub)
XPULPV2_VEC6(avg, Avg)
XPULPV2_VEC6(avgu, Avgu)
XPULPV2_VEC6(min, Min)
XPULPV2_VEC6(minu, Minu)
XPULPV2_VEC6(max, Max)
XPULPV2_VEC6(maxu, Maxu)
XPULPV2_VEC6(srl, Srl)
XPULPV2_VEC6(sra, Sra)
XPULPV2_VEC6(sll, Sll)
XPULPV2_VEC6(or, Or)
XPULPV2_VEC6(xor, Xor)
XPULPV2_VEC6(and, And)
XPULPV2_VEC6(cmpeq, Eq)
XPULPV2_VEC6(cmpne, Ne)
XPULPV2_VEC6(cmpgt, Gt)
XPULPV2_VEC6(cmpge, Ge)
XPULPV2_VEC6(cmplt, Lt)
XPULPV2_VEC6(cmple, Le)
XPULPV2_VEC6(cmpgtu, Gtu)
XPULPV2_VEC6(cmpgeu, Geu)
XPULPV2_VEC6(cmpltu, Ltu)
XPULPV2_VEC6(cmpleu, Leu)
#undef XPULPV2_VEC6

#define XPULPV2_DOT6(name, S1, S2, Acc)                                                                \
  void pv_##name##_h(H& h, const D& d) { dot<S1, S2, Acc, 16, Src::kVec>(h, d); }                    \
  void pv_##name##_sc_h(H& h, const D& d) { dot<S1, S2, Acc, 16, Src::kSc>(h, d); }                  \
  void pv_##name##_sci_h(H& h, const D& d) { dot<S1, S2, Acc, 16, Src::kSci>(h, d); }                \
  void pv_##name##_b(H& h, const D& d) { dot<S1, S2, Acc, 8, Src::kVec>(h, d); }                     \
  void pv_##name##_sc_b(H& h, const D& d) { dot<S1, S2, Acc, 8, Src::kSc>(h, d); }                   \
  void pv_##name##_sci_b(H& h, const D& d) { dot<S1, S2, Acc, 8, Src::kSci>(h, d); }
XPULPV2_DOT6(dotup, false, false, false)
XPULPV2_DOT6(dotusp, false, true, false)
XPULPV2_DOT6(dotsp, true, true, false)
XPULPV2_DOT6(sdotup, false, false, true)
XPULPV2_DOT6(sdotusp, false, true, true)
XPULPV2_DOT6(sdotsp, true, true, true)
#undef XPULPV2_DOT6

void pv_abs_h(H& h, const D& d) {
  uint32_t x = h.x[d.rs1], r = 0;
  for (unsigned i = 0; i < 2; ++i) r = put_lane<16>(r, i, static_cast<uint32_t>(std::abs(slane<16>(x, i))));
  h.x[d.rd] = r;
}
void pv_abs_b(H& h, const D& d) {
  uint32_t x = h.x[d.rs1], r = 0;
  for (unsigned i = 0; i < 4; ++i) r = put_lane<8>(r, i, static_cast<uint32_t>(std::abs(slane<8>(x, i))));
  h.x[d.rd] = r;
}

void pv_extract_h(H& h, const D& d) { h.x[d.rd] = static_cast<uint32_t>(slane<16>(h.x[d.rs1], d.imm & 1)); }
void pv_extract_b(H& h, const D& d) { h.x[d.rd] = static_cast<uint32_t>(slane<8>(h.x[d.rs1], d.imm & 3)); }
void pv_extractu_h(H& h, const D& d) { h.x[d.rd] = lane<16>(h.x[d.rs1], d.imm & 1); }
void pv_extractu_b(H& h, const D& d) { h.x[d.rd] = lane<8>(h.x[d.rs1], d.imm & 3); }
void pv_insert_h(H& h, const D& d) { h.x[d.rd] = put_lane<16>(h.x[d.rd], d.imm & 1, h.x[d.rs1]); }
void pv_insert_b(H& h, const D& d) { h.x[d.rd] = put_lane<8>(h.x[d.rd], d.imm & 3, h.x[d.rs1]); }

// Shuffles: lane k of rD takes lane sel[k] of rs1 (shuffle2: of rs1 or the old rD).
void pv_shuffle_h(H& h, const D& d) {
  const uint32_t x = h.x[d.rs1], sel = h.x[d.rs2];
  h.x[d.rd] = lane<16>(x, bit(sel, 0)) | (lane<16>(x, bit(sel, 16)) << 16);
}
void pv_shuffle_sci_h(H& h, const D& d) {
  const uint32_t x = h.x[d.rs1], sel = static_cast<uint32_t>(d.imm);
  h.x[d.rd] = lane<16>(x, bit(sel, 0)) | (lane<16>(x, bit(sel, 1)) << 16);
}
void pv_shuffle_b(H& h, const D& d) {
  const uint32_t x = h.x[d.rs1], sel = h.x[d.rs2];
  uint32_t r = 0;
  for (unsigned k = 0; k < 4; ++k) r |= lane<8>(x, bits(sel, 8 * k + 1, 8 * k)) << (8 * k);
  h.x[d.rd] = r;
}
namespace {
/// shufflei0..3: byte 3 takes rs1 byte N (the selector in funct5[1:0]); bytes 2..0 take the bytes
/// Imm6[5:4], Imm6[3:2], Imm6[1:0].
template <unsigned N>
void shufflei(H& h, const D& d) {
  const uint32_t x = h.x[d.rs1], sel = static_cast<uint32_t>(d.imm);
  h.x[d.rd] = lane<8>(x, bits(sel, 1, 0)) | (lane<8>(x, bits(sel, 3, 2)) << 8) |
              (lane<8>(x, bits(sel, 5, 4)) << 16) | (lane<8>(x, N) << 24);
}
}  // namespace
void pv_shufflei0_sci_b(H& h, const D& d) { shufflei<0>(h, d); }
void pv_shufflei1_sci_b(H& h, const D& d) { shufflei<1>(h, d); }
void pv_shufflei2_sci_b(H& h, const D& d) { shufflei<2>(h, d); }
void pv_shufflei3_sci_b(H& h, const D& d) { shufflei<3>(h, d); }
void pv_shuffle2_h(H& h, const D& d) {
  const uint32_t x = h.x[d.rs1], old = h.x[d.rd], sel = h.x[d.rs2];
  uint32_t r = 0;
  for (unsigned k = 0; k < 2; ++k)
    r |= lane<16>(bit(sel, 16 * k + 1) ? x : old, bit(sel, 16 * k)) << (16 * k);
  h.x[d.rd] = r;
}
void pv_shuffle2_b(H& h, const D& d) {
  const uint32_t x = h.x[d.rs1], old = h.x[d.rd], sel = h.x[d.rs2];
  uint32_t r = 0;
  for (unsigned k = 0; k < 4; ++k)
    r |= lane<8>(bit(sel, 8 * k + 2) ? x : old, bits(sel, 8 * k + 1, 8 * k)) << (8 * k);
  h.x[d.rd] = r;
}

void pv_pack_h(H& h, const D& d) { h.x[d.rd] = (h.x[d.rs1] << 16) | (h.x[d.rs2] & 0xFFFF); }
void pv_packhi_b(H& h, const D& d) {
  h.x[d.rd] = (h.x[d.rd] & 0xFFFF) | ((h.x[d.rs1] & 0xFF) << 24) | ((h.x[d.rs2] & 0xFF) << 16);
}
void pv_packlo_b(H& h, const D& d) {
  h.x[d.rd] = (h.x[d.rd] & 0xFFFF0000u) | ((h.x[d.rs1] & 0xFF) << 8) | (h.x[d.rs2] & 0xFF);
}
void pv_pack_h_h(H& h, const D& d) { h.x[d.rd] = (h.x[d.rs1] & 0xFFFF0000u) | (h.x[d.rs2] >> 16); }
void pv_pack_l_h(H& h, const D& d) { h.x[d.rd] = (h.x[d.rs1] << 16) | (h.x[d.rs2] & 0xFFFF); }

void pv_cplxmul_s(H& h, const D& d) { cplxmul<Src::kVec, 15>(h, d); }
void pv_cplxmul_sc_s(H& h, const D& d) { cplxmul<Src::kSc, 15>(h, d); }
void pv_cplxmul_sci_s(H& h, const D& d) { cplxmul<Src::kSci, 15>(h, d); }
void pv_cplxmul_s_div2(H& h, const D& d) { cplxmul<Src::kVec, 16>(h, d); }
void pv_cplxmul_s_div4(H& h, const D& d) { cplxmul<Src::kVec, 17>(h, d); }
void pv_subrotmj_h(H& h, const D& d) { subrotmj<0>(h, d); }
void pv_subrotmj_h_div2(H& h, const D& d) { subrotmj<1>(h, d); }
void pv_subrotmj_h_div4(H& h, const D& d) { subrotmj<2>(h, d); }
void pv_add_h_div2(H& h, const D& d) { h.x[d.rd] = map_lanes<AddDiv<1, 1>, 16>(h.x[d.rs1], h.x[d.rs2]); }
void pv_add_h_div4(H& h, const D& d) { h.x[d.rd] = map_lanes<AddDiv<1, 2>, 16>(h.x[d.rs1], h.x[d.rs2]); }
void pv_add_b_div2(H& h, const D& d) { h.x[d.rd] = map_lanes<AddDiv<1, 1>, 8>(h.x[d.rs1], h.x[d.rs2]); }
void pv_add_b_div4(H& h, const D& d) { h.x[d.rd] = map_lanes<AddDiv<1, 2>, 8>(h.x[d.rs1], h.x[d.rs2]); }
void pv_sub_h_div2(H& h, const D& d) { h.x[d.rd] = map_lanes<AddDiv<-1, 1>, 16>(h.x[d.rs1], h.x[d.rs2]); }
void pv_sub_h_div4(H& h, const D& d) { h.x[d.rd] = map_lanes<AddDiv<-1, 2>, 16>(h.x[d.rs1], h.x[d.rs2]); }
void pv_sub_b_div2(H& h, const D& d) { h.x[d.rd] = map_lanes<AddDiv<-1, 1>, 8>(h.x[d.rs1], h.x[d.rs2]); }
void pv_sub_b_div4(H& h, const D& d) { h.x[d.rd] = map_lanes<AddDiv<-1, 2>, 8>(h.x[d.rs1], h.x[d.rs2]); }

void pv_vitop_max(H& h, const D& d) {
  const uint32_t x = h.x[d.rs1], y = h.x[d.rs2];
  const bool vf0 = slane<16>(x, 1) <= slane<16>(y, 1), vf1 = slane<16>(x, 0) <= slane<16>(y, 0);
  h.vitop_flags = static_cast<uint8_t>((vf0 ? 1 : 0) | (vf1 ? 2 : 0));
  h.x[d.rd] = map_lanes<Max, 16>(x, y);
}
void pv_vitop_sel(H& h, const D& d) {
  const uint32_t x = h.x[d.rs1], y = h.x[d.rs2];
  const uint8_t f = h.vitop_flags;
  const uint32_t vf0 = f & 1, vf1 = (f >> 1) & 1;
  const uint32_t hi = ((lane<16>(vf0 ? y : x, 1) << 1) | vf0) & 0xFFFF;
  const uint32_t lo = ((lane<16>(vf1 ? y : x, 0) << 1) | vf1) & 0xFFFF;
  h.x[d.rd] = (hi << 16) | lo;
}
void pv_cplxconj_h(H& h, const D& d) {
  const uint32_t x = h.x[d.rs1];
  h.x[d.rd] = ((0u - (x >> 16)) << 16) | (x & 0xFFFF);
}

}  // namespace gap8::isa::xpulpv2

// Xpulpv2 memory rows: post-increment loads and stores (immediate and register increment),
// register-register addressing, p.elw, and the p. aliases of the RV32I loads/stores and of RV32M.
//
// Post-increment order (RTL18: the address update is written through the ALU port in EX, the load
// data through the WB port one stage later): every operand is read first, then rs1 is updated, then
// rD is written. So for a load with rD == rs1 the loaded value wins, and a store whose data register
// is rs1 stores the value before the increment.
#include <type_traits>

#include "isa/xpulpv2_sem.hpp"

namespace gap8::isa::xpulpv2 {

namespace {

using H = Hart;
using D = DecodedInsn;

inline uint32_t imm(const D& d) { return static_cast<uint32_t>(d.imm); }

/// rD = M[addr]; then (post-increment forms) rs1 = base + inc, loaded value last.
template <typename T>
void load_at(H& h, const D& d, uint32_t addr) {
  h.load_reg<T>(d.rd, addr);
}
// The post-increment forms are the inner loops' loads and stores: their fast path (RAM) makes the
// slow one (a device, an unmapped address) a tail call of the whole instruction, so that it saves
// no registers. Nothing is written before the fast path fails, so the slow path starts afresh.
template <typename T>
[[gnu::noinline]] void load_post_slow(H& h, const D& d, uint32_t inc) {
  using U = std::make_unsigned_t<T>;
  const uint32_t base = h.x[d.rs1];
  const U v = h.load<U>(base);
  h.x[d.rs1] = base + inc;
  h.x[d.rd] = widen<T>(v);
}
template <typename T>
void load_post(H& h, const D& d, uint32_t inc) {
  using U = std::make_unsigned_t<T>;
  const uint32_t base = h.x[d.rs1];
  U v;
  if (!h.load_fast<U>(base, v)) [[unlikely]]
    return load_post_slow<T>(h, d, inc);
  h.x[d.rs1] = base + inc;
  h.x[d.rd] = widen<T>(v);
}
template <typename T>
[[gnu::noinline]] void store_post_slow(H& h, const D& d, uint32_t inc) {
  const uint32_t base = h.x[d.rs1];
  const T v = static_cast<T>(h.x[d.rs2]);
  h.store<T>(base, v);
  h.x[d.rs1] = base + inc;
}
template <typename T>
void store_post(H& h, const D& d, uint32_t inc) {
  const uint32_t base = h.x[d.rs1];
  const T v = static_cast<T>(h.x[d.rs2]);
  if (!h.store_fast<T>(base, v)) [[unlikely]]
    return store_post_slow<T>(h, d, inc);
  h.x[d.rs1] = base + inc;
}

}  // namespace

// Loads: immediate post-increment, register-register, register post-increment.
#define XPULPV2_LOAD(name, T)                                                                      \
  void alias_##name(H& h, const D& d) { load_at<T>(h, d, h.x[d.rs1] + imm(d)); }                  \
  void p_##name##_pi(H& h, const D& d) { load_post<T>(h, d, imm(d)); }                             \
  void p_##name##_rr(H& h, const D& d) { load_at<T>(h, d, h.x[d.rs1] + h.x[d.rs2]); }             \
  void p_##name##_rrpi(H& h, const D& d) { load_post<T>(h, d, h.x[d.rs2]); }
XPULPV2_LOAD(lb, int8_t)
XPULPV2_LOAD(lbu, uint8_t)
XPULPV2_LOAD(lh, int16_t)
XPULPV2_LOAD(lhu, uint16_t)
XPULPV2_LOAD(lw, uint32_t)
#undef XPULPV2_LOAD

// Stores: the offset / increment register rs3 is the rd field (bits 11:7).
#define XPULPV2_STORE(name, T)                                                                     \
  void alias_##name(H& h, const D& d) { h.store<T>(h.x[d.rs1] + imm(d), static_cast<T>(h.x[d.rs2])); } \
  void p_##name##_pi(H& h, const D& d) { store_post<T>(h, d, imm(d)); }                            \
  void p_##name##_rr(H& h, const D& d) {                                                           \
    h.store<T>(h.x[d.rs1] + h.x[d.rs3], static_cast<T>(h.x[d.rs2]));                               \
  }                                                                                                \
  void p_##name##_rrpi(H& h, const D& d) { store_post<T>(h, d, h.x[d.rs3]); }
XPULPV2_STORE(sb, uint8_t)
XPULPV2_STORE(sh, uint16_t)
XPULPV2_STORE(sw, uint32_t)
#undef XPULPV2_STORE

// p.elw: the event-unit load. For now a plain 32-bit load; the event unit makes it sleep later
// (tag kElw gives it its own timing class).
void p_elw(H& h, const D& d) { h.x[d.rd] = h.load<uint32_t>(h.x[d.rs1] + imm(d)); }

// RV32M under p. names. The base table decodes these words first, so these run only if a decoder
// is built from the extension table alone; they repeat the RV32M results exactly.
void alias_mul(H& h, const D& d) { h.x[d.rd] = h.x[d.rs1] * h.x[d.rs2]; }
void alias_mulh(H& h, const D& d) {
  int64_t p = int64_t{as_signed(h.x[d.rs1])} * int64_t{as_signed(h.x[d.rs2])};
  h.x[d.rd] = static_cast<uint32_t>(static_cast<uint64_t>(p) >> 32);
}
void alias_mulhu(H& h, const D& d) {
  h.x[d.rd] = static_cast<uint32_t>((uint64_t{h.x[d.rs1]} * uint64_t{h.x[d.rs2]}) >> 32);
}
void alias_mulhsu(H& h, const D& d) {
  uint64_t p = static_cast<uint64_t>(int64_t{as_signed(h.x[d.rs1])}) * uint64_t{h.x[d.rs2]};
  h.x[d.rd] = static_cast<uint32_t>(p >> 32);
}
void alias_div(H& h, const D& d) {
  uint32_t a = h.x[d.rs1], b = h.x[d.rs2];
  if (b == 0) h.x[d.rd] = 0xFFFFFFFFu;
  else if (a == 0x80000000u && b == 0xFFFFFFFFu) h.x[d.rd] = a;
  else h.x[d.rd] = static_cast<uint32_t>(as_signed(a) / as_signed(b));
}
void alias_divu(H& h, const D& d) {
  uint32_t b = h.x[d.rs2];
  h.x[d.rd] = b == 0 ? 0xFFFFFFFFu : h.x[d.rs1] / b;
}
void alias_rem(H& h, const D& d) {
  uint32_t a = h.x[d.rs1], b = h.x[d.rs2];
  if (b == 0) h.x[d.rd] = a;
  else if (a == 0x80000000u && b == 0xFFFFFFFFu) h.x[d.rd] = 0;
  else h.x[d.rd] = static_cast<uint32_t>(as_signed(a) % as_signed(b));
}
void alias_remu(H& h, const D& d) {
  uint32_t b = h.x[d.rs2];
  h.x[d.rd] = b == 0 ? h.x[d.rs1] : h.x[d.rs1] % b;
}

}  // namespace gap8::isa::xpulpv2

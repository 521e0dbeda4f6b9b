// RV32M: multiply and divide, with the spec's results for division by zero and overflow.
#include "isa/hart.hpp"
#include "isa/tables.hpp"

namespace gap8::isa {

namespace {

using H = Hart;
using D = DecodedInsn;
using namespace tag;
using F = Format;

inline int64_t s64(uint32_t v) { return static_cast<int32_t>(v); }
inline uint64_t u64(uint32_t v) { return v; }
constexpr uint32_t kIntMin = 0x80000000u;

constexpr InsnDef kRows[] = {
    {"mul", 0x02000033, 0xfe00707f, F::kR, kMul,
     [](H& h, const D& d) { h.x[d.rd] = h.x[d.rs1] * h.x[d.rs2]; }},
    {"mulh", 0x02001033, 0xfe00707f, F::kR, kMulH,
     [](H& h, const D& d) {
       h.x[d.rd] = static_cast<uint32_t>(static_cast<uint64_t>(s64(h.x[d.rs1]) * s64(h.x[d.rs2])) >> 32);
     }},
    {"mulhsu", 0x02002033, 0xfe00707f, F::kR, kMulH,
     [](H& h, const D& d) {
       // signed x unsigned: the 64-bit product of a signed 33-bit and an unsigned 32-bit value
       // wraps correctly in two's complement.
       uint64_t p = static_cast<uint64_t>(s64(h.x[d.rs1])) * u64(h.x[d.rs2]);
       h.x[d.rd] = static_cast<uint32_t>(p >> 32);
     }},
    {"mulhu", 0x02003033, 0xfe00707f, F::kR, kMulH,
     [](H& h, const D& d) { h.x[d.rd] = static_cast<uint32_t>((u64(h.x[d.rs1]) * u64(h.x[d.rs2])) >> 32); }},
    {"div", 0x02004033, 0xfe00707f, F::kR, kDiv,
     [](H& h, const D& d) {
       uint32_t a = h.x[d.rs1], b = h.x[d.rs2];
       if (b == 0) h.x[d.rd] = 0xFFFFFFFFu;
       else if (a == kIntMin && b == 0xFFFFFFFFu) h.x[d.rd] = kIntMin;
       else h.x[d.rd] = static_cast<uint32_t>(static_cast<int32_t>(a) / static_cast<int32_t>(b));
     }},
    {"divu", 0x02005033, 0xfe00707f, F::kR, kDiv,
     [](H& h, const D& d) {
       uint32_t b = h.x[d.rs2];
       h.x[d.rd] = b == 0 ? 0xFFFFFFFFu : h.x[d.rs1] / b;
     }},
    {"rem", 0x02006033, 0xfe00707f, F::kR, kDiv,
     [](H& h, const D& d) {
       uint32_t a = h.x[d.rs1], b = h.x[d.rs2];
       if (b == 0) h.x[d.rd] = a;
       else if (a == kIntMin && b == 0xFFFFFFFFu) h.x[d.rd] = 0;
       else h.x[d.rd] = static_cast<uint32_t>(static_cast<int32_t>(a) % static_cast<int32_t>(b));
     }},
    {"remu", 0x02007033, 0xfe00707f, F::kR, kDiv,
     [](H& h, const D& d) {
       uint32_t b = h.x[d.rs2];
       h.x[d.rd] = b == 0 ? h.x[d.rs1] : h.x[d.rs1] % b;
     }},
};

}  // namespace

std::span<const InsnDef> rv32m_rows() { return kRows; }

}  // namespace gap8::isa

#include "sim/debug/target_description.hpp"

#include <fmt/format.h>

namespace gap8::debug {

namespace {
constexpr CsrReg kCsrs[] = {
    {"mstatus", 0x300, true},   {"misa", 0x301, false},     {"mie", 0x304, true},
    {"mtvec", 0x305, true},     {"mscratch", 0x340, true},  {"mepc", 0x341, true},
    {"mcause", 0x342, true},    {"mtval", 0x343, true},     {"mip", 0x344, false},
    {"mcycle", 0xB00, false},   {"minstret", 0xB02, false}, {"mhartid", 0xF14, false},
    {"lpstart0", 0x7B0, true},  {"lpend0", 0x7B1, true},    {"lpcount0", 0x7B2, true},
    {"lpstart1", 0x7B4, true},  {"lpend1", 0x7B5, true},    {"lpcount1", 0x7B6, true},
};
constexpr const char* kXNames[32] = {"zero", "ra", "sp", "gp", "tp",  "t0",  "t1", "t2",
                                     "fp",   "s1", "a0", "a1", "a2",  "a3",  "a4", "a5",
                                     "a6",   "a7", "s2", "s3", "s4",  "s5",  "s6", "s7",
                                     "s8",   "s9", "s10", "s11", "t3", "t4", "t5", "t6"};

std::string make_xml() {
  std::string x =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE target SYSTEM \"gdb-target.dtd\">\n<target version=\"1.0\">\n"
      "  <architecture>riscv:rv32</architecture>\n  <feature name=\"org.gnu.gdb.riscv.cpu\">\n";
  for (unsigned r = 0; r < 32; ++r) {
    const char* type = (r == 1) ? "code_ptr" : (r == 2 || r == 8) ? "data_ptr" : "int";
    fmt::format_to(std::back_inserter(x), "    <reg name=\"{}\" bitsize=\"32\" type=\"{}\" regnum=\"{}\"/>\n",
                   kXNames[r], type, r);
  }
  fmt::format_to(std::back_inserter(x),
                 "    <reg name=\"pc\" bitsize=\"32\" type=\"code_ptr\" regnum=\"{}\"/>\n  </feature>\n"
                 "  <feature name=\"org.gnu.gdb.riscv.csr\">\n",
                 kPcRegnum);
  unsigned n = kFirstCsrRegnum;
  for (const CsrReg& c : kCsrs)
    fmt::format_to(std::back_inserter(x),
                   "    <reg name=\"{}\" bitsize=\"32\" type=\"int\" regnum=\"{}\" group=\"csr\"/>\n", c.name,
                   n++);
  x += "  </feature>\n</target>\n";
  return x;
}
}  // namespace

std::span<const CsrReg> debug_csrs() { return kCsrs; }
unsigned debug_register_count() { return kFirstCsrRegnum + static_cast<unsigned>(std::size(kCsrs)); }

const std::string& target_xml() {
  static const std::string xml = make_xml();
  return xml;
}

}  // namespace gap8::debug

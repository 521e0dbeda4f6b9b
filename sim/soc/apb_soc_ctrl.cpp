#include "sim/soc/apb_soc_ctrl.hpp"

#include <fmt/format.h>

#include "sim/soc/memory_map.hpp"
#include "sim/soc/soc_event_generator.hpp"

namespace gap8::soc {

namespace {
constexpr uint32_t kInfo = 0x00, kCoreStatusRo = 0xC0;
constexpr uint32_t kInfoValue = (8u << 16) | 1u;  // 8 cluster cores, 1 cluster

std::vector<RegName> build_names() {
  std::vector<RegName> t = {{0x00, "INFO"},         {0x04, "FCBOOT"},       {0x08, "FCFETCH"},
                            {0x0C, "CL_ISOLATE"},   {0x60, "REG_GPIO_ISO"}, {0x64, "REG_CAM_ISO"},
                            {0x68, "REG_LVDS_ISO"}, {0x70, "CL_BYPASS"},    {0x74, "JTAGREG"},
                            {0x78, "L2_SLEEP"},     {0x7C, "SLEEP_CTRL"},   {0xA0, "CORESTATUS"},
                            {0xC0, "CORESTATUS_RO"}, {0x100, "SAFE_PMU_RAR"}, {0x104, "SAFE_PMU_SLEEPCTRL"},
                            {0x108, "SAFE_PMU_FORCE"}, {0x160, "SAFE_PADSLEEP"}};
  static const char* const padfun[] = {"PADFUN0", "PADFUN1", "PADFUN2", "PADFUN3"};
  static const char* const safe_padfun[] = {"SAFE_PADFUN0", "SAFE_PADFUN1", "SAFE_PADFUN2", "SAFE_PADFUN3"};
  static const char* const sleeppad[] = {"SAFE_SLEEPPADCFG0", "SAFE_SLEEPPADCFG1", "SAFE_SLEEPPADCFG2",
                                         "SAFE_SLEEPPADCFG3"};
  static const char* const padcfg[] = {"PADCFG0", "PADCFG1", "PADCFG2",  "PADCFG3",  "PADCFG4",  "PADCFG5",
                                       "PADCFG6", "PADCFG7", "PADCFG8",  "PADCFG9",  "PADCFG10", "PADCFG11",
                                       "PADCFG12", "PADCFG13", "PADCFG14", "PADCFG15"};
  static const char* const safe_padcfg[] = {
      "SAFE_PADCFG0", "SAFE_PADCFG1", "SAFE_PADCFG2",  "SAFE_PADCFG3",  "SAFE_PADCFG4",  "SAFE_PADCFG5",
      "SAFE_PADCFG6", "SAFE_PADCFG7", "SAFE_PADCFG8",  "SAFE_PADCFG9",  "SAFE_PADCFG10", "SAFE_PADCFG11",
      "SAFE_PADCFG12", "SAFE_PADCFG13", "SAFE_PADCFG14", "SAFE_PADCFG15"};
  for (uint32_t i = 0; i < 4; ++i) {
    t.push_back({0x10 + 4 * i, padfun[i]});
    t.push_back({0x140 + 4 * i, safe_padfun[i]});
    t.push_back({0x150 + 4 * i, sleeppad[i]});
  }
  for (uint32_t i = 0; i < 16; ++i) {
    t.push_back({0x20 + 4 * i, padcfg[i]});
    t.push_back({0x180 + 4 * i, safe_padcfg[i]});
  }
  return t;
}
}  // namespace

const std::vector<RegName>& ApbSocCtrl::reg_names() {
  static const std::vector<RegName> t = build_names();
  return t;
}

uint32_t ApbSocCtrl::read(uint32_t offset, unsigned size, const memory::Initiator& who) {
  uint32_t reg = offset & ~3u;
  if (find_reg_name(reg_names(), reg) == nullptr && report_ != nullptr) {
    report_->unmodelled("APB SoC control", kApbSocCtrlBase + offset, nullptr, false, 0, who);
    return 0;
  }
  uint32_t word = regs_[(reg >> 2) & (regs_.size() - 1)];
  if (reg == kInfo) word = kInfoValue;
  if (reg == kJtagReg) word = 0;  // the external (bridge) half: no debug bridge
  if (reg == kCoreStatusRo) word = regs_[kApbCoreStatus / 4];
  uint32_t v = word >> (8 * (offset & 3));
  return size == 4 ? v : (v & ((1u << (8 * size)) - 1));
}

void ApbSocCtrl::write(uint32_t offset, uint32_t value, unsigned size, const memory::Initiator& who) {
  uint32_t reg = offset & ~3u;
  if (find_reg_name(reg_names(), reg) == nullptr && report_ != nullptr) {
    report_->unmodelled("APB SoC control", kApbSocCtrlBase + offset, nullptr, true, value, who);
    return;
  }
  if (reg == kInfo || reg == kCoreStatusRo) return;  // read-only
  uint32_t& word = regs_[(reg >> 2) & (regs_.size() - 1)];
  uint32_t old = word;
  uint32_t shift = 8 * (offset & 3);
  uint32_t mask = size == 4 ? 0xFFFFFFFFu : (((1u << (8 * size)) - 1) << shift);
  word = (word & ~mask) | ((value << shift) & mask);
  if (reg == kClBypass && soc_event_) {
    uint64_t now = now_ps_ ? now_ps_(who) : 0;
    uint32_t changed = old ^ word;
    if (changed & (1u << 10)) soc_event_(soc_event::kClusterClock, now);
    if (changed & (1u << 3)) soc_event_(soc_event::kClusterPower, now);
  }
  if (reg == kApbCoreStatus && (word & 0x80000000u)) on_exit_(word & 0x7FFFFFFFu);
}

}  // namespace gap8::soc

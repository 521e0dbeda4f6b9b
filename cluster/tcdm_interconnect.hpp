// The cluster's logarithmic interconnect in front of the 16 TCDM banks.
//
// Protocol (GVSoC l1_interleaver_impl.cpp; PULP-Dronet V2 paper: "one of the colliding accesses is stalled for
// one cycle"): the 64 KB TCDM is 16 word-interleaved banks, bank = (address >> 2) & 15. Each bank
// serves one access per cycle. Every cycle runs in fixed phases:
//   1. post:      each requester (a core, a DMA port, the FC through cluster/tcdm_port.hpp) posts at
//                 most one request;
//   2. arbitrate: per bank, one requester is granted, round-robin: the bank's priority pointer
//                 starts after the last requester it granted;
//   3. observe:   the losers stall one cycle and post again the next cycle;
//   4. commit:    granted accesses execute.
// Because only one access per bank is granted per cycle and two accesses to the same word are in
// the same bank, the result never depends on the order in which requesters were visited.
#pragma once

#include <array>
#include <cstdint>

namespace gap8::cluster {

class TcdmInterconnect {
 public:
  static constexpr unsigned kBanks = 16;
  static constexpr unsigned kMaxRequesters = 32;

  explicit TcdmInterconnect(unsigned requesters);

  static unsigned bank_of(uint32_t addr) { return (addr >> 2) & (kBanks - 1); }

  /// Phase 1: requester r wants bank b this cycle.
  void post(unsigned requester, unsigned bank) {
    requests_[bank] |= 1u << requester;
    busy_banks_ |= 1u << bank;
  }
  /// Phases 2-3: grants one requester per requested bank; returns the mask of requesters that lost
  /// (they must retry next cycle). Clears the posted requests.
  uint32_t arbitrate();
  /// Phases 1-3 in one for requesters that all want different banks (bank_of_requester[r] for each
  /// r in `requesters`; nothing posted): each is granted. Exactly post() of each, then arbitrate().
  void grant_distinct(uint32_t requesters, const std::array<uint8_t, kMaxRequesters>& bank_of_requester) {
    for (uint32_t r = requesters; r != 0; r &= r - 1) {
      const unsigned q = static_cast<unsigned>(__builtin_ctz(r));
      next_priority_[bank_of_requester[q]] = static_cast<uint8_t>(q + 1);
    }
  }
  /// Drops the posted requests without arbitrating (a cycle with a single requester).
  void clear() {
    for (uint32_t b = busy_banks_; b != 0; b &= b - 1) requests_[static_cast<unsigned>(__builtin_ctz(b))] = 0;
    busy_banks_ = 0;
  }

  // No counters here: the cluster counts every access per core and bank (Cluster::bank_accesses)
  // and every lost cycle as the core's TCDM-conflict stall, from arbitrate()'s masks.
  unsigned requesters() const { return nreq_; }

 private:
  unsigned nreq_;
  std::array<uint32_t, kBanks> requests_{};
  /// Round-robin pointer per bank: the last winner + 1, nreq_ standing for 0 (no requester is at or
  /// after nreq_, so the search wraps to the lowest one: the same grant, with no wrap to compute).
  std::array<uint8_t, kBanks> next_priority_{};
  uint32_t busy_banks_ = 0;
};

}  // namespace gap8::cluster

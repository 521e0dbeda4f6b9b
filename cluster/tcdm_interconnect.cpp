#include "cluster/tcdm_interconnect.hpp"

#include <bit>
#include <stdexcept>

namespace gap8::cluster {

TcdmInterconnect::TcdmInterconnect(unsigned requesters) : nreq_(requesters), requesters_(requesters) {
  if (requesters == 0 || requesters > kMaxRequesters)
    throw std::invalid_argument("TcdmInterconnect: 1..32 requesters");
}

uint32_t TcdmInterconnect::arbitrate() {
  uint32_t losers = 0;
  uint32_t banks = busy_banks_;
  while (banks != 0) {
    unsigned b = static_cast<unsigned>(std::countr_zero(banks));
    banks &= banks - 1;
    uint32_t req = requests_[b];
    requests_[b] = 0;
    unsigned winner;
    if ((req & (req - 1)) == 0) {
      winner = static_cast<unsigned>(std::countr_zero(req));
    } else {
      // First requester at or after the bank's priority pointer, wrapping around.
      unsigned p = next_priority_[b];
      uint32_t at_or_after = req & ~((1u << p) - 1u);
      winner = static_cast<unsigned>(std::countr_zero(at_or_after != 0 ? at_or_after : req));
      uint32_t lost = req & ~(1u << winner);
      losers |= lost;
      for (uint32_t l = lost; l != 0; l &= l - 1) {
        ++banks_[b].conflicts;
        ++requesters_[static_cast<unsigned>(std::countr_zero(l))].conflicts;
      }
    }
    next_priority_[b] = static_cast<uint8_t>(winner + 1 == nreq_ ? 0 : winner + 1);  // no division
    ++banks_[b].accesses;
    ++requesters_[winner].accesses;
  }
  busy_banks_ = 0;
  return losers;
}

}  // namespace gap8::cluster

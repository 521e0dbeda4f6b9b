#include "cluster/tcdm_interconnect.hpp"

#include <bit>
#include <stdexcept>

namespace gap8::cluster {

TcdmInterconnect::TcdmInterconnect(unsigned requesters) : nreq_(requesters) {
  if (requesters == 0 || requesters > kMaxRequesters)
    throw std::invalid_argument("TcdmInterconnect: 1..32 requesters");
}

uint32_t TcdmInterconnect::arbitrate() {
  uint32_t losers = 0;
  for (uint32_t banks = busy_banks_; banks != 0; banks &= banks - 1) {
    const unsigned b = static_cast<unsigned>(std::countr_zero(banks));
    const uint32_t req = requests_[b];
    requests_[b] = 0;
    unsigned winner = static_cast<unsigned>(std::countr_zero(req));
    if ((req & (req - 1)) != 0) [[unlikely]] {
      // The first requester at or after the bank's priority pointer, wrapping around.
      const uint32_t at_or_after = static_cast<uint32_t>(req & ~((uint64_t{1} << next_priority_[b]) - 1));
      if (at_or_after != 0) winner = static_cast<unsigned>(std::countr_zero(at_or_after));
      losers |= req & ~(1u << winner);
    }
    next_priority_[b] = static_cast<uint8_t>(winner + 1);
  }
  busy_banks_ = 0;
  return losers;
}

}  // namespace gap8::cluster

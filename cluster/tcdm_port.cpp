#include "cluster/tcdm_port.hpp"

#include <cstring>

#include "cluster/cluster.hpp"
#include "sim/core/core.hpp"

namespace gap8::cluster {

uint32_t TcdmPort::serve(uint32_t offset, uint32_t value, unsigned size, bool write) {
  ++stats_.accesses;
  if (write) {
    std::memcpy(tcdm_.data() + offset, &value, size);
    tcdm_.note_store(offset, size);  // code in L1 is re-decoded
    return 0;
  }
  uint32_t v = 0;
  std::memcpy(&v, tcdm_.data() + offset, size);
  return v;
}

uint32_t TcdmPort::access(uint32_t offset, uint32_t value, unsigned size, bool write,
                          const memory::Initiator& who) {
  if (fc_ == nullptr || who.core_index != 0) return serve(offset, value, size, write);
  uint64_t asked = 0, granted = 0;
  if (cluster_.take_external_grant(asked, granted)) {
    // The replay of the instruction whose request the cluster has now granted (step 3).
    ++stats_.arbitrated;
    const uint64_t lost = granted - asked;
    stats_.conflict_cycles += lost;
    if (lost != 0) fc_->stall(to_fc_cycles_(lost), &sim::CoreStats::tcdm_conflict);
    return serve(offset, value, size, write);
  }
  if (cluster_.external_pending()) {
    fc_->retry();  // not granted yet (the SoC runs the cluster first): keep waiting
    return 0;
  }
  const uint64_t c = cluster_.external_cycle_now();
  if (!cluster_.busy()) return serve(offset, value, size, write);  // nothing can contend (step 1)
  if (cluster_.now() > c) {
    ++stats_.late;
    return serve(offset, value, size, write);
  }
  cluster_.post_external(c, TcdmInterconnect::bank_of(offset));  // step 2
  fc_->retry();
  return 0;
}

}  // namespace gap8::cluster

// The TCDM interconnect alone, driven by a scripted list of requests per cycle and checked against
// an expected grant log.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "cluster/tcdm_interconnect.hpp"

using gap8::cluster::TcdmInterconnect;

namespace {

struct Request {
  unsigned requester;
  unsigned bank;
};

using BankLosses = std::array<unsigned, TcdmInterconnect::kBanks>;

// Runs the script: each cycle's requests, plus the retries of the previous cycle's losers (a loser
// keeps its bank, as a stalled core does). Returns the grant log, one "cycle:requester@bank" entry
// per grant, in bank order within a cycle; `losses` (if given) counts the lost requests per bank.
std::vector<std::string> run(TcdmInterconnect& x, const std::vector<std::vector<Request>>& script,
                             BankLosses* losses = nullptr, unsigned extra_cycles = 8) {
  std::vector<std::string> log;
  std::vector<Request> pending;
  for (unsigned cycle = 0; cycle < script.size() + extra_cycles; ++cycle) {
    std::vector<Request> now = pending;
    if (cycle < script.size()) now.insert(now.end(), script[cycle].begin(), script[cycle].end());
    if (now.empty()) continue;
    for (const Request& r : now) x.post(r.requester, r.bank);
    uint32_t losers = x.arbitrate();
    pending.clear();
    std::vector<std::pair<unsigned, unsigned>> granted;  // (bank, requester)
    for (const Request& r : now) {
      if (losers & (1u << r.requester)) {
        pending.push_back(r);
        if (losses != nullptr) ++(*losses)[r.bank];
      } else
        granted.push_back({r.bank, r.requester});
    }
    std::sort(granted.begin(), granted.end());
    for (auto [b, q] : granted) log.push_back(std::to_string(cycle) + ":" + std::to_string(q) + "@" + std::to_string(b));
  }
  return log;
}

}  // namespace

TEST(TcdmInterconnect, BankOfIsWordInterleaved) {
  EXPECT_EQ(TcdmInterconnect::bank_of(0x10000000), 0u);
  EXPECT_EQ(TcdmInterconnect::bank_of(0x10000004), 1u);
  EXPECT_EQ(TcdmInterconnect::bank_of(0x1000003C), 15u);
  EXPECT_EQ(TcdmInterconnect::bank_of(0x10000040), 0u);
  EXPECT_EQ(TcdmInterconnect::bank_of(0x10000007), 1u);  // byte inside word 1
}

TEST(TcdmInterconnect, DistinctBanksAreAllGrantedInOneCycle) {
  TcdmInterconnect x(8);
  std::vector<std::vector<Request>> script = {{{0, 0}, {1, 1}, {2, 2}, {3, 15}}};
  BankLosses losses{};
  EXPECT_EQ(run(x, script, &losses), (std::vector<std::string>{"0:0@0", "0:1@1", "0:2@2", "0:3@15"}));
  EXPECT_EQ(losses, BankLosses{});
}

TEST(TcdmInterconnect, GrantDistinctIsPostThenArbitrate) {
  // Two interconnects see the same cycles of distinct-bank requests, one through post() and
  // arbitrate(), the other through grant_distinct(); then the same conflicting cycles, whose grants
  // show the round-robin pointers. The grants must agree.
  TcdmInterconnect a(8), b(8);
  const std::vector<std::vector<Request>> distinct = {{{0, 3}, {5, 7}, {6, 0}}, {{1, 3}, {2, 4}}, {{7, 7}, {4, 3}, {3, 12}}};
  for (const auto& cycle : distinct) {
    std::array<uint8_t, TcdmInterconnect::kMaxRequesters> banks{};
    uint32_t requesters = 0;
    for (const Request& r : cycle) {
      a.post(r.requester, r.bank);
      banks[r.requester] = static_cast<uint8_t>(r.bank);
      requesters |= 1u << r.requester;
    }
    EXPECT_EQ(a.arbitrate(), 0u);
    b.grant_distinct(requesters, banks);
  }
  const std::vector<std::vector<Request>> conflicts = {{{0, 3}, {2, 3}, {5, 3}, {6, 7}, {3, 7}, {1, 0}, {7, 0}}};
  const auto log = run(a, conflicts);
  EXPECT_EQ(run(b, conflicts), log);
  EXPECT_EQ(log.front(), "0:7@0");  // bank 0 last granted 6
  EXPECT_EQ(log[1], "0:5@3");  // bank 3 last granted 4
  EXPECT_EQ(log[2], "0:3@7");  // bank 7 last granted 7: the pointer wraps
}

TEST(TcdmInterconnect, OneBankServesOnePerCycleRoundRobin) {
  TcdmInterconnect x(8);
  // Cores 0..3 all want bank 5 in cycle 0: granted one per cycle, in round-robin order from the
  // bank's pointer (0 at reset); each loser retries until granted.
  std::vector<std::vector<Request>> script = {{{0, 5}, {1, 5}, {2, 5}, {3, 5}}};
  BankLosses losses{};
  EXPECT_EQ(run(x, script, &losses), (std::vector<std::string>{"0:0@5", "1:1@5", "2:2@5", "3:3@5"}));
  // Conflicts: 3 losers in cycle 0, 2 in cycle 1, 1 in cycle 2.
  EXPECT_EQ(losses[5], 6u);
}

TEST(TcdmInterconnect, PriorityPointerMovesPastTheLastWinner) {
  TcdmInterconnect x(4);
  // Cycle 0: 1 and 2 contend -> 1 wins (pointer 0). Cycle 1: 2 retries alone -> wins, pointer 3.
  // Cycle 3: 0, 1 and 3 contend -> 3 wins (first at or after pointer 3), then 0, then 1.
  std::vector<std::vector<Request>> script = {{{1, 7}, {2, 7}}, {}, {}, {{0, 7}, {1, 7}, {3, 7}}};
  EXPECT_EQ(run(x, script), (std::vector<std::string>{"0:1@7", "1:2@7", "3:3@7", "4:0@7", "5:1@7"}));
}

TEST(TcdmInterconnect, NewRequestersCompeteWithRetries) {
  TcdmInterconnect x(4);
  // Cycle 0: 0 and 1 on bank 2 -> 0 wins. Cycle 1: 1 retries, 2 arrives -> pointer is 1: 1 wins.
  // Cycle 2: 2 retries, 0 arrives -> pointer 2: 2 wins. Cycle 3: 0 alone.
  std::vector<std::vector<Request>> script = {{{0, 2}, {1, 2}}, {{2, 2}}, {{0, 2}}};
  EXPECT_EQ(run(x, script), (std::vector<std::string>{"0:0@2", "1:1@2", "2:2@2", "3:0@2"}));
}

TEST(TcdmInterconnect, IndependentBanksArbitrateIndependently) {
  TcdmInterconnect x(8);
  std::vector<std::vector<Request>> script = {{{0, 3}, {1, 3}, {2, 4}, {3, 4}, {4, 4}}};
  BankLosses losses{};
  EXPECT_EQ(run(x, script, &losses),
            (std::vector<std::string>{"0:0@3", "0:2@4", "1:1@3", "1:3@4", "2:4@4"}));
  EXPECT_EQ(losses[3], 1u);
  EXPECT_EQ(losses[4], 3u);
}

TEST(TcdmInterconnect, RejectsBadRequesterCounts) {
  EXPECT_THROW(TcdmInterconnect(0), std::invalid_argument);
  EXPECT_THROW(TcdmInterconnect(33), std::invalid_argument);
}

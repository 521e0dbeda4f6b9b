// A GDB remote-protocol server for a simulated GAP8: `gap8sim --gdb PORT program.elf`.
//
// What GDB sees: one process whose threads are the cores, thread 1 = FC, 2..9 = CL0..CL7; each
// thread's registers are x0-x31, pc and the CSRs of sim/debug/target_description.hpp (the
// hardware-loop registers included); memory is the selected thread's own view of the address
// space (so 0x0 is the FC TCDM for thread 1 and the cluster L1 for threads 2-9).
//
// All-stop mode. While the target runs, every core advances as in a run without a debugger:
// breakpoints, watchpoints, single steps and Ctrl-C are checked by this object as an observer of
// retired instructions (sim/observer.hpp), never by changing what a core executes or when, and the
// SoC stops at points from which it resumes exactly (Gap8Soc::debug_break). So simulated time and
// every cycle count are the same with and without the debugger (ctest debug.cycles_unchanged).
// Consequences of that rule:
//  - A single step of thread T runs the whole chip until T retires one instruction; the other
//    cores run alongside (holding them would change the timing). A step of a sleeping or halted
//    core lasts until it runs again.
//  - Breakpoints (Z0 software and Z1 hardware alike) are a set of PCs: no instruction is patched.
//    A core stops before the instruction at a breakpoint. When several cores reach breakpoints in
//    the same stop, the first is reported; the others are reported one per `continue` without
//    running (a step discards them).
//  - Watchpoints (Z2 write, Z3 read, Z4 access; any length) stop after the load or store that
//    touches the range has executed, and report its address.
//  - mcycle and minstret are read-only to GDB.
// Memory: RAM windows (L2, FC TCDM, cluster L1, ROM) are read and written directly (no latency, no
// counter, decoded instructions of written code are dropped). Peripheral registers are accessed as
// a core's load or store of their natural size would be, without timing, except the windows whose
// reads have side effects, which answer E03: event units, DMA command windows, the L1
// test-and-set alias and the profiler's region markers.
// Stops: SIGTRAP for a breakpoint, a step, a watchpoint or an ebreak in the program (the PC stays at
// the ebreak, as on the silicon); SIGINT for Ctrl-C; a guest fault (illegal instruction, unmapped
// access, deadlock) is printed in GDB's console and reported as SIGILL, SIGSEGV or SIGABRT on the
// faulting core; continuing after it ends the session and gap8sim exits 70 (71 for a deadlock).
// Exit: W with the program's status; --max-cycles reached: X with SIGXCPU (gap8sim then exits 124).
// Errors: the port cannot be listened on -> SimError kUnavailable (exit 69). Malformed packets are
// answered with `-` (bad checksum) or an error reply, never a crash. If GDB disconnects, detaches
// or the connection breaks, breakpoints are dropped and the program runs on to its end without the
// debugger (gap8sim exits with its status). GDB's kill ends gap8sim with exit code 76.
#pragma once

#include <cstdint>
#include <deque>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "sim/debug/rsp.hpp"
#include "sim/observer.hpp"
#include "sim/soc/gap8_soc.hpp"

namespace gap8::debug {

class GdbServer final : public sim::RetireObserver {
 public:
  /// Listens on 127.0.0.1:port (0: a free port chosen by the system; port() tells which).
  /// Throws SimError(kUnavailable) when it cannot.
  GdbServer(soc::Gap8Soc& soc, uint16_t port);
  ~GdbServer() override;
  GdbServer(const GdbServer&) = delete;
  GdbServer& operator=(const GdbServer&) = delete;

  uint16_t port() const { return port_; }
  /// Observers that watch retired instructions too (tracer, profiler): called first, unchanged.
  void set_next(sim::RetireObserver* next) { next_ = next; }

  /// Installs itself on every core, waits for GDB, and runs the program under its control until it
  /// ends. Returns the end of the run (as Gap8Soc::run). Rethrows a guest fault once GDB has seen it.
  soc::RunResult serve(uint64_t max_fc_cycles);
  bool killed() const { return killed_; }

  void retire(const sim::Core& core, const isa::DecodedInsn& d, uint32_t pc, uint32_t cycles) override;

 private:
  enum class StopKind : uint8_t { kNone, kBreakpoint, kHwBreakpoint, kStep, kWatch, kInterrupt };
  enum class WatchKind : uint8_t { kWrite = 2, kRead = 3, kAccess = 4 };
  struct Watch {
    uint32_t addr, len;
    WatchKind kind;
  };
  struct Breakpoint {
    uint32_t addr;
    bool hw;
  };
  enum class Action : uint8_t { kNone, kContinue, kStep, kDetach, kKill };

  // Connection.
  bool wait_for_client();
  bool read_event(RspEvent& ev);  ///< false: the connection is gone
  void poll_socket();             ///< while running: Ctrl-C and a closed connection
  void send_packet(const std::string& payload);
  void send_raw(const std::string& bytes);
  void disconnect();

  // Commands.
  std::string handle(const std::string& p, Action& action);
  std::string handle_query(const std::string& p);
  std::string handle_vcont(const std::string& p, Action& action);
  std::string handle_breakpoint(const std::string& p, bool insert);
  std::string read_registers();
  std::string read_register(unsigned n);
  bool write_register(unsigned n, uint32_t v);
  std::string read_memory(uint32_t addr, uint32_t len);
  bool write_memory(uint32_t addr, const std::string& bytes);
  bool memory_allowed(sim::Core& core, uint32_t addr);

  // Running.
  void resume(bool step);
  void run_to_end();
  std::string stop_reply();
  void note_stop(const sim::Core& core, StopKind kind, uint32_t data_addr = 0, WatchKind wk = {});
  void update_armed() { armed_ = !breakpoints_.empty() || !watches_.empty() || step_core_ != nullptr; }
  void arm_fast_breaks();
  void disarm_fast_breaks();
  bool fast_break_hit(sim::Core& core, uint32_t pc);
  bool break_at(const sim::Core& core, uint32_t pc);
  int thread_of(const sim::Core& core) const;
  sim::Core* core_of(int tid) const;

  soc::Gap8Soc& soc_;
  std::vector<sim::Core*> cores_;  ///< [tid - 1]
  sim::RetireObserver* next_ = nullptr;
  int listen_fd_ = -1;
  int fd_ = -1;
  uint16_t port_ = 0;
  RspDecoder decoder_;
  std::deque<RspEvent> pending_events_;
  bool ack_mode_ = true;
  bool stop_acks_ = false;  ///< QStartNoAckMode answered: no acks from the next packet on
  bool interrupt_ = false;  ///< Ctrl-C seen while running
  bool gdb_swbreak_ = false, gdb_hwbreak_ = false;
  bool killed_ = false;
  uint64_t max_cycles_ = 0;

  int g_thread_ = 1;  ///< Hg: registers and memory
  int c_thread_ = 1;  ///< Hc: the thread that `s` steps
  std::vector<Breakpoint> breakpoints_;
  std::vector<Watch> watches_;
  const sim::Core* step_core_ = nullptr;
  bool armed_ = false;
  uint32_t poll_countdown_ = 1;
  /// While breakpoints are the only thing watched, the cores run their fast loops with the
  /// breakpoints in these decode caches (sim::DecodeCache::set_breaks).
  std::vector<sim::DecodeCache*> break_caches_;
  /// Per core (tid - 1), the PC and retired count of its last stop at a breakpoint: the fast loop
  /// does not stop it there again before it has retired an instruction (the check after each
  /// retired instruction meets each arrival at a breakpoint once).
  std::vector<std::pair<uint32_t, uint64_t>> last_hit_;

  // The last stop.
  StopKind stop_kind_ = StopKind::kNone;
  const sim::Core* stop_core_ = nullptr;
  uint32_t stop_data_addr_ = 0;
  WatchKind stop_watch_kind_ = WatchKind::kWrite;
  uint32_t pending_hits_ = 0;  ///< other cores that reached a breakpoint in the same stop (bit tid-1)
  std::string last_stop_ = "T05thread:1;";  ///< before the first resume: the FC at its entry

  bool finished_ = false;
  soc::RunResult result_;
  std::exception_ptr fault_;  ///< a guest fault GDB has been told about
  int fault_signal_ = 0;
};

}  // namespace gap8::debug

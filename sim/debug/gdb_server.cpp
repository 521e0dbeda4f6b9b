#include "sim/debug/gdb_server.hpp"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstring>
#include <regex>

#include "sim/debug/target_description.hpp"
#include "sim/error.hpp"

namespace gap8::debug {

namespace {
// GDB's signal numbers (gdb/signals.def; the same as Linux for these).
constexpr int kSigInt = 2, kSigIll = 4, kSigTrap = 5, kSigAbrt = 6, kSigSegv = 11, kSigXcpu = 24;
/// How many retired instructions (of all cores) between two looks at the socket while running.
constexpr uint32_t kPollInterval = 1u << 16;
/// Between two looks at the socket while the program runs unwatched: 100 us of simulated time.
constexpr uint64_t kPollPeriodPs = 100'000'000;

std::string error_reply(int code) { return fmt::format("E{:02x}", code); }
constexpr int kErrSyntax = 1, kErrNoThread = 2, kErrRefused = 3, kErrUnmapped = 0x14;

/// "addr,len" (or "type,addr,kind") fields separated by commas.
std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t start = 0;
  for (;;) {
    size_t p = s.find(sep, start);
    out.push_back(s.substr(start, p == std::string::npos ? std::string::npos : p - start));
    if (p == std::string::npos) return out;
    start = p + 1;
  }
}

std::optional<uint32_t> hex32(const std::string& s) {
  auto v = parse_hex(s);
  if (!v || *v > 0xFFFFFFFFull) return std::nullopt;
  return static_cast<uint32_t>(*v);
}
}  // namespace

GdbServer::GdbServer(soc::Gap8Soc& soc, uint16_t port) : soc_(soc) {
  cores_ = soc.cores();
  last_hit_.assign(cores_.size(), {1, 0});  // (an odd PC: none)
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0)
    throw SimError(ExitCode::kUnavailable, fmt::format("--gdb: cannot create a socket: {}", std::strerror(errno)));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // localhost only
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(listen_fd_, 1) != 0) {
    int e = errno;
    ::close(listen_fd_);
    listen_fd_ = -1;
    throw SimError(ExitCode::kUnavailable,
                   fmt::format("--gdb: cannot listen on 127.0.0.1:{}: {}{}", port, std::strerror(e),
                               e == EADDRINUSE ? " (another program uses the port; pick another, or 0 for any)" : ""));
  }
  socklen_t len = sizeof a;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
}

GdbServer::~GdbServer() {
  if (fd_ >= 0) ::close(fd_);
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

// ---- Connection ---------------------------------------------------------------------------------

bool GdbServer::wait_for_client() {
  fmt::print(stderr, "gap8sim: GDB server listening on 127.0.0.1:{}\n", port_);
  std::fflush(stderr);
  for (;;) {
    fd_ = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd_ >= 0) break;
    if (errno != EINTR) return false;
  }
  ::close(listen_fd_);  // one debugger per run
  listen_fd_ = -1;
  int one = 1;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return true;
}

void GdbServer::disconnect() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  breakpoints_.clear();
  watches_.clear();
  step_core_ = nullptr;
  update_armed();
}

void GdbServer::send_raw(const std::string& bytes) {
  size_t done = 0;
  while (fd_ >= 0 && done < bytes.size()) {
    ssize_t n = ::send(fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      disconnect();
      return;
    }
    done += static_cast<size_t>(n);
  }
}

void GdbServer::send_packet(const std::string& payload) {
  std::string frame = rsp_frame(payload);
  for (int attempt = 0; attempt < 3 && fd_ >= 0; ++attempt) {
    send_raw(frame);
    if (!ack_mode_) return;
    // Wait for the acknowledgement; anything else that arrives meanwhile is kept for later.
    bool resend = false;
    for (;;) {
      std::optional<RspEvent> e = decoder_.next();
      if (!e) {
        char buf[4096];
        ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
          disconnect();
          return;
        }
        decoder_.feed(std::string_view(buf, static_cast<size_t>(n)));
        continue;
      }
      if (e->kind == RspEvent::kAck) break;
      if (e->kind == RspEvent::kNack) {
        resend = true;
        break;
      }
      pending_events_.push_back(std::move(*e));
    }
    if (!resend) return;
  }
}

bool GdbServer::read_event(RspEvent& ev) {
  for (;;) {
    if (!pending_events_.empty()) {
      ev = std::move(pending_events_.front());
      pending_events_.pop_front();
      return true;
    }
    if (std::optional<RspEvent> e = decoder_.next()) {
      ev = std::move(*e);
      return true;
    }
    if (fd_ < 0) return false;
    char buf[4096];
    ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      disconnect();
      return false;
    }
    decoder_.feed(std::string_view(buf, static_cast<size_t>(n)));
  }
}

// While the program runs GDB sends nothing but Ctrl-C (0x03); a closed connection ends debugging.
void GdbServer::poll_socket() {
  if (fd_ < 0) return;
  char buf[256];
  ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
  if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
    disconnect();
    return;
  }
  if (n < 0) return;
  decoder_.feed(std::string_view(buf, static_cast<size_t>(n)));
  while (std::optional<RspEvent> e = decoder_.next()) {
    if (e->kind == RspEvent::kInterrupt)
      interrupt_ = true;
    else
      pending_events_.push_back(std::move(*e));
  }
}

// ---- Observer -----------------------------------------------------------------------------------

int GdbServer::thread_of(const sim::Core& core) const {
  for (size_t i = 0; i < cores_.size(); ++i)
    if (cores_[i] == &core) return static_cast<int>(i) + 1;
  return 1;
}

sim::Core* GdbServer::core_of(int tid) const {
  if (tid < 1 || static_cast<size_t>(tid) > cores_.size()) return nullptr;
  return cores_[static_cast<size_t>(tid) - 1];
}

void GdbServer::note_stop(const sim::Core& core, StopKind kind, uint32_t data_addr, WatchKind wk) {
  if (stop_core_ == nullptr) {
    stop_core_ = &core;
    stop_kind_ = kind;
    stop_data_addr_ = data_addr;
    stop_watch_kind_ = wk;
  } else if (&core != stop_core_ && (kind == StopKind::kBreakpoint || kind == StopKind::kHwBreakpoint)) {
    pending_hits_ |= 1u << (thread_of(core) - 1);
  }
  soc_.debug_break(*core_of(thread_of(core)));
}

void GdbServer::retire(const sim::Core& core, const isa::DecodedInsn& d, uint32_t pc, uint32_t cycles) {
  if (next_ != nullptr) next_->retire(core, d, pc, cycles);
  if (--poll_countdown_ == 0) [[unlikely]] {
    poll_countdown_ = kPollInterval;
    poll_socket();
    if (interrupt_) {
      interrupt_ = false;
      note_stop(core, StopKind::kInterrupt);
    }
  }
  if (!armed_) [[likely]]
    return;
  const isa::Hart& h = core.hart();
  if (!watches_.empty() && (d.tags & (isa::tag::kLoad | isa::tag::kStore))) {
    bool is_store = (d.tags & isa::tag::kStore) != 0;
    uint64_t lo = h.mem_addr, hi = lo + h.mem_size;
    for (const Watch& w : watches_) {
      bool kind_ok = w.kind == WatchKind::kAccess || (w.kind == WatchKind::kWrite) == is_store;
      if (kind_ok && lo < uint64_t{w.addr} + w.len && w.addr < hi) {
        note_stop(core, StopKind::kWatch, std::max(h.mem_addr, w.addr), w.kind);
        break;
      }
    }
  }
  if (step_core_ == &core) note_stop(core, StopKind::kStep);
  break_at(core, h.npc);
}

// A core arrives at pc (the observer: after the instruction before; the fast loop: in front of
// it): whether a breakpoint is there, which then stops it.
bool GdbServer::break_at(const sim::Core& core, uint32_t pc) {
  for (const Breakpoint& b : breakpoints_)
    if (b.addr == pc) {
      last_hit_[static_cast<size_t>(thread_of(core) - 1)] = {pc, core.hart().instret};
      note_stop(core, b.hw ? StopKind::kHwBreakpoint : StopKind::kBreakpoint);
      return true;
    }
  return false;
}

// ---- Serving ------------------------------------------------------------------------------------

soc::RunResult GdbServer::serve(uint64_t max_fc_cycles) {
  max_cycles_ = max_fc_cycles;
  for (sim::Core* c : cores_) c->set_observer(this);
  soc_.set_debug_halts(true);
  if (!wait_for_client()) {
    fmt::print(stderr, "gap8sim: no debugger connected; running without one\n");
    run_to_end();
    return result_;
  }
  RspEvent ev;
  while (!finished_ && !killed_) {
    if (!read_event(ev)) {  // GDB went away: the program runs on to its end
      fmt::print(stderr, "gap8sim: the debugger disconnected; the program continues without it\n");
      run_to_end();
      break;
    }
    if (ev.kind == RspEvent::kBad) {
      if (ack_mode_) send_raw("-");
      continue;
    }
    if (ev.kind != RspEvent::kPacket) continue;  // acks; Ctrl-C while already stopped
    if (ack_mode_) send_raw("+");
    Action action = Action::kNone;
    std::string reply = handle(ev.payload, action);
    switch (action) {
      case Action::kNone:
        send_packet(reply);
        if (stop_acks_) ack_mode_ = false;
        break;
      case Action::kContinue: resume(false); break;
      case Action::kStep: resume(true); break;
      case Action::kDetach:
        send_packet("OK");
        disconnect();
        fmt::print(stderr, "gap8sim: the debugger detached; the program continues without it\n");
        run_to_end();
        break;
      case Action::kKill:
        if (!reply.empty()) send_packet(reply);  // vKill is answered, k is not
        killed_ = true;
        break;
    }
  }
  if (fd_ >= 0) {
    // Let GDB close first (after a kill or an exit it may still send a packet or two), for at most
    // a second, so that it does not report a broken connection.
    pollfd pfd{fd_, POLLIN, 0};
    char buf[256];
    while (::poll(&pfd, 1, 1000) > 0 && ::recv(fd_, buf, sizeof buf, 0) > 0) {
    }
    ::close(fd_);
    fd_ = -1;
  }
  if (fault_ && !killed_) std::rethrow_exception(fault_);
  return result_;
}

void GdbServer::run_to_end() {
  disconnect();
  for (sim::Core* c : cores_) c->set_observer(next_);  // back to the loop the run would have used
  soc_.set_debug_halts(false);
  if (fault_) std::rethrow_exception(fault_);
  for (sim::Core* c : cores_)
    if (c->state() == sim::CoreState::kHalted) {  // an ebreak GDB saw: it executes again and ends
                                                  // the run as it does with no debugger
      c->set_state(sim::CoreState::kRunning);
      c->hart().halted = false;
    }
  do {
    result_ = soc_.run(max_cycles_);
  } while (result_.reason == soc::StopReason::kBreak);
  finished_ = true;
}

void GdbServer::resume(bool step) {
  if (fault_) {
    send_packet(fmt::format("X{:02x}", fault_signal_));
    finished_ = true;
    return;
  }
  // Cores that reached a breakpoint in the last stop, behind the one reported, are reported now.
  if (!step) {
    while (pending_hits_ != 0) {
      int tid = std::countr_zero(pending_hits_) + 1;
      pending_hits_ &= pending_hits_ - 1;
      sim::Core* c = core_of(tid);
      for (const Breakpoint& b : breakpoints_)
        if (b.addr == c->hart().pc) {
          stop_core_ = c;
          stop_kind_ = b.hw ? StopKind::kHwBreakpoint : StopKind::kBreakpoint;
          g_thread_ = tid;
          send_packet(last_stop_ = stop_reply());
          return;
        }
    }
  }
  pending_hits_ = 0;
  step_core_ = step ? core_of(c_thread_) : nullptr;
  update_armed();
  for (sim::Core* c : cores_)
    if (c->state() == sim::CoreState::kHalted) {  // resume after an ebreak: it executes again
      c->set_state(sim::CoreState::kRunning);
      c->hart().halted = false;
    }
  stop_core_ = nullptr;
  stop_kind_ = StopKind::kNone;
  poll_countdown_ = kPollInterval;
  // With nothing to check per instruction but breakpoints (no watchpoint or step, no other
  // observer) the program runs in the fast loop: a breakpoint is an entry of the decode cache that
  // the loop stops in front of. Ctrl-C is polled at the SoC's sample times instead, where the run
  // can stop and go on unchanged; a power waveform's sampler keeps the checked loop, and so does
  // the functional mode, whose loop has no breakpoint test.
  const bool unwatched = watches_.empty() && step_core_ == nullptr && next_ == nullptr && !soc_.sampling() &&
                         (breakpoints_.empty() || !soc_.config().functional);
  if (unwatched) {
    for (sim::Core* c : cores_) c->set_observer(nullptr);
    if (!breakpoints_.empty()) arm_fast_breaks();
    soc_.set_sampler_from_now(kPollPeriodPs, [this](uint64_t, soc::Gap8Soc::SamplePart) {
      poll_socket();
      if (interrupt_) {
        interrupt_ = false;
        stop_kind_ = StopKind::kInterrupt;
        soc_.pause_at_sample();
      }
    });
  }
  const auto watch_again = [&] {
    if (!unwatched) return;
    disarm_fast_breaks();
    soc_.set_sampler(0, {});
    for (sim::Core* c : cores_) c->set_observer(this);
  };
  try {
    result_ = soc_.run(max_cycles_);
    watch_again();
  } catch (const SimError& e) {
    watch_again();
    // A guest fault: GDB is shown the message and a signal on the faulting core.
    fault_ = std::current_exception();
    std::string what = e.what();
    fault_signal_ = e.code() == ExitCode::kDeadlock                  ? kSigAbrt
                    : what.find("illegal instruction") != std::string::npos ? kSigIll
                                                                           : kSigSegv;
    std::smatch m;
    int tid = 1;
    if (std::regex_search(what, m, std::regex("core (FC|CL[0-7])\\)"))) {
      for (size_t i = 0; i < cores_.size(); ++i)
        if (cores_[i]->name() == m[1].str()) tid = static_cast<int>(i) + 1;
    }
    step_core_ = nullptr;
    update_armed();
    if (fd_ >= 0) {
      send_packet("O" + to_hex("gap8sim: " + what + "\n"));
      g_thread_ = tid;
      send_packet(last_stop_ = fmt::format("T{:02x}thread:{:x};", fault_signal_, tid));
    }
    return;
  }
  step_core_ = nullptr;
  update_armed();
  if (fd_ < 0) {  // the connection broke while running: the program runs on to its end
    fmt::print(stderr, "gap8sim: the debugger disconnected; the program continues without it\n");
    run_to_end();
    return;
  }
  switch (result_.reason) {
    case soc::StopReason::kExit:
      send_packet(fmt::format("W{:02x}", result_.exit_status & 0xFF));
      finished_ = true;
      return;
    case soc::StopReason::kCycleLimit:
      send_packet(fmt::format("X{:02x}", kSigXcpu));
      finished_ = true;
      return;
    case soc::StopReason::kBreak:
      break;
  }
  if (stop_core_ == nullptr) {  // an ebreak, or Ctrl-C noticed by the SoC's own stop
    stop_core_ = soc_.break_core() != nullptr ? soc_.break_core() : &soc_.fc();
    if (stop_kind_ == StopKind::kNone) stop_kind_ = StopKind::kStep;  // plain SIGTRAP
  }
  g_thread_ = c_thread_ = thread_of(*stop_core_);
  send_packet(last_stop_ = stop_reply());
}

// The breakpoints into the decode caches of the code they lie in (each core's view: a cluster
// core's L1 alias at 0 is its own), the hook on every core.
void GdbServer::arm_fast_breaks() {
  for (sim::Core* c : cores_)
    c->set_break_hook([this](sim::Core& core, uint32_t pc) { return fast_break_hit(core, pc); });
  std::vector<uint32_t> pcs;
  for (const Breakpoint& b : breakpoints_) pcs.push_back(b.addr);
  for (auto& [cache, slots] : sim::Core::code_slots_of(cores_, pcs)) {
    cache->set_breaks(std::move(slots));
    break_caches_.push_back(cache);
  }
}

void GdbServer::disarm_fast_breaks() {
  for (sim::DecodeCache* cache : break_caches_) cache->set_breaks({});
  break_caches_.clear();
  for (sim::Core* c : cores_) c->set_break_hook(nullptr);
}

// A core in front of a breakpoint's entry: it stops if that is a breakpoint at its own view's PC,
// unless it stopped there last and has not retired an instruction since (it goes on from a stop).
bool GdbServer::fast_break_hit(sim::Core& core, uint32_t pc) {
  if (last_hit_[static_cast<size_t>(thread_of(core) - 1)] == std::pair{pc, core.hart().instret}) return false;
  return break_at(core, pc);
}

std::string GdbServer::stop_reply() {
  int sig = stop_kind_ == StopKind::kInterrupt ? kSigInt : kSigTrap;
  std::string r = fmt::format("T{:02x}thread:{:x};", sig, thread_of(*stop_core_));
  if (stop_kind_ == StopKind::kBreakpoint && gdb_swbreak_) r += "swbreak:;";
  if (stop_kind_ == StopKind::kHwBreakpoint && gdb_hwbreak_) r += "hwbreak:;";
  if (stop_kind_ == StopKind::kWatch) {
    const char* k = stop_watch_kind_ == WatchKind::kWrite ? "watch"
                    : stop_watch_kind_ == WatchKind::kRead ? "rwatch"
                                                            : "awatch";
    r += fmt::format("{}:{:x};", k, stop_data_addr_);
  }
  return r;
}

// ---- Commands -----------------------------------------------------------------------------------

std::string GdbServer::handle(const std::string& p, Action& action) {
  if (p.empty()) return "";
  switch (p[0]) {
    case '?': return last_stop_;
    case 'q': case 'Q': return handle_query(p);
    case 'v':
      if (p.rfind("vCont", 0) == 0) return handle_vcont(p, action);
      if (p.rfind("vKill", 0) == 0) {
        action = Action::kKill;
        return "OK";
      }
      return "";  // vMustReplyEmpty and everything else not supported
    case 'H': {
      if (p.size() < 3 || (p[1] != 'g' && p[1] != 'c')) return error_reply(kErrSyntax);
      std::string t = p.substr(2);
      int tid;
      if (t == "0" || t == "-1") {
        tid = p[1] == 'g' ? g_thread_ : c_thread_;  // any / all: keep the current one
      } else {
        auto v = parse_hex(t);
        if (!v || core_of(static_cast<int>(*v)) == nullptr) return error_reply(kErrNoThread);
        tid = static_cast<int>(*v);
      }
      (p[1] == 'g' ? g_thread_ : c_thread_) = tid;
      return "OK";
    }
    case 'T': {
      auto v = parse_hex(p.substr(1));
      return v && core_of(static_cast<int>(*v)) != nullptr ? "OK" : error_reply(kErrNoThread);
    }
    case 'g': return read_registers();
    case 'G': {
      if (p.size() < 1 + 33 * 8) return error_reply(kErrSyntax);
      for (unsigned r = 0; r <= kPcRegnum; ++r) {
        auto v = parse_le32_hex(p.substr(1 + r * 8, 8));
        if (!v) return error_reply(kErrSyntax);
        write_register(r, *v);
      }
      return "OK";
    }
    case 'p': {
      auto n = parse_hex(p.substr(1));
      if (!n || *n >= debug_register_count()) return error_reply(kErrSyntax);
      return read_register(static_cast<unsigned>(*n));
    }
    case 'P': {
      size_t eq = p.find('=');
      if (eq == std::string::npos) return error_reply(kErrSyntax);
      auto n = parse_hex(p.substr(1, eq - 1));
      auto v = parse_le32_hex(p.substr(eq + 1));
      if (!n || !v || *n >= debug_register_count()) return error_reply(kErrSyntax);
      return write_register(static_cast<unsigned>(*n), *v) ? "OK" : error_reply(kErrRefused);
    }
    case 'm': {
      auto f = split(p.substr(1), ',');
      if (f.size() != 2) return error_reply(kErrSyntax);
      auto a = hex32(f[0]), n = hex32(f[1]);
      if (!a || !n || *n > 0x4000) return error_reply(kErrSyntax);
      return read_memory(*a, *n);
    }
    case 'M': {
      size_t colon = p.find(':');
      if (colon == std::string::npos) return error_reply(kErrSyntax);
      auto f = split(p.substr(1, colon - 1), ',');
      if (f.size() != 2) return error_reply(kErrSyntax);
      auto a = hex32(f[0]), n = hex32(f[1]);
      auto bytes = from_hex(p.substr(colon + 1));
      if (!a || !n || !bytes || bytes->size() != *n) return error_reply(kErrSyntax);
      return write_memory(*a, *bytes) ? "OK" : error_reply(kErrUnmapped);
    }
    case 'Z': case 'z': return handle_breakpoint(p, p[0] == 'Z');
    case 'c': case 's': case 'C': case 'S': {
      // c[addr], Csig[;addr]: the signal is ignored (a simulated core has no signals to deliver).
      std::string arg = p.substr(1);
      if (p[0] == 'C' || p[0] == 'S') {
        size_t semi = arg.find(';');
        arg = semi == std::string::npos ? "" : arg.substr(semi + 1);
      }
      if (!arg.empty()) {
        auto a = hex32(arg);
        if (!a) return error_reply(kErrSyntax);
        sim::Core* c = core_of(c_thread_);
        c->hart().pc = c->hart().npc = *a;
      }
      action = (p[0] == 'c' || p[0] == 'C') ? Action::kContinue : Action::kStep;
      return "";
    }
    case 'D': action = Action::kDetach; return "OK";
    case 'k': action = Action::kKill; return "";
    default: return "";  // not supported: the empty reply
  }
}

std::string GdbServer::handle_query(const std::string& p) {
  if (p.rfind("qSupported", 0) == 0) {
    gdb_swbreak_ = p.find("swbreak+") != std::string::npos;
    gdb_hwbreak_ = p.find("hwbreak+") != std::string::npos;
    return "PacketSize=4000;qXfer:features:read+;swbreak+;hwbreak+;vContSupported+;QStartNoAckMode+";
  }
  if (p == "QStartNoAckMode") {
    stop_acks_ = true;  // after this reply, which GDB still acknowledges
    return "OK";
  }
  if (p.rfind("qXfer:features:read:", 0) == 0) {
    // qXfer:features:read:ANNEX:OFFSET,LENGTH
    std::string rest = p.substr(20);
    size_t colon = rest.find(':');
    if (colon == std::string::npos) return error_reply(kErrSyntax);
    if (rest.substr(0, colon) != "target.xml") return error_reply(0);
    auto f = split(rest.substr(colon + 1), ',');
    if (f.size() != 2) return error_reply(kErrSyntax);
    auto off = hex32(f[0]), len = hex32(f[1]);
    if (!off || !len) return error_reply(kErrSyntax);
    const std::string& xml = target_xml();
    if (*off >= xml.size()) return "l";
    std::string part = xml.substr(*off, *len);
    return (*off + part.size() >= xml.size() ? "l" : "m") + part;
  }
  if (p == "qfThreadInfo") {
    std::string r = "m";
    for (size_t i = 0; i < cores_.size(); ++i) r += fmt::format("{}{:x}", i ? "," : "", i + 1);
    return r;
  }
  if (p == "qsThreadInfo") return "l";
  if (p == "qC") return fmt::format("QC{:x}", g_thread_);
  if (p == "qAttached") return "1";
  if (p.rfind("qThreadExtraInfo,", 0) == 0) {
    auto v = parse_hex(p.substr(17));
    sim::Core* c = v ? core_of(static_cast<int>(*v)) : nullptr;
    if (c == nullptr) return error_reply(kErrNoThread);
    const char* st = "running";
    switch (c->state()) {
      case sim::CoreState::kRunning: st = "running"; break;
      case sim::CoreState::kSleeping: st = "asleep"; break;
      case sim::CoreState::kHalted: st = "halted (ebreak)"; break;
      case sim::CoreState::kOff: st = "off"; break;
    }
    return to_hex(fmt::format("{} {}, cycle {}", c->name(), st, c->cycle()));
  }
  if (p == "qSymbol::") return "OK";
  return "";
}

std::string GdbServer::handle_vcont(const std::string& p, Action& action) {
  if (p == "vCont?") return "vCont;c;C;s;S";
  if (p.size() < 6 || p[5] != ';') return error_reply(kErrSyntax);
  // vCont;ACTION[:TID];ACTION...: a step of a thread wins (the others run alongside anyway).
  bool any = false;
  for (const std::string& a : split(p.substr(6), ';')) {
    if (a.empty()) return error_reply(kErrSyntax);
    char kind = a[0];
    std::string tid_s;
    size_t colon = a.find(':');
    if (colon != std::string::npos) tid_s = a.substr(colon + 1);
    int tid = 0;
    if (!tid_s.empty() && tid_s != "-1" && tid_s != "0") {
      auto v = parse_hex(tid_s);
      if (!v || core_of(static_cast<int>(*v)) == nullptr) return error_reply(kErrNoThread);
      tid = static_cast<int>(*v);
    }
    if (kind == 's' || kind == 'S') {
      if (action != Action::kStep) {
        if (tid != 0) c_thread_ = tid;
        action = Action::kStep;
      }
    } else if (kind == 'c' || kind == 'C') {
      if (action == Action::kNone) action = Action::kContinue;
    } else if (kind != 't') {
      return error_reply(kErrSyntax);
    }
    any = true;
  }
  if (!any) return error_reply(kErrSyntax);
  return "";
}

std::string GdbServer::handle_breakpoint(const std::string& p, bool insert) {
  auto f = split(p.substr(1), ',');
  if (f.size() < 3) return error_reply(kErrSyntax);
  auto type = parse_hex(f[0]);
  auto addr = hex32(f[1]);
  std::string kind_s = f[2].substr(0, f[2].find(';'));  // conditions after ';' are not supported
  auto kind = hex32(kind_s);
  if (!type || !addr || !kind || *type > 4) return error_reply(kErrSyntax);
  if (*type <= 1) {
    bool hw = *type == 1;
    auto it = std::find_if(breakpoints_.begin(), breakpoints_.end(),
                           [&](const Breakpoint& b) { return b.addr == *addr; });
    if (insert) {
      if (it == breakpoints_.end()) breakpoints_.push_back({*addr, hw});
    } else if (it != breakpoints_.end()) {
      breakpoints_.erase(it);
    }
  } else {
    if (*kind == 0) return error_reply(kErrSyntax);
    Watch w{*addr, *kind, static_cast<WatchKind>(*type)};
    auto it = std::find_if(watches_.begin(), watches_.end(), [&](const Watch& x) {
      return x.addr == w.addr && x.len == w.len && x.kind == w.kind;
    });
    if (insert) {
      if (it == watches_.end()) watches_.push_back(w);
    } else if (it != watches_.end()) {
      watches_.erase(it);
    }
  }
  update_armed();
  return "OK";
}

std::string GdbServer::read_registers() {
  std::string r;
  for (unsigned n = 0; n <= kPcRegnum; ++n) r += read_register(n);
  return r;
}

std::string GdbServer::read_register(unsigned n) {
  isa::Hart& h = core_of(g_thread_)->hart();
  if (n < 32) return le32_hex(h.x[n]);
  if (n == kPcRegnum) return le32_hex(h.pc);
  const CsrReg& c = debug_csrs()[n - kFirstCsrRegnum];
  try {
    return le32_hex(h.csr_read(c.csr));
  } catch (const isa::IllegalCsr&) {
    return "xxxxxxxx";  // unavailable
  }
}

bool GdbServer::write_register(unsigned n, uint32_t v) {
  isa::Hart& h = core_of(g_thread_)->hart();
  if (n < 32) {
    if (n != 0) h.x[n] = v;
    return true;
  }
  if (n == kPcRegnum) {
    h.pc = h.npc = v;
    return true;
  }
  const CsrReg& c = debug_csrs()[n - kFirstCsrRegnum];
  if (!c.writable) return false;
  try {
    h.csr_write(c.csr, v);
  } catch (const isa::IllegalCsr&) {
    return false;
  }
  return true;
}

bool GdbServer::memory_allowed(sim::Core& core, uint32_t addr) {
  const memory::Window* w = core.hart().mem->find(addr);
  if (w == nullptr) return false;
  if (w->host != nullptr) return true;
  for (const char* refused : {"event unit", "DMA", "test-and-set", "profile regions"})
    if (w->name.find(refused) != std::string::npos) return false;
  return true;
}

std::string GdbServer::read_memory(uint32_t addr, uint32_t len) {
  sim::Core& core = *core_of(g_thread_);
  memory::AddressSpace& view = *core.hart().mem;
  std::string out;
  uint32_t i = 0;
  while (i < len) {
    uint32_t a = addr + i;
    if (!memory_allowed(core, a)) break;
    const memory::Window* w = view.find(a);
    unsigned size = 1;
    if (w->host == nullptr) {  // a device: natural-size accesses only
      size = (a % 4 == 0 && len - i >= 4) ? 4 : (a % 2 == 0 && len - i >= 2) ? 2 : 1;
    }
    try {
      uint32_t v = view.debug_read(a, size);
      for (unsigned b = 0; b < size; ++b) out += static_cast<char>((v >> (8 * b)) & 0xFF);
    } catch (const GuestFault&) {
      break;
    }
    i += size;
  }
  if (out.empty() && len != 0) return error_reply(kErrUnmapped);
  return to_hex(out);  // a partial read is a short reply
}

bool GdbServer::write_memory(uint32_t addr, const std::string& bytes) {
  sim::Core& core = *core_of(g_thread_);
  memory::AddressSpace& view = *core.hart().mem;
  const uint32_t len = static_cast<uint32_t>(bytes.size());
  uint32_t i = 0;
  while (i < len) {
    uint32_t a = addr + i;
    if (!memory_allowed(core, a)) return false;
    const memory::Window* w = view.find(a);
    unsigned size = 1;
    if (w->host == nullptr) size = (a % 4 == 0 && len - i >= 4) ? 4 : (a % 2 == 0 && len - i >= 2) ? 2 : 1;
    uint32_t v = 0;
    for (unsigned b = 0; b < size; ++b) v |= uint32_t{static_cast<unsigned char>(bytes[i + b])} << (8 * b);
    try {
      view.debug_write(a, v, size);
    } catch (const GuestFault&) {
      return false;
    }
    i += size;
  }
  return true;
}

}  // namespace gap8::debug

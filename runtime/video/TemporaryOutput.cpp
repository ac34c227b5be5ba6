// Temporary outputs and their clean-up on SIGINT/SIGTERM/SIGHUP.
//
// The handler may only use async-signal-safe calls, so the temporary names
// live in a fixed table of plain character arrays, each guarded by an atomic
// state: a slot is filled while Writing and only unlinked once Armed.
#include "runtime/video/TemporaryOutput.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <unistd.h>

namespace imagin {

namespace {

constexpr int kSlots = 64;
constexpr size_t kMaxPath = 4096;
enum SlotState : int { Free = 0, Writing = 1, Armed = 2 };

struct Slot {
  std::atomic<int> state{Free};
  char path[kMaxPath];
};
// Constant-initialised (all zero: Free), so it stays untouched .bss until a
// slot is used; a dynamic initialiser wrote each slot's state at start-up,
// 64 pages touched by every run of imaginc.
constinit Slot gSlots[kSlots];

const int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction gPrevious[3];
std::mutex gInstallMutex;
int gArmedCount = 0;          // guarded by gInstallMutex
std::atomic<unsigned> gSerial{0};

void onSignal(int sig) {
  for (Slot &s : gSlots)
    if (s.state.load() == Armed) unlink(s.path);
  // Give the signal its previous course: restore and raise again (it is
  // blocked while this handler runs, so it is delivered when we return).
  for (int i = 0; i < 3; ++i)
    if (kSignals[i] == sig) sigaction(sig, &gPrevious[i], nullptr);
  raise(sig);
}

void installHandlers() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  for (int s : kSignals) sigaddset(&sa.sa_mask, s);
  for (int i = 0; i < 3; ++i) {
    struct sigaction old;
    sigaction(kSignals[i], nullptr, &old);
    // A signal the process ignores stays ignored (e.g. nohup's SIGHUP).
    if (!(old.sa_flags & SA_SIGINFO) && old.sa_handler == SIG_IGN) {
      gPrevious[i] = old;
      continue;
    }
    sigaction(kSignals[i], &sa, &gPrevious[i]);
  }
}

void restoreHandlers() {
  for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &gPrevious[i], nullptr);
}

int armSlot(const std::string &path) {
  if (path.size() >= kMaxPath) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = Free;
    if (gSlots[i].state.compare_exchange_strong(expected, Writing)) {
      std::memcpy(gSlots[i].path, path.c_str(), path.size() + 1);
      std::lock_guard<std::mutex> lock(gInstallMutex);
      if (gArmedCount++ == 0) installHandlers();
      gSlots[i].state.store(Armed);
      return i;
    }
  }
  return -1;   // table full: still removed by the destructor, not by signals
}

void releaseSlot(int i) {
  if (i < 0) return;
  gSlots[i].state.store(Free);
  std::lock_guard<std::mutex> lock(gInstallMutex);
  if (--gArmedCount == 0) restoreHandlers();
}

} // namespace

TemporaryOutput::TemporaryOutput(std::string target) : target_(std::move(target)) {
  temp_ = target_ + ".tmp" + std::to_string(getpid()) + "-" + std::to_string(gSerial++);
  slot_ = armSlot(temp_);
}

TemporaryOutput::~TemporaryOutput() { discard(); }

bool TemporaryOutput::commit(std::string &error) {
  if (done_) {
    error = "'" + target_ + "' was already finished";
    return false;
  }
  done_ = true;
  bool ok = std::rename(temp_.c_str(), target_.c_str()) == 0;
  if (!ok) {
    error = "cannot write '" + target_ + "': " +
            (errno == ENOENT ? std::string("the temporary file disappeared (interrupted?)")
                             : std::string(std::strerror(errno)));
    std::remove(temp_.c_str());
  }
  releaseSlot(slot_);
  slot_ = -1;
  return ok;
}

void TemporaryOutput::discard() {
  if (done_) return;
  done_ = true;
  std::remove(temp_.c_str());
  releaseSlot(slot_);
  slot_ = -1;
}

} // namespace imagin

// Cleanup on SIGINT, SIGTERM and SIGHUP (see interrupt_cleanup.hpp). The slots are a fixed array
// so the handler touches no allocator: a slot is claimed (kClaimed) while its path or pid is
// filled in, and the handler acts only on slots marked kFile or kChild.
#include "marionette/formats/interrupt_cleanup.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <mutex>

namespace marionette {
namespace {

enum SlotState : int { kFree = 0, kClaimed, kFile, kChild };

struct Slot {
  std::atomic<int> state{kFree};
  pid_t pid = -1;
  char path[PATH_MAX] = {};
};

Slot g_slots[kMaxInterruptCleanups];
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};

void on_interrupt(int signal_number) {
  const int saved_errno = errno;
  // the children first, so none writes a file after it is removed
  for (Slot& s : g_slots)
    if (s.state.load() == kChild) {
      ::kill(s.pid, SIGKILL);
      while (::waitpid(s.pid, nullptr, 0) < 0 && errno == EINTR) {
      }
    }
  for (Slot& s : g_slots)
    if (s.state.load() == kFile) ::unlink(s.path);
  // end as the signal says
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(signal_number, &dfl, nullptr);
  ::raise(signal_number);
  errno = saved_errno;
}

void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : kSignals) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) != 0) continue;
      // a handler or an ignore set by someone else stays
      if ((old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_DFL) continue;
      struct sigaction act {};
      act.sa_handler = on_interrupt;
      sigemptyset(&act.sa_mask);
      for (int other : kSignals) sigaddset(&act.sa_mask, other);
      ::sigaction(sig, &act, nullptr);
    }
  });
}

int claim() {
  install_handlers();
  for (int i = 0; i < kMaxInterruptCleanups; ++i) {
    int expected = kFree;
    if (g_slots[i].state.compare_exchange_strong(expected, kClaimed)) return i;
  }
  return -1;
}

}  // namespace

int remove_on_interrupt(std::string_view path) {
  if (path.empty() || path.size() >= PATH_MAX) return -1;
  const int i = claim();
  if (i < 0) return -1;
  std::memcpy(g_slots[i].path, path.data(), path.size());
  g_slots[i].path[path.size()] = '\0';
  g_slots[i].state.store(kFile);
  return i;
}

int kill_on_interrupt(pid_t child) {
  if (child <= 0) return -1;
  const int i = claim();
  if (i < 0) return -1;
  g_slots[i].pid = child;
  g_slots[i].state.store(kChild);
  return i;
}

void release_interrupt_cleanup(int slot) {
  if (slot < 0 || slot >= kMaxInterruptCleanups) return;
  g_slots[slot].state.store(kFree);
}

}  // namespace marionette

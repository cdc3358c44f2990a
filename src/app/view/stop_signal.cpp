#include "view/stop_signal.h"

#include <signal.h>

#include <atomic>

namespace playmaker::app::view {
namespace {

// A lock-free flag: all a signal handler may touch.
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_view_stop_signal(int /*signal*/) {
  g_stop.store(true);
}

}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_view_stop_signal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

bool stop_requested() {
  return g_stop.load();
}

}  // namespace playmaker::app::view

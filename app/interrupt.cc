#include "interrupt.h"

#include <atomic>
#include <csignal>

namespace rotorbeam {
namespace {

// Lock-free, so that the handler may set it (async-signal-safe).
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void OnInterrupt(int) { g_interrupted = true; }

}  // namespace

InterruptScope::InterruptScope() {
  g_interrupted = false;
  previous_ = std::signal(SIGINT, OnInterrupt);
}

InterruptScope::~InterruptScope() { std::signal(SIGINT, previous_); }

bool InterruptScope::interrupted() const { return g_interrupted.load(); }

}  // namespace rotorbeam

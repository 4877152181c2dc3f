#include "app/stop_signal.hpp"

#include <csignal>
#include <cstdint>
#include <ctime>

namespace autochroma::app {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
std::atomic<int64_t> g_at_ns{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int64_t>::is_always_lock_free,
              "a signal handler may only touch lock-free atomics");

int64_t steadyNowNs() {
  // clock_gettime is async-signal-safe; std::chrono's clock need not be.
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void onSignal(int signo) {
  if (g_stop.exchange(true)) {
    // A second request while the first is being served: the default action.
    std::signal(signo, SIG_DFL);
    return;
  }
  g_signal.store(signo);
  g_at_ns.store(steadyNowNs());
}

}  // namespace

void StopSignal::install() {
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  // No SA_RESTART: a blocking read (a camera waiting for a frame) returns
  // EINTR so that the loop sees the flag without waiting for the device.
  action.sa_flags = 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

const std::atomic<bool>& StopSignal::flag() {
  return g_stop;
}

int StopSignal::signalNumber() {
  return g_signal.load();
}

int64_t StopSignal::requestedAtNs() {
  return g_at_ns.load();
}

double StopSignal::msSinceRequest() {
  const int64_t at = g_at_ns.load();
  return at == 0 ? 0.0 : static_cast<double>(steadyNowNs() - at) * 1e-6;
}

void StopSignal::request() {
  if (!g_stop.exchange(true)) g_at_ns.store(steadyNowNs());
}

void StopSignal::reset() {
  g_stop.store(false);
  g_signal.store(0);
  g_at_ns.store(0);
}

}  // namespace autochroma::app

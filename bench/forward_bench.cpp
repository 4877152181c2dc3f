// Forwarding latency on loopback (issue 29's target: forwarding adds at most
// 1 ms, median). A HEARTBEAT goes from a robot-side UDP socket to a forward
// endpoint's socket: directly (the baseline, one loopback hop), and through
// the ground station's forwarding path (a Session: its udp-listen link, the
// endpoint's parser, link::Router, the fleet's decoding, and out on its
// --forward link). Each frame's wall time from send to receipt is taken; the
// footer gives the medians of both, measured in the same run, and their
// difference against the target.
#include <benchmark/benchmark.h>
#include <poll.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ostream>
#include <vector>

#include "bench_support.hpp"
#include "groundstation/session.hpp"
#include "groundstation/source.hpp"
#include "link/sender.hpp"
#include "linux/udp_link.hpp"

namespace autochroma::bench {
namespace {

namespace ll = hal::linux_links;
namespace gs = groundstation;
using Clock = std::chrono::steady_clock;

constexpr double kTargetAddedMs = 1.0;

std::vector<double> g_direct_us;
std::vector<double> g_forwarded_us;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// A different frame each time: the router drops a repeat as a loop.
link::FrameBytes nextFrame(link::Sender& robot, uint32_t& n) {
  return robot.encode(link::Heartbeat{.type = 10, .custom_mode = ++n});
}

// Reads what `to` has, waiting with poll() until something comes.
bool receive(ll::UdpLink& to, const std::function<void()>& while_waiting) {
  std::array<uint8_t, 512> buf{};
  for (int i = 0; i < 100000; ++i) {
    if (to.read(buf) > 0) return true;
    while_waiting();
  }
  return false;
}

void BM_Direct(benchmark::State& state) {
  auto endpoint = ll::UdpLink::listenOn("127.0.0.1", 0).value();
  auto robot_socket = ll::UdpLink::sendTo("127.0.0.1", endpoint->localPort()).value();
  link::Sender robot(1, 1);
  uint32_t n = 0;
  for (auto _ : state) {
    const link::FrameBytes frame = nextFrame(robot, n);
    const auto t0 = Clock::now();
    robot_socket->write(frame.bytes());
    const bool ok = receive(*endpoint, [&] {
      pollfd p{endpoint->fd(), POLLIN, 0};
      ::poll(&p, 1, 10);
    });
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (!ok) state.SkipWithError("lost a datagram");
    state.SetIterationTime(s);
    g_direct_us.push_back(s * 1e6);
  }
}

void BM_ThroughGroundStation(benchmark::State& state) {
  auto endpoint = ll::UdpLink::listenOn("127.0.0.1", 0).value();
  gs::Options options;
  options.urls = {"udp-listen://127.0.0.1:0"};
  options.forwards = {"udp://127.0.0.1:" + std::to_string(endpoint->localPort())};
  gs::SteadyClock wall;
  auto opened = gs::Session::open(options, wall);
  if (!opened) {
    state.SkipWithError(opened.error().c_str());
    return;
  }
  gs::Session& session = *opened.value();
  const uint16_t port = *session.links()->opened()[0].udp_port;
  auto robot_socket = ll::UdpLink::sendTo("127.0.0.1", port).value();
  link::Sender robot(1, 1);
  uint32_t n = 0;
  // The ground station's loop, as main.cpp runs it: poll its links, then pump.
  auto gs_turn = [&] {
    std::vector<pollfd> fds;
    for (const int fd : session.pollFds())
      fds.push_back({fd, POLLIN, 0});
    fds.push_back({endpoint->fd(), POLLIN, 0});
    ::poll(fds.data(), fds.size(), 10);
    session.pump();
  };
  for (auto _ : state) {
    const link::FrameBytes frame = nextFrame(robot, n);
    const auto t0 = Clock::now();
    robot_socket->write(frame.bytes());
    const bool ok = receive(*endpoint, gs_turn);
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (!ok) state.SkipWithError("the frame was not forwarded");
    state.SetIterationTime(s);
    g_forwarded_us.push_back(s * 1e6);
  }
}

BENCHMARK(BM_Direct)->UseManualTime()->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ThroughGroundStation)
    ->UseManualTime()
    ->Iterations(2000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace autochroma::bench

int main(int argc, char** argv) {
  using namespace autochroma::bench;
  // The ratio of the two; the target is on their difference (the footer).
  const Comparison comparisons[] = {
      {"BM_ThroughGroundStation/iterations:2000/manual_time",
       "BM_Direct/iterations:2000/manual_time", 0},
  };
  return runWithSummary(argc, argv, comparisons, [](std::ostream& out) {
    const double direct = median(g_direct_us);
    const double forwarded = median(g_forwarded_us);
    const double added_ms = (forwarded - direct) * 1e-3;
    char line[256];
    std::snprintf(line, sizeof line,
                  "\nForwarding on loopback, per frame (medians of wall time): direct %.1f us, "
                  "through the ground station %.1f us; added %.3f ms (target <= %.1f ms): %s\n",
                  direct, forwarded, added_ms, kTargetAddedMs,
                  added_ms <= kTargetAddedMs ? "met" : "MISSED");
    out << line;
  });
}

#include "app/sim/model_wait.hpp"

#include <chrono>
#include <thread>

#include "app/stop_signal.hpp"
#include "linux/link_url.hpp"
#include "linux/udp_link.hpp"

namespace autochroma::app {

base::Expected<SignedLink> openSignedLink(const std::string& option, const std::string& url,
                                          const std::string& key_file) {
  if (key_file.empty())
    return base::Error{option +
                       " needs --signing-key FILE (32 raw bytes): the model link is signed"};
  auto key = link::loadKeyFile(key_file);
  if (!key) return base::Error{"--signing-key " + key.error()};
  auto opened = hal::linux_links::openByteLink(url);
  if (!opened) return base::Error{option + " " + url + ": " + opened.error()};
  SignedLink out{std::move(opened).value(), key.value(), 0};
  if (const auto* udp = dynamic_cast<const hal::linux_links::UdpLink*>(out.link.get()))
    out.local_port = udp->localPort();
  return out;
}

bool pollUntil(const std::function<bool(int64_t now_us)>& poll, double timeout_s) {
  StopSignal::install();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!StopSignal::flag().load()) {
    if (poll(link::systemClockUnixUs())) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    // The link is a real one: give its bytes a moment to arrive.
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

}  // namespace autochroma::app

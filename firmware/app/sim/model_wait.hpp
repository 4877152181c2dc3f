// What both free-space link commands do the same way: open a link URL with
// a signing key, and wait on the wall clock (a link is real time) until a
// condition holds, the deadline passes or a stop is asked for.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "base/expected.hpp"
#include "hal/byte_link.hpp"
#include "link/signing.hpp"

namespace autochroma::app {

struct SignedLink {
  std::unique_ptr<hal::ByteLink> link;
  link::SecretKey key{};
  uint16_t local_port = 0;  // a UDP link's own port (what udp-listen://:0 bound), else 0
};

// `option` names the URL's option in errors ("--model-from").
base::Expected<SignedLink> openSignedLink(const std::string& option, const std::string& url,
                                          const std::string& key_file);

// Calls `poll(now_us)` (the Unix clock in microseconds) until it returns
// true or `timeout_s` passes or SIGINT/SIGTERM arrives; between calls it
// waits a few milliseconds for bytes. True when `poll` said so.
bool pollUntil(const std::function<bool(int64_t now_us)>& poll, double timeout_s);

}  // namespace autochroma::app

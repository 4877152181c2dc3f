// SHA-256 through OpenSSL's EVP interface, with the digest fetched once and the
// context reused: signing runs per frame, and a fresh fetch and context per
// call would cost more than hashing the 200 bytes a frame signs.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>

namespace autochroma::link {

using Sha256Digest = std::array<uint8_t, 32>;

class Sha256 {
 public:
  Sha256();
  // Hash of the concatenation of `parts`.
  Sha256Digest digest(std::initializer_list<std::span<const uint8_t>> parts);

 private:
  struct Impl;
  struct ImplDeleter {
    void operator()(Impl* impl) const;
  };
  std::unique_ptr<Impl, ImplDeleter> impl_;
};

}  // namespace autochroma::link

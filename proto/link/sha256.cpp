#include "link/sha256.hpp"

#include <openssl/evp.h>

#include <cstdio>
#include <cstdlib>

namespace autochroma::link {

struct Sha256::Impl {
  EVP_MD* md = nullptr;
  EVP_MD_CTX* ctx = nullptr;
};

void Sha256::ImplDeleter::operator()(Impl* impl) const {
  EVP_MD_CTX_free(impl->ctx);
  EVP_MD_free(impl->md);
  delete impl;
}

Sha256::Sha256() : impl_(new Impl) {
  impl_->md = EVP_MD_fetch(nullptr, "SHA256", nullptr);
  impl_->ctx = EVP_MD_CTX_new();
  // Without SHA-256 no frame could be signed or checked; there is no sensible
  // way to carry on, and this only fails on a broken OpenSSL installation.
  if (impl_->md == nullptr || impl_->ctx == nullptr) {
    std::fputs("autochroma link: OpenSSL has no SHA-256\n", stderr);
    std::abort();
  }
}

Sha256Digest Sha256::digest(std::initializer_list<std::span<const uint8_t>> parts) {
  Sha256Digest out{};
  unsigned int n = 0;
  bool ok = EVP_DigestInit_ex(impl_->ctx, impl_->md, nullptr) == 1;
  for (const std::span<const uint8_t> part : parts)
    ok = ok && EVP_DigestUpdate(impl_->ctx, part.data(), part.size()) == 1;
  ok = ok && EVP_DigestFinal_ex(impl_->ctx, out.data(), &n) == 1;
  if (!ok || n != out.size()) {
    std::fputs("autochroma link: SHA-256 failed\n", stderr);
    std::abort();
  }
  return out;
}

}  // namespace autochroma::link

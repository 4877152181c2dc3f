// Two ends of an in-memory byte stream, each reading what the other wrote:
// a link between two robots in one process (the drive experiment hands the
// model over through the same signed protocol as two processes would). A
// capacity bounds what each direction holds, as a full UART buffer or a
// socket's send buffer would; 0 is unbounded.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>

#include "hal/byte_link.hpp"

namespace autochroma::app {

class MemoryLinkPair {
 public:
  class End final : public hal::ByteLink {
   public:
    End(std::deque<uint8_t>& in, std::deque<uint8_t>& out, size_t capacity)
        : in_(in), out_(out), capacity_(capacity) {}
    size_t write(std::span<const uint8_t> bytes) override {
      size_t n = bytes.size();
      if (capacity_ > 0) n = std::min(n, capacity_ - std::min(capacity_, out_.size()));
      out_.insert(out_.end(), bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
      return n;
    }
    size_t read(std::span<uint8_t> buffer) override {
      const size_t n = std::min(buffer.size(), in_.size());
      std::copy_n(in_.begin(), n, buffer.begin());
      in_.erase(in_.begin(), in_.begin() + static_cast<std::ptrdiff_t>(n));
      return n;
    }
    bool isOpen() const override { return true; }

   private:
    std::deque<uint8_t>& in_;
    std::deque<uint8_t>& out_;
    size_t capacity_;
  };

  explicit MemoryLinkPair(size_t capacity = 0)
      : a_(b_to_a_, a_to_b_, capacity), b_(a_to_b_, b_to_a_, capacity) {}
  End& a() { return a_; }
  End& b() { return b_; }

 private:
  std::deque<uint8_t> a_to_b_, b_to_a_;
  End a_;
  End b_;
};

}  // namespace autochroma::app

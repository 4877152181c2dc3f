// Two ends of an in-memory byte stream, each reading what the other wrote:
// a link between two robots in one process (the drive experiment hands the
// model over through the same signed protocol as two processes would).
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
    End(std::deque<uint8_t>& in, std::deque<uint8_t>& out) : in_(in), out_(out) {}
    size_t write(std::span<const uint8_t> bytes) override {
      out_.insert(out_.end(), bytes.begin(), bytes.end());
      return bytes.size();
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
  };

  End& a() { return a_; }
  End& b() { return b_; }

 private:
  std::deque<uint8_t> a_to_b_, b_to_a_;
  End a_{b_to_a_, a_to_b_};
  End b_{a_to_b_, b_to_a_};
};

}  // namespace autochroma::app

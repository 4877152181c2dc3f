// A fixed-capacity ring of events: the machine's queue and its deferred list.
// Events are copied in and out by value (they carry their payload inline), so
// nothing here ever allocates.
#pragma once

#include <array>
#include <cassert>
#include <cstddef>

#include "hsm/event.hpp"

namespace autochroma::hsm {

template <size_t kCapacity>
class EventRing {
  static_assert(kCapacity > 0, "an event ring needs room for at least one event");

 public:
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == kCapacity; }
  static constexpr size_t capacity() { return kCapacity; }

  // `i` counts from the oldest event.
  const Event& at(size_t i) const {
    assert(i < size_);
    return items_[wrap(head_ + i)];
  }
  const Event& front() const { return at(0); }

  void pushBack(const Event& e) {
    assert(!full());
    items_[wrap(head_ + size_)] = e;
    ++size_;
  }
  // Recalled deferred events go ahead of everything already queued.
  void pushFront(const Event& e) {
    assert(!full());
    head_ = head_ == 0 ? kCapacity - 1 : head_ - 1;
    items_[head_] = e;
    ++size_;
  }
  void dropFront(size_t n = 1) {
    assert(n <= size_);
    head_ = wrap(head_ + n);
    size_ -= n;
  }

 private:
  // Callers only pass values below 2 * kCapacity, so one subtraction wraps;
  // cheaper than % when the capacity is not a power of two.
  static size_t wrap(size_t i) { return i >= kCapacity ? i - kCapacity : i; }

  std::array<Event, kCapacity> items_{};
  size_t head_ = 0;
  size_t size_ = 0;
};

}  // namespace autochroma::hsm

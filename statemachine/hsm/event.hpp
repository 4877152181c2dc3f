// Events with small inline payloads. No heap: the payload lives in the event,
// so posting, queueing and deferring copy a fixed-size object.
#pragma once

#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace autochroma::hsm {

using EventId = uint16_t;
inline constexpr size_t kMaxPayloadBytes = 48;

struct Event {
  EventId id = 0;
  uint8_t payload_size = 0;
  alignas(8) std::array<std::byte, kMaxPayloadBytes> payload{};

  static Event of(EventId id) { return Event{id, 0, {}}; }

  template <typename T>
  static Event of(EventId id, const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "payloads are copied as bytes");
    static_assert(sizeof(T) <= kMaxPayloadBytes, "payload too large for an inline event");
    Event e{id, static_cast<uint8_t>(sizeof(T)), {}};
    std::memcpy(e.payload.data(), &value, sizeof(T));
    return e;
  }

  // The payload as T; the caller knows the type from the event id.
  template <typename T>
  T as() const {
    static_assert(std::is_trivially_copyable_v<T>);
    assert(payload_size == sizeof(T));
    T value;
    std::memcpy(&value, payload.data(), sizeof(T));
    return value;
  }
};

}  // namespace autochroma::hsm

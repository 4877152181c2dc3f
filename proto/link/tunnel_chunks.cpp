#include "link/tunnel_chunks.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "link/byte_order.hpp"

namespace autochroma::link {
namespace {

// Data bytes chunk `index` must carry.
size_t chunkDataLength(const ChunkHeader& h, size_t index) {
  const size_t before = index * kChunkDataCapacity;
  return std::min(kChunkDataCapacity, static_cast<size_t>(h.total_length) - before);
}

uint64_t envelopeKey(uint8_t sysid, uint8_t compid, uint16_t message_id) {
  return (static_cast<uint64_t>(sysid) << 24) | (static_cast<uint64_t>(compid) << 16) | message_id;
}

}  // namespace

base::Expected<ChunkHeader> parseChunkHeader(const Tunnel& t) {
  if (t.payload_type != kTunnelTypeProtobufChunk) {
    return base::Error{"TUNNEL payload_type " + std::to_string(t.payload_type) + " is not " +
                       std::to_string(kTunnelTypeProtobufChunk)};
  }
  if (t.payload_length > Tunnel::kPayloadCapacity) {
    return base::Error{"TUNNEL payload_length " + std::to_string(t.payload_length) +
                       " exceeds 128"};
  }
  if (t.payload_length < kChunkHeaderLen) {
    return base::Error{"TUNNEL payload_length " + std::to_string(t.payload_length) +
                       " is shorter than the 10-byte chunk header"};
  }
  const uint8_t* p = t.payload.data();
  ChunkHeader h{wire::getU16(p, 0), wire::getU16(p, 2), wire::getU16(p, 4), wire::getU32(p, 6)};
  if (h.chunk_count == 0) return base::Error{"chunk_count is 0"};
  if (h.chunk_index >= h.chunk_count) {
    return base::Error{"chunk_index " + std::to_string(h.chunk_index) +
                       " is not below chunk_count " + std::to_string(h.chunk_count)};
  }
  // chunk_count must be exactly what total_length needs (one chunk when empty).
  const size_t needed =
      h.total_length == 0 ? 1 : (h.total_length + kChunkDataCapacity - 1) / kChunkDataCapacity;
  if (needed != h.chunk_count) {
    return base::Error{"total_length " + std::to_string(h.total_length) + " needs " +
                       std::to_string(needed) + " chunks, chunk_count says " +
                       std::to_string(h.chunk_count)};
  }
  const size_t data_len = t.payload_length - kChunkHeaderLen;
  if (data_len != chunkDataLength(h, h.chunk_index)) {
    return base::Error{"chunk " + std::to_string(h.chunk_index) + " of " +
                       std::to_string(h.chunk_count) + " carries " + std::to_string(data_len) +
                       " data bytes, expected " +
                       std::to_string(chunkDataLength(h, h.chunk_index))};
  }
  return h;
}

base::Expected<std::vector<Tunnel>> ChunkSplitter::split(std::span<const uint8_t> envelope) {
  if (envelope.size() > kMaxEnvelopeBytes) {
    return base::Error{"envelope of " + std::to_string(envelope.size()) +
                       " bytes exceeds the TUNNEL chunking limit of " +
                       std::to_string(kMaxEnvelopeBytes)};
  }
  ChunkHeader h;
  h.message_id = next_id_++;
  h.total_length = static_cast<uint32_t>(envelope.size());
  const size_t count =
      envelope.empty() ? 1 : (envelope.size() + kChunkDataCapacity - 1) / kChunkDataCapacity;
  h.chunk_count = static_cast<uint16_t>(count);
  std::vector<Tunnel> out(count);
  for (size_t k = 0; k < count; ++k) {
    Tunnel& t = out[k];
    t.target_system = target_system_;
    t.target_component = target_component_;
    t.payload_type = kTunnelTypeProtobufChunk;
    const size_t n = chunkDataLength(h, k);
    uint8_t* p = t.payload.data();
    wire::putU16(p, 0, h.message_id);
    wire::putU16(p, 2, static_cast<uint16_t>(k));
    wire::putU16(p, 4, h.chunk_count);
    wire::putU32(p, 6, h.total_length);
    if (n > 0) std::memcpy(p + kChunkHeaderLen, envelope.data() + k * kChunkDataCapacity, n);
    t.payload_length = static_cast<uint8_t>(kChunkHeaderLen + n);
  }
  return out;
}

std::optional<std::vector<uint8_t>> Reassembler::add(uint8_t sysid, uint8_t compid,
                                                     const Tunnel& tunnel, int64_t now_us) {
  expire(now_us);
  if (tunnel.payload_type != kTunnelTypeProtobufChunk) {
    ++stats_.foreign_chunks;
    return std::nullopt;
  }
  const auto parsed = parseChunkHeader(tunnel);
  if (!parsed) {
    ++stats_.malformed_chunks;
    return std::nullopt;
  }
  const ChunkHeader& h = parsed.value();
  const uint64_t key = envelopeKey(sysid, compid, h.message_id);
  if (recentlyCompleted(key)) {
    ++stats_.duplicate_chunks;
    return std::nullopt;
  }
  const std::span<const uint8_t> data(tunnel.payload.data() + kChunkHeaderLen,
                                      tunnel.payload_length - kChunkHeaderLen);
  if (h.chunk_count == 1) {
    ++stats_.chunks_accepted;
    ++stats_.completed;
    rememberCompleted(key, now_us);
    return std::vector<uint8_t>(data.begin(), data.end());
  }

  auto it = std::find_if(pending_.begin(), pending_.end(),
                         [key](const Pending& p) { return p.key == key; });
  if (it == pending_.end()) {
    if (h.total_length > limits_.max_buffered_bytes || limits_.max_in_flight == 0) {
      ++stats_.oversized_chunks;
      return std::nullopt;
    }
    while (!pending_.empty() && (pending_.size() >= limits_.max_in_flight ||
                                 buffered_bytes_ + h.total_length > limits_.max_buffered_bytes)) {
      ++stats_.dropped_overflow;
      drop(0);
    }
    Pending p;
    p.key = key;
    p.header = h;
    p.data.resize(h.total_length);
    p.have.assign(h.chunk_count, false);
    buffered_bytes_ += h.total_length;
    pending_.push_back(std::move(p));
    it = pending_.end() - 1;
  } else if (it->header.chunk_count != h.chunk_count || it->header.total_length != h.total_length) {
    ++stats_.malformed_chunks;
    return std::nullopt;
  }

  Pending& p = *it;
  if (p.have[h.chunk_index]) {
    ++stats_.duplicate_chunks;
    return std::nullopt;
  }
  if (!data.empty()) {
    std::memcpy(p.data.data() + size_t{h.chunk_index} * kChunkDataCapacity, data.data(),
                data.size());
  }
  p.have[h.chunk_index] = true;
  ++p.received;
  p.last_us = now_us;
  ++stats_.chunks_accepted;
  if (p.received < h.chunk_count) return std::nullopt;

  std::vector<uint8_t> whole = std::move(p.data);
  drop(static_cast<size_t>(it - pending_.begin()));
  ++stats_.completed;
  rememberCompleted(key, now_us);
  return whole;
}

void Reassembler::expire(int64_t now_us) {
  for (size_t k = 0; k < pending_.size();) {
    if (now_us - pending_[k].last_us > limits_.timeout_us) {
      ++stats_.dropped_timeout;
      drop(k);
    } else {
      ++k;
    }
  }
  std::erase_if(completed_,
                [&](const Completed& c) { return now_us - c.at_us > limits_.timeout_us; });
}

bool Reassembler::recentlyCompleted(uint64_t key) const {
  return std::any_of(completed_.begin(), completed_.end(),
                     [key](const Completed& c) { return c.key == key; });
}

void Reassembler::rememberCompleted(uint64_t key, int64_t now_us) {
  // Bounded like everything else: beyond this, the oldest is forgotten (a late
  // duplicate of it can then only start an envelope that times out).
  constexpr size_t kMaxCompleted = 64;
  if (completed_.size() >= kMaxCompleted) completed_.erase(completed_.begin());
  completed_.push_back({key, now_us});
}

void Reassembler::drop(size_t index) {
  buffered_bytes_ -= pending_[index].header.total_length;
  pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(index));
}

}  // namespace autochroma::link

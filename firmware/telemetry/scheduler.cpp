#include "telemetry/scheduler.hpp"

#include <algorithm>

namespace autochroma::telemetry {
namespace {

constexpr size_t kFrameOverhead = link::kHeaderLen + link::kChecksumLen;

}  // namespace

SchedulerConfig SchedulerConfig::forBaud(int baud) {
  SchedulerConfig c;
  c.link_bytes_per_s = static_cast<double>(baud) / 10.0;
  c.max_queued_bytes =
      std::max<size_t>(c.max_queued_bytes, static_cast<size_t>(4 * c.link_bytes_per_s));
  c.max_queued_items = std::max<size_t>(c.max_queued_items, c.max_queued_bytes / 64);
  return c;
}

size_t SchedulerConfig::lineBufferBytes(int baud) {
  return std::max<size_t>(64, static_cast<size_t>(baud / 10 / 20));
}

uint64_t SchedulerStats::dropped() const {
  uint64_t n = 0;
  for (const KindStats& k : kinds)
    n += k.dropped;
  return n;
}

Scheduler::Scheduler(hal::ByteLink& link, link::Sender& sender, SchedulerConfig config)
    : link_(link), sender_(sender), config_(config) {}

size_t Scheduler::queuedItems() const {
  size_t n = 0;
  for (const auto& q : queues_)
    n += q.size();
  return n;
}

size_t Scheduler::pending(TrafficKind kind) const {
  const auto& q = queues_[static_cast<size_t>(priorityOf(kind))];
  return static_cast<size_t>(
      std::count_if(q.begin(), q.end(), [kind](const Item& i) { return i.kind == kind; }));
}

size_t Scheduler::wireBytes(const Frame& frame) const {
  const size_t payload = link::truncatedLength(frame.payload);
  const bool signs = frame.signing == link::Sender::Signing::kIfKeyed && config_.signing;
  return kFrameOverhead + payload + (signs ? link::kSignatureLen : 0);
}

void Scheduler::enqueueEnvelope(TrafficKind kind, std::span<const uint8_t> envelope,
                                std::optional<uint32_t> replace) {
  auto chunks = splitter_.split(envelope);
  if (!chunks) {  // larger than 7.7 MB: nothing we make is
    ++stats_.kinds[static_cast<size_t>(kind)].dropped;
    return;
  }
  std::vector<Frame> frames;
  frames.reserve(chunks.value().size());
  for (const link::Tunnel& t : chunks.value()) {
    link::PayloadBuffer payload;
    const size_t n = link::encode(t, payload);
    frames.push_back({link::Tunnel::kId, link::Tunnel::kCrcExtra, link::Sender::Signing::kNever,
                      std::vector<uint8_t>(payload.begin(), payload.begin() + n)});
  }
  enqueue(kind, std::move(frames), replace);
}

void Scheduler::enqueue(TrafficKind kind, std::vector<Frame> frames,
                        std::optional<uint32_t> replace) {
  KindStats& ks = stats_.kinds[static_cast<size_t>(kind)];
  size_t bytes = 0;
  for (const Frame& f : frames)
    bytes += wireBytes(f);
  const Priority priority = priorityOf(kind);
  auto& queue = queues_[static_cast<size_t>(priority)];
  if (replace) {
    for (Item& item : queue) {
      if (item.kind == kind && item.key == replace && item.next_frame == 0) {
        queued_bytes_ -= item.bytes_left;
        ++ks.superseded;
        ++ks.queued;
        item.frames = std::move(frames);
        item.bytes_left = bytes;
        queued_bytes_ += bytes;
        // The replacement may be larger: it must still respect the bound.
        if (queued_bytes_ > config_.max_queued_bytes) {
          queued_bytes_ -= bytes;
          item.frames.clear();
          item.bytes_left = 0;
          ++ks.dropped;
          std::erase_if(queue, [](const Item& i) { return i.frames.empty(); });
        }
        return;
      }
    }
  }
  if (!makeRoom(priority, bytes)) {
    ++ks.dropped;
    return;
  }
  ++ks.queued;
  queue.push_back(Item{kind, replace, std::move(frames), 0, bytes});
  queued_bytes_ += bytes;
}

bool Scheduler::makeRoom(Priority priority, size_t bytes) {
  if (bytes > config_.max_queued_bytes) return false;
  while (queued_bytes_ + bytes > config_.max_queued_bytes ||
         queuedItems() + 1 > config_.max_queued_items) {
    // The victim: the oldest unstarted message of the lowest priority present,
    // if it does not outrank the newcomer.
    bool evicted = false;
    for (size_t p = kPriorities; p-- > static_cast<size_t>(priority);) {
      auto& q = queues_[p];
      const auto victim =
          std::find_if(q.begin(), q.end(), [](const Item& i) { return i.next_frame == 0; });
      if (victim == q.end()) continue;
      queued_bytes_ -= victim->bytes_left;
      ++stats_.kinds[static_cast<size_t>(victim->kind)].dropped;
      q.erase(victim);
      evicted = true;
      break;
    }
    if (!evicted) return false;
  }
  return true;
}

void Scheduler::refill(int64_t now_us) {
  const double rate = config_.link_bytes_per_s;
  const double cap = std::max(rate * config_.burst_s, static_cast<double>(link::kMaxFrameLen));
  const double bulk_cap = std::max(rate * config_.bulk_share * config_.burst_s,
                                   static_cast<double>(link::kMaxFrameLen));
  if (!last_us_) {
    // An idle line at the start: the buckets begin full.
    last_us_ = now_us;
    first_us_ = now_us;
    window_start_us_ = now_us;
    tokens_ = cap;
    bulk_tokens_ = bulk_cap;
  }
  if (rate <= 0.0) return;
  const double dt_s = static_cast<double>(std::max<int64_t>(0, now_us - *last_us_)) * 1e-6;
  last_us_ = std::max(*last_us_, now_us);
  tokens_ = std::min(cap, tokens_ + rate * dt_s);
  bulk_tokens_ = std::min(bulk_cap, bulk_tokens_ + rate * config_.bulk_share * dt_s);
}

void Scheduler::updateUtilisation(int64_t now_us) {
  const double rate = config_.link_bytes_per_s;
  if (rate <= 0.0) return;
  const int64_t window = now_us - window_start_us_;
  if (window >= config_.utilisation_window_us && window > 0) {
    stats_.utilisation =
        static_cast<double>(window_bytes_) / (rate * static_cast<double>(window) * 1e-6);
    window_start_us_ = now_us;
    window_bytes_ = 0;
  }
  const int64_t total = now_us - *first_us_;
  if (total > 0) {
    stats_.mean_utilisation =
        static_cast<double>(stats_.bytes_sent) / (rate * static_cast<double>(total) * 1e-6);
  }
}

bool Scheduler::writeCurrent() {
  const std::span<const uint8_t> rest = current_.bytes().subspan(current_offset_);
  const size_t taken = link_.write(rest);
  current_offset_ += taken;
  stats_.bytes_sent += taken;
  window_bytes_ += taken;
  KindStats& ks = stats_.kinds[static_cast<size_t>(current_kind_)];
  ks.bytes += taken;
  if (config_.link_bytes_per_s > 0.0) {
    tokens_ -= static_cast<double>(taken);
    if (priorityOf(current_kind_) == Priority::kBulk) bulk_tokens_ -= static_cast<double>(taken);
  }
  if (current_offset_ < current_.size) return false;
  ++stats_.frames_sent;
  ++ks.frames;
  if (current_ends_item_) ++ks.sent;
  current_.size = 0;
  current_offset_ = 0;
  return true;
}

std::deque<Scheduler::Item>* Scheduler::nextQueue() {
  const bool limited = config_.link_bytes_per_s > 0.0;
  for (size_t p = 0; p < kPriorities; ++p) {
    auto& q = queues_[p];
    if (q.empty()) continue;
    if (!limited) return &q;
    const Item& head = q.front();
    const double need = static_cast<double>(wireBytes(head.frames[head.next_frame]));
    if (tokens_ < need) return nullptr;  // nothing smaller jumps the queue
    if (static_cast<Priority>(p) == Priority::kBulk && bulk_tokens_ < need) return nullptr;
    return &q;
  }
  return nullptr;
}

void Scheduler::poll(int64_t now_us) {
  refill(now_us);
  if (link_.isOpen()) {
    while (current_.size == 0 || writeCurrent()) {
      std::deque<Item>* q = nextQueue();
      if (q == nullptr) break;
      Item& item = q->front();
      const Frame& f = item.frames[item.next_frame];
      current_ = sender_.encodeRaw(f.msgid, f.crc_extra, f.payload, f.signing);
      current_offset_ = 0;
      current_kind_ = item.kind;
      const size_t estimate = wireBytes(f);
      item.bytes_left -= std::min(item.bytes_left, estimate);
      queued_bytes_ -= std::min(queued_bytes_, estimate);
      ++item.next_frame;
      current_ends_item_ = item.next_frame == item.frames.size();
      if (current_ends_item_) q->pop_front();
      if (!writeCurrent()) break;
    }
  }
  updateUtilisation(now_us);
}

}  // namespace autochroma::telemetry

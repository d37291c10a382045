#include "lins/core/scan_assembler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lins {
namespace {
constexpr int kFullTurn = 36000;
constexpr int kHalfTurn = 18000;
constexpr std::int64_t kMaxRelNs = std::numeric_limits<std::int32_t>::max() / 2;
}  // namespace

ScanAssembler::ScanAssembler(const LidarConfig& config, const LidarGeometry& geometry)
    : capacity_(static_cast<std::size_t>(std::max<std::uint8_t>(geometry.rings, 1)) *
                std::max<std::uint32_t>(config.max_columns, 1) *
                std::clamp<std::uint32_t>(config.max_returns, 1, 2)),
      cut_cdeg_(static_cast<int>(std::lround(config.cut_azimuth_deg * 100.0)) % kFullTurn),
      max_scan_duration_(from_seconds(config.max_scan_duration_s)),
      points_(capacity_ * std::max<std::uint32_t>(config.scan_pool_size, 1)),
      states_(std::max<std::uint32_t>(config.scan_pool_size, 1), BufferState::kFree),
      ready_(states_.size()) {
  if (cut_cdeg_ < 0) {
    cut_cdeg_ += kFullTurn;
  }
}

std::size_t ScanAssembler::free_buffers() const noexcept {
  return static_cast<std::size_t>(std::count(states_.begin(), states_.end(), BufferState::kFree));
}

std::optional<ScanHandle> ScanAssembler::process(const PacketPoints& packet, TimeNs packet_time) {
  ++counters_.packets;
  if (have_last_ && packet_time < last_packet_time_ - max_scan_duration_) {
    ++counters_.time_steps;  // far older than any reordering: the clock stepped back
    complete(held_);
    complete(current_);
    have_last_ = false;
  }
  if (have_last_ && packet_time == last_packet_time_) {
    ++counters_.duplicate_packets;  // same stamp as the previous packet: a repeated datagram
    return finish_packet();
  }
  if (have_last_ && packet_time < last_packet_time_) {
    const TimeNs packet_end = packet_time + static_cast<TimeNs>(packet.duration_ns);
    const bool before_current = current_.open && packet_end < current_.anchor;
    if (before_current && !(held_.open && packet_end >= held_.anchor)) {
      ++counters_.late_packets;  // belongs to a scan already handed out
      if (counters_.missing_packets > 0) {
        --counters_.missing_packets;  // its gap was counted when the next packet came
      }
      return finish_packet();
    }
    ++counters_.reordered_packets;
    if (before_current) {
      uncount_missing(held_, current_);
    } else {
      uncount_missing(current_, held_);
    }
  } else {
    account_gap(packet, packet_time);
  }
  if (current_.open && packet_time - current_.anchor > max_scan_duration_) {
    ++counters_.forced_cuts;  // no cut crossing (stopped motor, FOV limit, time jump)
    complete(held_);
    complete(current_);
  }
  add_points(packet, packet_time);
  return finish_packet();
}

void ScanAssembler::uncount_missing(Building& first, Building& second) {
  Building& b = (first.open && first.missing > 0) ? first : second;
  if (b.open && b.missing > 0) {
    --b.missing;
    --counters_.missing_packets;
  } else if (counters_.missing_packets > 0) {
    --counters_.missing_packets;  // its gap went to a scan already handed out
  }
}

std::optional<ScanHandle> ScanAssembler::finish_packet() {
  if (held_.open && counters_.packets >= held_until_) {
    complete(held_);
  }
  return poll();
}

void ScanAssembler::account_gap(const PacketPoints& packet, TimeNs packet_time) {
  if (!have_last_) {
    have_last_ = true;
    last_packet_time_ = packet_time;
    return;
  }
  const double gap = static_cast<double>(packet_time - last_packet_time_);
  last_packet_time_ = packet_time;
  const double ref = period_ns_ > 0 ? period_ns_ : static_cast<double>(packet.duration_ns);
  if (ref <= 0) {
    return;
  }
  if (gap > static_cast<double>(kMaxCountedGapNs)) {
    ++counters_.time_steps;  // a clock step or an outage, not ~1e6 packets lost in transit
  } else if (gap > 0.4 * ref && gap < 1.5 * ref) {
    period_ns_ = period_ns_ > 0 ? period_ns_ + (gap - period_ns_) / 16.0 : gap;
  } else if (gap >= 1.5 * ref) {
    const auto lost = static_cast<std::uint32_t>(std::llround(gap / ref) - 1);
    counters_.missing_packets += lost;
    (current_.open ? current_.missing : pending_missing_) += lost;
  }
}

void ScanAssembler::open_scan(Building& b, TimeNs anchor, TimeNs packet_time) {
  b = Building{};
  b.open = true;
  b.anchor = anchor;
  b.first_packet_time = packet_time;
  b.missing = pending_missing_;
  pending_missing_ = 0;
  for (std::size_t i = 0; i < states_.size(); ++i) {
    if (states_[i] == BufferState::kFree) {
      states_[i] = BufferState::kFilling;
      b.buffer = static_cast<int>(i);
      return;
    }
  }
  b.buffer = kNoBuffer;  // pool exhausted: this scan is dropped (counted when it completes)
}

void ScanAssembler::append(Building& b, const LidarPoint& p, TimeNs abs_time) {
  if (b.buffer == kNoBuffer) {
    return;
  }
  const std::int64_t rel = abs_time - b.anchor;
  if (b.count >= capacity_ || rel > kMaxRelNs || rel < -kMaxRelNs) {
    ++counters_.overflowed_points;
    return;
  }
  LidarPoint& dst = points_[static_cast<std::size_t>(b.buffer) * capacity_ + b.count];
  dst = p;
  dst.time_ns = static_cast<std::int32_t>(rel);
  b.min_rel = b.count == 0 ? rel : std::min(b.min_rel, rel);
  b.max_rel = b.count == 0 ? rel : std::max(b.max_rel, rel);
  ++b.count;
}

void ScanAssembler::add_points(const PacketPoints& packet, TimeNs packet_time) {
  const std::size_t n = std::min<std::size_t>(packet.count, PacketPoints::kCapacity);
  bool crossed = false;
  bool to_current = false;
  bool to_held = false;
  for (std::size_t i = 0; i < n; ++i) {
    const LidarPoint& p = packet.points[i];
    const int rel = ((p.azimuth_cdeg % kFullTurn) - cut_cdeg_ + kFullTurn) % kFullTurn;
    const TimeNs abs_time = packet_time + p.time_ns;
    if (!current_.open) {
      open_scan(current_, abs_time, packet_time);
    }
    // Early in a revolution, a point from the far half belongs to the previous one: dual-return
    // block pairs split by the cut, or a packet from before the cut arriving after it.
    const bool previous_revolution =
        rel >= kHalfTurn && current_.max_azimuth >= 0 && current_.max_azimuth < kHalfTurn;
    if (previous_revolution && held_.open) {
      append(held_, p, abs_time);
      to_held = true;
      continue;
    }
    if (previous_revolution && abs_time < current_.anchor) {
      ++counters_.late_points;  // its scan is already handed out; kept, it would cut again
      continue;
    }
    if (!crossed && current_.max_azimuth >= 0 && current_.max_azimuth - rel > kHalfTurn) {
      crossed = true;   // this point is the first of the next revolution
      complete(held_);  // a second cut within one window (tiny revolutions)
      held_ = current_;
      held_until_ = counters_.packets + kReorderWindow;
      to_held = true;  // the crossing packet counts in both scans
      open_scan(current_, abs_time, packet_time);
    }
    append(current_, p, abs_time);
    current_.max_azimuth = std::max(current_.max_azimuth, rel);
    to_current = true;
  }
  if (current_.open && (to_current || !to_held)) {
    ++current_.packets;
  }
  if (to_held) {
    ++held_.packets;
  }
}

void ScanAssembler::complete(Building& b) {
  if (!b.open) {
    return;
  }
  b.open = false;
  if (b.buffer != kNoBuffer && b.count == 0) {
    states_[static_cast<std::size_t>(b.buffer)] = BufferState::kFree;  // nothing to hand out
    return;
  }
  const std::uint64_t sequence = sequence_++;  // dropped scans leave a gap in the sequence
  if (b.buffer == kNoBuffer) {
    ++counters_.dropped_scans;
    return;
  }
  const auto index = static_cast<std::size_t>(b.buffer);
  LidarPoint* first = &points_[index * capacity_];
  if (b.min_rel != 0) {  // rebase onto the earliest firing (reordered packets)
    for (std::uint32_t i = 0; i < b.count; ++i) {
      first[i].time_ns = static_cast<std::int32_t>(first[i].time_ns - b.min_rel);
    }
  }
  Scan s;
  s.sequence = sequence;
  s.start_time = b.anchor + b.min_rel;
  s.end_time = b.anchor + b.max_rel;
  s.packets = b.packets;
  s.missing_packets = b.missing;
  s.pool_index = static_cast<std::uint16_t>(index);
  s.points = std::span<LidarPoint>(first, b.count);
  states_[index] = BufferState::kReady;
  ready_[(ready_head_ + ready_count_) % ready_.size()] = s;
  ++ready_count_;
}

std::optional<ScanHandle> ScanAssembler::poll() {
  if (ready_count_ == 0) {
    return std::nullopt;
  }
  Scan s = ready_[ready_head_];
  ready_head_ = (ready_head_ + 1) % ready_.size();
  --ready_count_;
  states_[s.pool_index] = BufferState::kHandedOut;
  ++counters_.scans;
  return s;
}

std::optional<ScanHandle> ScanAssembler::flush() {
  complete(held_);
  complete(current_);
  held_ = Building{};
  current_ = Building{};
  return poll();
}

bool ScanAssembler::release(std::uint16_t pool_index) {
  if (pool_index >= states_.size() || states_[pool_index] != BufferState::kHandedOut) {
    return false;
  }
  states_[pool_index] = BufferState::kFree;
  return true;
}

}  // namespace lins

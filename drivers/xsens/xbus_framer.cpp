#include "drivers/xsens/xbus_framer.hpp"

#include <algorithm>
#include <cstring>

namespace lins::xsens {

XbusFramer::XbusFramer(XbusFramerConfig config)
    : config_(config),
      capacity_(2 * (std::min<std::size_t>(config.max_payload, 0xFFFF) + kExtendedHeaderSize +
                     kChecksumSize)),
      buf_(new std::uint8_t[capacity_]) {
  config_.max_payload = std::min<std::size_t>(config_.max_payload, 0xFFFF);
}

void XbusFramer::reset() noexcept {
  head_ = tail_ = 0;
  pending_ = {};
  at_end_ = false;
}

void XbusFramer::push(ByteSpan data) noexcept {
  // Bytes of the previous chunk that next() has not pulled in yet are kept as far as they fit.
  while (!pending_.empty() && refill()) {
  }
  stats_.dropped_bytes += pending_.size();
  pending_ = data;
  stats_.bytes_in += data.size();
  if (!data.empty()) {
    at_end_ = false;  // the stream goes on after all
  }
}

bool XbusFramer::refill() noexcept {
  if (pending_.empty()) {
    return false;
  }
  if (head_ > 0) {
    std::memmove(buf_.get(), buf_.get() + head_, tail_ - head_);
    tail_ -= head_;
    head_ = 0;
  }
  const std::size_t n = std::min(pending_.size(), capacity_ - tail_);
  if (n == 0) {
    return false;
  }
  std::memcpy(buf_.get() + tail_, pending_.data(), n);
  tail_ += n;
  pending_ = pending_.subspan(n);
  return true;
}

void XbusFramer::skip_to_preamble() noexcept {
  const std::size_t avail = tail_ - head_;
  if (avail == 0 || buf_[head_] == kPreamble) {
    return;
  }
  const void* p = std::memchr(buf_.get() + head_, kPreamble, avail);
  const std::size_t skip =
      p == nullptr
          ? avail
          : static_cast<std::size_t>(static_cast<const std::uint8_t*>(p) - (buf_.get() + head_));
  stats_.garbage_bytes += skip;
  head_ += skip;
}

XbusFramer::Candidate XbusFramer::examine(XbusFrame& out, std::size_t& frame_size) noexcept {
  const std::uint8_t* h = buf_.get() + head_;
  const std::size_t avail = tail_ - head_;
  if (avail < kStandardHeaderSize) {
    return Candidate::kNeedMore;
  }
  const std::uint8_t bid = h[1];
  const std::uint8_t mid = h[2];
  if (config_.reject_bid0_mid0 && bid == 0 && mid == 0) {
    ++stats_.rejected_headers;
    return Candidate::kReject;
  }
  std::size_t header = kStandardHeaderSize;
  std::size_t n = h[3];
  if (h[3] == kExtendedLengthMarker) {
    if (avail < kExtendedHeaderSize) {
      return Candidate::kNeedMore;
    }
    header = kExtendedHeaderSize;
    n = (static_cast<std::size_t>(h[4]) << 8U) | h[5];
  }
  if (n > config_.max_payload) {
    ++stats_.oversize_lengths;
    return Candidate::kReject;
  }
  const std::size_t total = header + n + kChecksumSize;
  if (avail < total) {
    return Candidate::kNeedMore;
  }
  unsigned sum = 0;
  for (std::size_t i = 1; i < total; ++i) {
    sum += h[i];
  }
  if ((sum & 0xFFU) != 0) {
    ++stats_.bad_checksums;
    return Candidate::kReject;
  }
  out.bid = bid;
  out.mid = mid;
  out.payload = ByteSpan(h + header, n);
  frame_size = total;
  return Candidate::kFrame;
}

void XbusFramer::drop_candidate() noexcept {
  ++head_;
  ++stats_.garbage_bytes;
}

bool XbusFramer::next(XbusFrame& out) noexcept {
  for (;;) {
    skip_to_preamble();
    if (head_ == tail_) {
      if (!refill()) {
        return false;
      }
      continue;
    }
    std::size_t size = 0;
    switch (examine(out, size)) {
      case Candidate::kFrame:
        head_ += size;
        ++stats_.frames;
        return true;
      case Candidate::kReject:
        ++stats_.resyncs;
        drop_candidate();
        break;
      case Candidate::kNeedMore:
        if (refill()) {
          break;
        }
        if (!at_end_) {
          return false;
        }
        ++stats_.truncated_at_end;
        drop_candidate();
        break;
    }
  }
}

}  // namespace lins::xsens

// XbusFramer: finds checksummed Xbus frames in a byte stream fed in arbitrary chunks
// (wire-formats.md §3.2, §3.11, §4.3 items 1-6). One buffer allocated in the constructor.
//
// Resync rule: a candidate header (0xFA ...) that fails any check (BID 0 + MID 0, length above
// the maximum, checksum) is dropped and scanning resumes at the byte after that 0xFA, so a good
// frame hidden inside the claimed length of a false header is still found.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "drivers/xsens/xbus_constants.hpp"
#include "lins/common/bytes.hpp"

namespace lins::xsens {

/// One frame; `payload` points into the framer's buffer and stays valid until the next call to
/// push(), next() or finish() on that framer.
struct XbusFrame {
  std::uint8_t bid = 0;
  std::uint8_t mid = 0;
  ByteSpan payload;
};

struct XbusFramerConfig {
  std::size_t max_payload = kMaxPayloadSdk;  ///< longer claimed lengths are rejected (8185 SDK)
  bool reject_bid0_mid0 = true;              ///< SDK rule: BID 0 + MID 0 is a false header
};

struct XbusFramerStats {
  std::uint64_t frames = 0;            ///< good frames returned
  std::uint64_t bytes_in = 0;          ///< bytes pushed
  std::uint64_t bad_checksums = 0;     ///< complete candidates whose checksum failed
  std::uint64_t oversize_lengths = 0;  ///< candidates announcing more than max_payload
  std::uint64_t rejected_headers = 0;  ///< BID 0 + MID 0 candidates
  std::uint64_t resyncs = 0;           ///< candidates dropped (any reason), scan resumed at +1
  std::uint64_t garbage_bytes = 0;     ///< bytes skipped outside good frames
  std::uint64_t truncated_at_end = 0;  ///< incomplete candidates left when finish() was called
  std::uint64_t dropped_bytes = 0;     ///< bytes lost because push() came before next() drained
};

class XbusFramer {
 public:
  explicit XbusFramer(XbusFramerConfig config = {});

  /// Hands the framer the next chunk of the stream (not copied until next() needs it: `data`
  /// must stay valid until next() has returned false). Bytes of an earlier chunk not yet
  /// pulled in by next() are kept as far as the buffer holds them; the rest is counted in
  /// dropped_bytes (drain next() before pushing again to never lose any).
  void push(ByteSpan data) noexcept;

  /// The next good frame; false when more bytes are needed.
  [[nodiscard]] bool next(XbusFrame& out) noexcept;

  /// End of stream: afterwards next() no longer waits for incomplete candidates; each is
  /// counted in truncated_at_end and scanning continues at the byte after its 0xFA. A later
  /// push() of non-empty data cancels it.
  void finish() noexcept { at_end_ = true; }

  /// push(data) then every frame to `on_frame(const XbusFrame&)`.
  template <typename OnFrame>
  void push(ByteSpan data, OnFrame&& on_frame) {
    push(data);
    XbusFrame f;
    while (next(f)) {
      on_frame(static_cast<const XbusFrame&>(f));
    }
  }

  /// Drops buffered bytes and the end-of-stream mark (counters are kept).
  void reset() noexcept;

  [[nodiscard]] const XbusFramerStats& stats() const noexcept { return stats_; }
  [[nodiscard]] std::size_t buffered() const noexcept { return tail_ - head_; }
  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }

 private:
  enum class Candidate : std::uint8_t { kFrame, kNeedMore, kReject };
  Candidate examine(XbusFrame& out, std::size_t& frame_size) noexcept;
  void drop_candidate() noexcept;
  bool refill() noexcept;
  void skip_to_preamble() noexcept;

  XbusFramerConfig config_;
  std::size_t capacity_;
  std::unique_ptr<std::uint8_t[]> buf_;
  std::size_t head_ = 0;
  std::size_t tail_ = 0;
  ByteSpan pending_;
  bool at_end_ = false;
  XbusFramerStats stats_;
};

}  // namespace lins::xsens

// XbusFramer: table-driven cases (wire-formats.md §4.3 items 1-6), each fed whole, split at
// every offset and byte by byte; all feedings must give the same frames and counters.
#include "drivers/xsens/xbus_framer.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <string>
#include <vector>

#include "tests/xsens/test_bytes.hpp"

namespace lins::xsens {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct Got {
  std::uint8_t bid;
  std::uint8_t mid;
  Bytes payload;
  friend bool operator==(const Got&, const Got&) = default;
};

struct Result {
  std::vector<Got> frames;
  XbusFramerStats stats;
};

void drain(XbusFramer& f, std::vector<Got>& out) {
  XbusFrame fr;
  while (f.next(fr)) {
    out.push_back({fr.bid, fr.mid, Bytes(fr.payload.begin(), fr.payload.end())});
  }
}

Result feed(const Bytes& stream, const std::vector<std::size_t>& cuts, XbusFramerConfig cfg) {
  XbusFramer f(cfg);
  Result r;
  std::size_t from = 0;
  for (std::size_t cut : cuts) {
    f.push(ByteSpan(stream).subspan(from, cut - from));
    drain(f, r.frames);
    from = cut;
  }
  f.push(ByteSpan(stream).subspan(from));
  drain(f, r.frames);
  f.finish();
  drain(f, r.frames);
  r.stats = f.stats();
  return r;
}

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

Bytes pattern(std::size_t n, std::uint8_t seed) {
  Bytes b(n);
  for (std::size_t i = 0; i < n; ++i) b[i] = static_cast<std::uint8_t>((i * 37 + seed) % 250);
  return b;  // values < 250: never 0xFA
}

struct Case {
  std::string name;
  Bytes stream;
  std::vector<Got> frames;
  std::uint64_t bad_checksums = 0;
  std::uint64_t oversize = 0;
  std::uint64_t rejected = 0;
  std::uint64_t truncated = 0;
  XbusFramerConfig config{};
};

const Bytes kAck = test::hex("FA FF 31 00 D0");
const Got kAckGot{0xFF, 0x31, {}};
const Bytes kData = pattern(40, 3);
const Bytes kDataFrame = test::frame(0x36, kData);
const Got kDataGot{0xFF, 0x36, kData};

Bytes flipped(Bytes b, std::size_t at) {
  b[at] ^= 0x40;
  return b;
}

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"clean", cat({kAck, kDataFrame, kAck}), {kAckGot, kDataGot, kAckGot}});
  // FA FA 22 FF: extended length FA FF -> oversize; FA 22 FF FA: 250 bytes never complete ->
  // truncated at the end, after which the good frame is still found.
  c.push_back({"garbage_before",
               cat({test::hex("00 11 FA FA 22 FF"), kDataFrame}),
               {kDataGot},
               0,
               1,
               0,
               1});
  c.push_back({"garbage_between",
               cat({kAck, test::hex("FA 01 02 03 04 05 06 07"), kDataFrame}),
               {kAckGot, kDataGot},
               1});
  c.push_back({"truncated_at_end",
               cat({kDataFrame, Bytes(kDataFrame.begin(), kDataFrame.begin() + 20)}),
               {kDataGot},
               0,
               0,
               0,
               1});
  c.push_back({"flipped_payload_byte", cat({flipped(kDataFrame, 10), kAck}), {kAckGot}, 1});
  c.push_back({"flipped_length_byte",
               cat({flipped(kDataFrame, 3), kDataFrame, kAck, kAck, kAck, kAck}),
               {kDataGot, kAckGot, kAckGot, kAckGot, kAckGot},
               1});
  c.push_back({"flipped_checksum",
               cat({kAck, flipped(kDataFrame, kDataFrame.size() - 1), kAck}),
               {kAckGot, kAckGot},
               1});
  {
    // A false header claiming 8000 bytes hides good frames; they must not be skipped.
    Bytes hidden;
    for (int i = 0; i < 250; ++i) hidden = cat({hidden, kDataFrame});
    c.push_back(
        {"false_preamble_huge_length", cat({test::hex("FA FF 36 FF 1F 40"), hidden, kAck}), {}, 1});
    for (int i = 0; i < 250; ++i) c.back().frames.push_back(kDataGot);
    c.back().frames.push_back(kAckGot);
  }
  c.push_back({"false_preamble_at_end",
               cat({kAck, test::hex("FA FF 36 FF 1F 40 01 02"), kAck}),
               {kAckGot, kAckGot},
               0,
               0,
               0,
               1});
  c.push_back({"oversize_length", cat({test::hex("FA FF 36 FF FF FF"), kAck}), {kAckGot}, 0, 1});
  c.push_back({"bid0_mid0_rejected", cat({test::hex("FA 00 00 00 00"), kAck}), {kAckGot}, 0, 0, 1});
  c.push_back({"bid0_mid0_allowed",
               test::hex("FA 00 00 00 00"),
               {{0, 0, {}}},
               0,
               0,
               0,
               0,
               XbusFramerConfig{kMaxPayloadSdk, false}});
  c.push_back({"zero_length_acks", cat({kAck, kAck, kAck}), {kAckGot, kAckGot, kAckGot}});
  c.push_back({"other_bid", test::frame(0x01, 0x36, kData), {{0x01, 0x36, kData}}});
  for (std::size_t n : {254U, 255U, 300U, 8185U}) {
    const Bytes p = pattern(n, 11);
    c.push_back({"payload_" + std::to_string(n),
                 cat({kAck, test::frame(0x36, p), kAck}),
                 {kAckGot, {0xFF, 0x36, p}, kAckGot}});
  }
  {
    const Bytes p = pattern(3000, 5);
    c.push_back({"above_configured_max",
                 cat({test::frame(0x36, p), kAck}),
                 {kAckGot},
                 0,
                 1,
                 0,
                 0,
                 XbusFramerConfig{2048, true}});
  }
  c.push_back({"non_canonical_extended_short", test::hex("FA FF 31 FF 00 00 D1"), {kAckGot}});
  c.push_back({"only_garbage", pattern(100, 1), {}});
  c.push_back({"empty", {}, {}});
  return c;
}

void check(const Case& k, const Result& r, const std::string& how) {
  SCOPED_TRACE(k.name + " " + how);
  ASSERT_EQ(r.frames.size(), k.frames.size());
  EXPECT_TRUE(r.frames == k.frames);
  EXPECT_EQ(r.stats.frames, k.frames.size());
  EXPECT_EQ(r.stats.bad_checksums, k.bad_checksums);
  EXPECT_EQ(r.stats.oversize_lengths, k.oversize);
  EXPECT_EQ(r.stats.rejected_headers, k.rejected);
  EXPECT_EQ(r.stats.truncated_at_end, k.truncated);
  EXPECT_EQ(r.stats.resyncs, k.bad_checksums + k.oversize + k.rejected);
  EXPECT_EQ(r.stats.bytes_in, k.stream.size());
  std::uint64_t framed = 0;
  for (const auto& g : r.frames) framed += xbus_frame_size(g.payload.size());
  if (k.name != "non_canonical_extended_short") {
    EXPECT_EQ(r.stats.garbage_bytes + framed, k.stream.size());  // every byte accounted for
  }
}

TEST(XsensFramer, TableWholeStream) {
  for (const Case& k : cases()) check(k, feed(k.stream, {}, k.config), "whole");
}

TEST(XsensFramer, TableSplitAtEveryOffset) {
  for (const Case& k : cases()) {
    const std::size_t step = k.stream.size() > 2000 ? 97 : 1;
    for (std::size_t cut = 0; cut <= k.stream.size(); cut += step) {
      check(k, feed(k.stream, {cut}, k.config), "cut " + std::to_string(cut));
      if (HasFatalFailure()) return;
    }
  }
}

TEST(XsensFramer, TableByteByByte) {
  for (const Case& k : cases()) {
    std::vector<std::size_t> cuts(k.stream.size());
    std::iota(cuts.begin(), cuts.end(), std::size_t{0});
    check(k, feed(k.stream, cuts, k.config), "bytewise");
  }
}

TEST(XsensFramer, CallbackPushAndPartialKeptAcrossPushes) {
  XbusFramer f;
  std::vector<std::uint8_t> mids;
  const Bytes s = cat({kDataFrame, kAck});
  f.push(ByteSpan(s).first(10), [&](const XbusFrame& fr) { mids.push_back(fr.mid); });
  EXPECT_TRUE(mids.empty());
  EXPECT_EQ(f.buffered(), 10U);
  f.push(ByteSpan(s).subspan(10), [&](const XbusFrame& fr) { mids.push_back(fr.mid); });
  EXPECT_EQ(mids, (std::vector<std::uint8_t>{0x36, 0x31}));
  EXPECT_EQ(f.buffered(), 0U);
}

TEST(XsensFramer, PushWithoutDrainingKeepsWhatFitsAndCountsTheRest) {
  Bytes s;
  for (int i = 0; i < 1000; ++i) s = cat({s, kDataFrame});  // 45 000 bytes
  XbusFramer f;
  f.push(s);
  f.push(kAck);  // the first chunk was never drained
  f.finish();    // the kept bytes end inside a frame: that one is truncated, the ack follows
  std::size_t data = 0, acks = 0;
  XbusFrame fr;
  while (f.next(fr)) (fr.mid == 0x36 ? data : acks)++;
  EXPECT_EQ(data, f.capacity() / kDataFrame.size());
  EXPECT_EQ(acks, 1U);
  EXPECT_EQ(f.stats().dropped_bytes, s.size() - f.capacity());
  EXPECT_EQ(f.stats().bad_checksums, 0U);
  EXPECT_EQ(f.stats().truncated_at_end, 1U);
}

TEST(XsensFramer, ChunkLargerThanBufferIsFullyFramed) {
  Bytes s;
  for (int i = 0; i < 2000; ++i) s = cat({s, kDataFrame});  // 2000 x 45 bytes > 16 KiB buffer
  XbusFramer f;
  std::size_t n = 0;
  f.push(s, [&](const XbusFrame& fr) { n += fr.payload.size() == kData.size() ? 1 : 0; });
  EXPECT_EQ(n, 2000U);
  EXPECT_GE(s.size(), 4 * f.capacity());
}

}  // namespace
}  // namespace lins::xsens

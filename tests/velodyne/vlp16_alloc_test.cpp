// The hot path allocates nothing: decoding data and position packets after warm-up makes no
// call to global operator new (counted by the lins_alloc_counter object library).
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "drivers/velodyne/vlp16_decoder.hpp"
#include "drivers/velodyne/vlp16_encoder.hpp"
#include "drivers/velodyne/vlp16_position.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/velodyne/vlp16_test_util.hpp"

namespace lins {
namespace {

void* volatile g_sink = nullptr;

TEST(Vlp16Allocation, CounterSeesAnAllocation) {  // the counter is linked and working
  const test::AllocationScope scope;
  auto block = std::make_unique<std::array<char, 64>>();
  g_sink = block.get();
  EXPECT_EQ(scope.count(), 1U);
}

TEST(Vlp16Allocation, DecodingAllocatesNothing) {
  // Strongest, last, dual and a packet with a bad block, plus position packets with and
  // without a sentence (encoded before counting: the encoder is not the hot path).
  std::vector<std::array<std::uint8_t, 1206>> packets;
  for (const std::uint8_t mode : {0x37, 0x38, 0x39}) {
    packets.push_back(encode_vlp16_data_packet(test::make_single_spec(35000, 40, mode)));
  }
  packets.push_back(packets.front());
  packets.back()[300] = 0;  // block 3 flag
  const std::string rmc =
      make_nmea_sentence("GPRMC,214106,A,3707.8178,N,12139.2690,W,010.3,188.2,230715,013.8,E,D");
  const auto pos_rmc = encode_vlp16_position_packet(1000, 2, rmc);
  const auto pos_empty = encode_vlp16_position_packet(1000, 0, "");

  const Vlp16Decoder decoder(Vlp16DecoderOptions{});
  PacketPoints out;
  Vlp16DecoderStats stats;
  for (const auto& p : packets) stats.add(decoder.decode(p, out), out);  // warm-up

  const test::AllocationScope scope;
  std::uint64_t decoded = 0;
  for (int round = 0; round < 100; ++round) {
    for (const auto& p : packets) {
      const auto r = decoder.decode(p, out);
      stats.add(r, out);
      decoded += r.has_value() ? 1U : 0U;
    }
    const auto a = decode_vlp16_position_packet(pos_rmc);
    const auto b = decode_vlp16_position_packet(pos_empty);
    decoded += (a.has_value() && a->nmea_status == NmeaStatus::kOk) ? 1U : 0U;
    decoded += b.has_value() ? 1U : 0U;
  }
  EXPECT_EQ(scope.count(), 0U);
  EXPECT_EQ(decoded, 600U);
  EXPECT_EQ(stats.bad_blocks, 101U);
}

}  // namespace
}  // namespace lins

// Zero heap allocations per frame after warm-up: framing + MTData2 decode + message decoding +
// the configurator, counted with the global operator new counter (lins_alloc_counter).
#include <gtest/gtest.h>

#include <vector>

#include "drivers/xsens/mtdata2_decoder.hpp"
#include "drivers/xsens/xbus_framer.hpp"
#include "drivers/xsens/xbus_messages.hpp"
#include "drivers/xsens/xsens_device_configurator.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/xsens/test_bytes.hpp"

namespace lins::xsens {
namespace {

std::vector<std::uint8_t> stream_of(std::size_t messages) {
  std::vector<std::uint8_t> s;
  std::vector<std::uint8_t> frame(512);
  for (std::size_t i = 0; i < messages; ++i) {
    MtData2Builder b;
    (void)b.add_u16(xdi::kPacketCounter, static_cast<std::uint16_t>(i));
    (void)b.add_u32(xdi::kSampleTimeFine, static_cast<std::uint32_t>(25 * i));
    (void)b.add_utc_time(1'700'000'000'000'000'000LL + static_cast<TimeNs>(i) * 2'500'000, 0x37);
    (void)b.add_vec3(xdi::kAcceleration, 0.1, -0.2, 9.81);
    (void)b.add_vec3(make_xdi(xdi::kRateOfTurn, NumberFormat::kFp1632), 0.01, 0.02, -0.03);
    (void)b.add_quaternion(
        make_xdi(xdi::kQuaternion, NumberFormat::kFloat32, CoordinateFrame::kNed), 1, 0, 0, 0);
    (void)b.add_u32(xdi::kStatusWord, 3);
    const std::size_t n = b.write_frame(frame);
    s.insert(s.end(), frame.begin(), frame.begin() + static_cast<long>(n));
    if (i % 7 == 0) s.push_back(0xFA);  // garbage now and then
  }
  return s;
}

TEST(XsensAlloc, NoAllocationPerFrameAfterWarmUp) {
  const auto s = stream_of(2000);
  XbusFramer framer;
  std::size_t decoded = 0;
  double sum = 0.0;
  const auto handle = [&](const XbusFrame& f) {
    const auto m = decode_mtdata2(f.payload);
    if (m.has_value()) {
      ++decoded;
      sum += m->acceleration[2] + m->quaternion[1];
    }
  };
  framer.push(ByteSpan(s).first(1000), handle);  // warm-up
  const lins::test::AllocationScope scope;
  for (std::size_t at = 1000; at < s.size(); at += 333) {
    framer.push(ByteSpan(s).subspan(at, std::min<std::size_t>(333, s.size() - at)), handle);
  }
  framer.finish();
  framer.push({}, handle);
  EXPECT_EQ(scope.count(), 0U);
  EXPECT_EQ(decoded, 2000U);
  EXPECT_GT(sum, 0.0);
}

TEST(XsensAlloc, ConfiguratorAndMessagesDoNotAllocate) {
  MtiConfigurator c(MtiConfiguratorSettings{});
  const std::vector<std::uint8_t> ack_list(24, 0x10);
  const lins::test::AllocationScope scope;
  c.start(0);
  (void)c.take_output();
  c.on_frame({kBusMaster, mid::kError, ByteSpan(ack_list).first(1)}, 1);
  c.on_time(kNsPerSec);
  c.on_time(2 * kNsPerSec);
  c.on_time(3 * kNsPerSec);
  (void)c.take_output();
  (void)decode_output_configuration(ack_list);
  (void)decode_firmware_rev(ack_list);
  EXPECT_TRUE(c.failed());
  EXPECT_EQ(scope.count(), 0U);
}

}  // namespace
}  // namespace lins::xsens

// Golden tests on the real captures in ../shared/data/xsens (skipped visibly when absent):
// einride/xsens-go t1 (float32), t2 (fp12.20), t4 (float64) against the Go library's decoded
// values; aarondewindt 400 Hz raw serial capture; scottapotamas MTi-300 against MT Manager.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "drivers/xsens/mtdata2_decoder.hpp"
#include "drivers/xsens/utc_time.hpp"
#include "drivers/xsens/xbus_framer.hpp"
#include "drivers/xsens/xbus_messages.hpp"
#include "tests/support/shared_data.hpp"
#include "tests/xsens/golden_text.hpp"
#include "tests/xsens/test_bytes.hpp"

namespace lins::xsens {
namespace {

using F = MtData2Field;
using Bytes = std::vector<std::uint8_t>;

struct Framed {
  std::vector<std::pair<std::uint8_t, Bytes>> frames;  // mid, payload
  std::vector<Bytes> raw;                              // whole frames
  XbusFramerStats stats;
};

Framed frame_file(const std::filesystem::path& p, std::size_t chunk = 64) {
  const std::string s = lins::test::read_file(p);
  const ByteSpan all(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  XbusFramer framer;
  Framed out;
  const auto take = [&](const XbusFrame& f) {
    out.frames.emplace_back(f.mid, Bytes(f.payload.begin(), f.payload.end()));
    Bytes whole = test::frame(f.bid, f.mid, out.frames.back().second);
    out.raw.push_back(std::move(whole));
  };
  for (std::size_t at = 0; at < all.size(); at += chunk) {
    framer.push(all.subspan(at, std::min(chunk, all.size() - at)), take);
  }
  framer.finish();
  framer.push({}, take);
  out.stats = framer.stats();
  return out;
}

double num(const std::string& s) {
  return std::strtod(s.c_str(), nullptr);
}

void compare_gnss(const GnssPvt& g, const test::GoldenItem& it) {
  const std::vector<std::pair<const char*, long long>> fields{{"ITOW", g.itow_ms},
                                                              {"Year", g.year},
                                                              {"Month", g.month},
                                                              {"Day", g.day},
                                                              {"Hour", g.hour},
                                                              {"Min", g.minute},
                                                              {"Sec", g.second},
                                                              {"Valid", g.valid},
                                                              {"TAcc", g.t_acc_ns},
                                                              {"Nano", g.nano},
                                                              {"FixType", g.fix_type},
                                                              {"Flags", g.flags},
                                                              {"NumSV", g.num_sv},
                                                              {"Reserved1", g.reserved1},
                                                              {"Lon", g.lon_1e7deg},
                                                              {"Lat", g.lat_1e7deg},
                                                              {"Height", g.height_mm},
                                                              {"HMSL", g.hmsl_mm},
                                                              {"HAcc", g.h_acc_mm},
                                                              {"VAcc", g.v_acc_mm},
                                                              {"VelN", g.vel_n_mm_s},
                                                              {"VelE", g.vel_e_mm_s},
                                                              {"VelD", g.vel_d_mm_s},
                                                              {"GSpeed", g.ground_speed_mm_s},
                                                              {"HeadMot", g.head_mot_1e5deg},
                                                              {"SAcc", g.s_acc_mm_s},
                                                              {"HeadAcc", g.head_acc_1e5deg},
                                                              {"HeadVeh", g.head_veh_1e5deg},
                                                              {"GDOP", g.gdop},
                                                              {"PDOP", g.pdop},
                                                              {"TDOP", g.tdop},
                                                              {"VDOP", g.vdop},
                                                              {"HDOP", g.hdop},
                                                              {"NDOP", g.ndop},
                                                              {"EDOP", g.edop}};
  EXPECT_EQ(it.kv.size(), fields.size());
  for (const auto& [key, got] : fields) {
    EXPECT_EQ(got, std::stoll(it.value(key))) << key;
  }
}

// Compares one decoded message with one xsens-go golden record, item by item.
void compare_einride(const MtData2Message& m, const test::GoldenRecord& rec) {
  std::uint32_t expected_present = 0;
  const double d2r = std::numbers::pi / 180.0;
  for (const test::GoldenItem& it : rec) {
    SCOPED_TRACE(it.name);
    const std::string b = it.base();
    const auto v3 = [&](const Vec3d& got) {
      EXPECT_EQ(got[0], num(it.value("X")));
      EXPECT_EQ(got[1], num(it.value("Y")));
      EXPECT_EQ(got[2], num(it.value("Z")));
    };
    if (b == "PacketCounter") {
      expected_present |= static_cast<std::uint32_t>(F::kPacketCounter);
      EXPECT_EQ(m.packet_counter, std::stoul(it.value("")));
    } else if (b == "SampleTimeFine") {
      expected_present |= static_cast<std::uint32_t>(F::kSampleTimeFine);
      EXPECT_EQ(m.sample_time_fine, std::stoul(it.value("")));
    } else if (b == "UTCTime") {
      expected_present |= static_cast<std::uint32_t>(F::kUtcTime);
      const auto want = test::parse_rfc3339(it.value(""));
      ASSERT_TRUE(want.has_value());
      EXPECT_EQ(m.utc_time_ns, *utc_fields_to_time_ns(*want));
    } else if (b == "StatusWord") {
      expected_present |= static_cast<std::uint32_t>(F::kStatusWord);
      EXPECT_EQ(m.status_word, test::parse_bits(it.value("")));
    } else if (b == "StatusByte") {
      expected_present |= static_cast<std::uint32_t>(F::kStatusByte);
      EXPECT_EQ(m.status_byte, test::parse_bits(it.value("")));
    } else if (b == "EulerAngles") {
      expected_present |= static_cast<std::uint32_t>(F::kEulerAngles);
      EXPECT_EQ(m.euler_rad[0], num(it.value("X")) * d2r);
      EXPECT_EQ(m.euler_rad[1], num(it.value("Y")) * d2r);
      EXPECT_EQ(m.euler_rad[2], num(it.value("Z")) * d2r);
    } else if (b == "Acceleration") {
      expected_present |= static_cast<std::uint32_t>(F::kAcceleration);
      v3(m.acceleration);
    } else if (b == "DeltaV") {
      expected_present |= static_cast<std::uint32_t>(F::kDeltaV);
      v3(m.delta_v);
    } else if (b == "RateOfTurn") {
      expected_present |= static_cast<std::uint32_t>(F::kRateOfTurn);
      v3(m.rate_of_turn);
    } else if (b == "VelocityXYZ") {
      expected_present |= static_cast<std::uint32_t>(F::kVelocityXyz);
      v3(m.velocity_xyz);
    } else if (b == "DeltaQ") {
      expected_present |= static_cast<std::uint32_t>(F::kDeltaQ);
      for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(m.delta_q[i], num(it.value("Q" + std::to_string(i))));
      }
    } else if (b == "LatLon") {
      expected_present |= static_cast<std::uint32_t>(F::kLatLon);
      EXPECT_EQ(m.lat_lon_deg[0], num(it.value("Lat")));
      EXPECT_EQ(m.lat_lon_deg[1], num(it.value("Lon")));
    } else if (b == "AltitudeEllipsoid") {
      expected_present |= static_cast<std::uint32_t>(F::kAltitudeEllipsoid);
      EXPECT_EQ(m.altitude_ellipsoid_m, num(it.value("")));
    } else if (b == "GNSSPVTData") {
      expected_present |= static_cast<std::uint32_t>(F::kGnssPvtData);
      compare_gnss(m.gnss_pvt, it);
    } else {
      ADD_FAILURE() << "golden item not handled";
    }
  }
  EXPECT_EQ(m.present, expected_present);
}

class XsensEinrideCapture : public ::testing::TestWithParam<int> {};

TEST_P(XsensEinrideCapture, OutputMatchesGoldens) {
  const std::string t = "xsens/einride_mti_t" + std::to_string(GetParam());
  LINS_REQUIRE_SHARED_FILE(bin, t + "_output.bin");
  LINS_REQUIRE_SHARED_FILE(golden, t + "_output.golden");
  LINS_REQUIRE_SHARED_FILE(messages, t + "_messages.golden");
  const Framed fr = frame_file(bin);
  EXPECT_EQ(fr.stats.frames, 100U);
  EXPECT_EQ(fr.stats.bad_checksums, 0U);
  EXPECT_EQ(fr.stats.garbage_bytes, 0U);
  EXPECT_EQ(fr.stats.truncated_at_end, 0U);
  // The framer's frames are byte for byte the messages in the hex golden.
  std::istringstream hexes(lins::test::read_file(messages));
  std::string line;
  std::size_t i = 0;
  while (std::getline(hexes, line)) {
    ASSERT_LT(i, fr.raw.size());
    EXPECT_EQ(fr.raw[i], test::hex(line)) << "message " << i;
    ++i;
  }
  EXPECT_EQ(i, 100U);
  const auto records = test::parse_go_golden(lins::test::read_file(golden));
  ASSERT_EQ(records.size(), fr.frames.size());
  std::uint16_t prev_counter = 0;
  std::uint32_t prev_time = 0;
  std::int64_t gnss_step = 0;
  std::size_t gnss_only = 0;
  for (std::size_t k = 0; k < records.size(); ++k) {
    SCOPED_TRACE("message " + std::to_string(k));
    ASSERT_EQ(fr.frames[k].first, mid::kMtData2);
    const auto m = decode_mtdata2(fr.frames[k].second);
    ASSERT_TRUE(m.has_value());
    EXPECT_EQ(m->unknown_packets, 0);
    EXPECT_EQ(m->size_mismatch_packets, 0);
    EXPECT_TRUE(m->utc_valid());
    compare_einride(*m, records[k]);
    // §3.12: GNSS-only messages put 0x7010 first and carry a SampleTimeFine earlier than the
    // preceding inertial message (-419 ticks in t1); the next message catches up (+519).
    const std::int64_t step = static_cast<std::int64_t>(m->sample_time_fine) - prev_time;
    const bool gnss_first = load_be<std::uint16_t>(fr.frames[k].second, 0) == xdi::kGnssPvtData;
    if (k > 0) {
      EXPECT_EQ(static_cast<std::uint16_t>(m->packet_counter - prev_counter), 1);  // continuous
      if (gnss_first) {
        EXPECT_LT(step, 0);
        gnss_step = step;
      } else {
        EXPECT_EQ(step, gnss_step != 0 ? 100 - gnss_step : 100);
        gnss_step = 0;
      }
    }
    if (gnss_first) {
      ++gnss_only;
      EXPECT_TRUE(m->has(F::kGnssPvtData));
      EXPECT_FALSE(m->has(F::kAcceleration));
      if (GetParam() == 1) {
        EXPECT_EQ(step, -419);
      }
    }
    prev_counter = m->packet_counter;
    prev_time = m->sample_time_fine;
  }
  EXPECT_EQ(gnss_only, 4U);  // GNSS PVT at 4 Hz over 1 s
}

TEST_P(XsensEinrideCapture, OutputConfigurationMatchesGolden) {
  const std::string t = "xsens/einride_mti_t" + std::to_string(GetParam());
  LINS_REQUIRE_SHARED_FILE(bin, t + "_outputconfig.bin");
  LINS_REQUIRE_SHARED_FILE(golden, t + "_outputconfig.golden");
  const std::string raw = lins::test::read_file(bin);
  const Bytes payload(raw.begin(), raw.end());
  const auto c = decode_output_configuration(payload);
  ASSERT_TRUE(c.has_value());
  const auto rec = test::parse_go_golden(lins::test::read_file(golden));
  ASSERT_EQ(rec.size(), 1U);
  ASSERT_EQ(rec[0].size(), c->count);
  for (std::size_t i = 0; i < c->count; ++i) {
    SCOPED_TRACE(rec[0][i].name);
    const auto want_xdi = test::go_name_to_xdi(rec[0][i].name);
    ASSERT_TRUE(want_xdi.has_value());
    EXPECT_EQ(c->entries[i].xdi, *want_xdi);
    const std::string& rate = rec[0][i].value("");
    EXPECT_EQ(c->entries[i].rate_hz, rate == "Max" ? kRateEveryPacket : std::stoul(rate));
  }
  Bytes again(payload.size());
  EXPECT_EQ(write_output_configuration_payload(c->view(), again), payload.size());
  EXPECT_EQ(again, payload);
}

INSTANTIATE_TEST_SUITE_P(T1Float32T2Fp1220T4Float64, XsensEinrideCapture,
                         ::testing::Values(1, 2, 4));

}  // namespace
}  // namespace lins::xsens

// Golden tests on two more real captures (skipped visibly when absent):
//  * aarondewindt/cw 400 Hz raw serial capture: starts and ends mid-message, 4023 MTData2, all
//    checksums good, PacketCounter jump of 7055 after 24 messages, BaroPressure at 50 Hz.
//  * scottapotamas/xsens-mti MTi-300: 6 MTData2 samples compared with MT Manager's decoded
//    values (parsed from the .md) and 24 configuration messages / acknowledgements.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "drivers/xsens/mtdata2_decoder.hpp"
#include "drivers/xsens/xbus_framer.hpp"
#include "drivers/xsens/xbus_messages.hpp"
#include "tests/support/shared_data.hpp"
#include "tests/xsens/golden_text.hpp"

namespace lins::xsens {
namespace {

using F = MtData2Field;
using Bytes = std::vector<std::uint8_t>;

struct Framed {
  std::vector<std::pair<std::uint8_t, Bytes>> frames;
  XbusFramerStats stats;
};

Framed frame_file(const std::filesystem::path& p, std::size_t chunk) {
  const std::string s = lins::test::read_file(p);
  const ByteSpan all(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  XbusFramer framer;
  Framed out;
  const auto take = [&](const XbusFrame& f) {
    out.frames.emplace_back(f.mid, Bytes(f.payload.begin(), f.payload.end()));
  };
  for (std::size_t at = 0; at < all.size(); at += chunk) {
    framer.push(all.subspan(at, std::min(chunk, all.size() - at)), take);
  }
  framer.finish();
  framer.push({}, take);
  out.stats = framer.stats();
  return out;
}

TEST(XsensAarondewindtCapture, Raw400HzSerialCapture) {
  LINS_REQUIRE_SHARED_FILE(bin, "xsens/aarondewindt_mti_400hz_raw.bin");
  const Framed fr = frame_file(bin, 1000);
  EXPECT_EQ(fr.stats.frames, 4023U);
  // Every message's checksum is good. The one bad checksum is a false candidate in the partial
  // message the capture starts with ("FA 50 01 36" at offset 5, 59 bytes claimed).
  EXPECT_EQ(fr.stats.bad_checksums, 1U);
  EXPECT_EQ(fr.stats.oversize_lengths, 0U);
  EXPECT_GE(fr.stats.garbage_bytes, 24U);        // the partial message before the first FA FF 36
  EXPECT_LT(fr.stats.garbage_bytes, 24U + 88U);  // ... plus at most one partial at the end
  EXPECT_GE(fr.stats.truncated_at_end, 1U);      // ends with a partial message
  ASSERT_EQ(fr.frames.size(), 4023U);
  std::size_t baro = 0;
  std::vector<std::size_t> gaps;
  MtData2Message prev;
  for (std::size_t i = 0; i < fr.frames.size(); ++i) {
    ASSERT_EQ(fr.frames[i].first, mid::kMtData2);
    const auto m = decode_mtdata2(fr.frames[i].second);
    ASSERT_TRUE(m.has_value()) << i;
    EXPECT_EQ(m->unknown_packets + m->size_mismatch_packets, 0) << i;
    ASSERT_TRUE(m->has(F::kPacketCounter) && m->has(F::kSampleTimeFine) &&
                m->has(F::kAcceleration) && m->has(F::kDeltaV) && m->has(F::kRateOfTurn) &&
                m->has(F::kDeltaQ) && m->has(F::kStatusWord))
        << i;
    baro += m->has(F::kBaroPressure) ? 1 : 0;
    if (m->has(F::kBaroPressure)) {
      EXPECT_GT(m->baro_pressure_pa, 90000.0);
      EXPECT_LT(m->baro_pressure_pa, 110000.0);
    }
    const double g = std::hypot(m->acceleration[0], m->acceleration[1], m->acceleration[2]);
    EXPECT_NEAR(g, 9.81, 0.3) << i;  // nearly static
    if (i > 0) {
      const auto dc = static_cast<std::uint16_t>(m->packet_counter - prev.packet_counter);
      const std::uint32_t dt = m->sample_time_fine - prev.sample_time_fine;
      if (dc != 1) {
        gaps.push_back(i);
        EXPECT_EQ(dc, 7055) << i;
        EXPECT_EQ(dt, 7055U * 25U) << i;  // 17.6 s of 400 Hz ticks
      } else {
        EXPECT_EQ(dt, 25U) << i;  // 400 Hz = 25 ticks of 0.1 ms
      }
    }
    prev = *m;
  }
  EXPECT_EQ(gaps, (std::vector<std::size_t>{24}));
  EXPECT_NEAR(static_cast<double>(baro), 4023.0 / 8.0, 2.0);  // 50 Hz of 400 Hz
}

// MT Manager's decoded line: "{(PacketCounter, 2 bytes, 42581), (Quaternion|Float|ENU, 16 bytes,
// (q0:   0.99801278, ...)), ...}" -> name -> list of numbers (StatusWord bits as one number).
std::map<std::string, std::vector<double>> parse_mtmanager(const std::string& line) {
  std::map<std::string, std::vector<double>> out;
  std::size_t at = 0;
  while ((at = line.find('(', at)) != std::string::npos) {
    const std::size_t comma = line.find(',', at);
    const std::string name = line.substr(at + 1, comma - at - 1);
    const std::size_t bytes = line.find("bytes,", comma);
    std::size_t end = line.find("),", bytes);
    if (end == std::string::npos) end = line.find(")}", bytes);
    std::string body = line.substr(bytes + 6, end - bytes - 6);
    std::vector<double> values;
    if (name == "StatusWord") {
      values.push_back(
          static_cast<double>(test::parse_bits(body.substr(body.find_first_of("01")))));
    } else {
      for (char& c : body) {
        if (c == '(' || c == ')' || c == ',') c = ' ';
      }
      std::istringstream in(body);
      std::string tok;
      while (in >> tok) {
        if (tok.back() != ':') values.push_back(std::strtod(tok.c_str(), nullptr));
      }
    }
    out[name.substr(0, name.find('|'))] = values;
    at = end + 1;
  }
  return out;
}

void expect_close(const std::vector<double>& want, std::initializer_list<double> got,
                  const std::string& what) {
  ASSERT_EQ(want.size(), got.size()) << what;
  std::size_t i = 0;
  for (double g : got) {
    EXPECT_NEAR(g, want[i], 5.1e-9) << what << "[" << i << "]";  // MT Manager prints 8 decimals
    ++i;
  }
}

TEST(XsensScottapotamasCapture, Mti300MatchesMtManager) {
  LINS_REQUIRE_SHARED_FILE(bin, "xsens/scottapotamas_mti300_packets_rebuilt.bin");
  LINS_REQUIRE_SHARED_FILE(md, "xsens/scottapotamas_mti300_mtmanager_packets.md");
  const Framed fr = frame_file(bin, 17);
  std::vector<std::map<std::string, std::vector<double>>> golden;
  std::istringstream lines(lins::test::read_file(md));
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("{(PacketCounter, 2 bytes", 0) == 0) golden.push_back(parse_mtmanager(line));
  }
  ASSERT_EQ(golden.size(), 6U);
  std::size_t samples = 0;
  for (const auto& [mid_value, payload] : fr.frames) {
    if (mid_value != mid::kMtData2) continue;
    ASSERT_LT(samples, golden.size());
    const auto& g = golden[samples++];
    const auto m = decode_mtdata2(payload);
    ASSERT_TRUE(m.has_value());
    EXPECT_EQ(m->packet_counter, g.at("PacketCounter").at(0));
    EXPECT_EQ(m->sample_time_fine, g.at("SampleTimeFine").at(0));
    EXPECT_EQ(m->status_word, g.at("StatusWord").at(0));
    const auto& q = m->quaternion;
    expect_close(g.at("Quaternion"), {q[0], q[1], q[2], q[3]}, "quaternion");
    if (g.count("Acceleration") != 0) {
      const auto& a = m->acceleration;
      expect_close(g.at("Acceleration"), {a[0], a[1], a[2]}, "acc");
      expect_close(g.at("DeltaV"), {m->delta_v[0], m->delta_v[1], m->delta_v[2]}, "dv");
      const auto& fa = m->free_acceleration;
      expect_close(g.at("FreeAcceleration"), {fa[0], fa[1], fa[2]}, "free acc");
      const auto& w = m->rate_of_turn;
      expect_close(g.at("RateOfTurn"), {w[0], w[1], w[2]}, "gyro");
      const auto& dq = m->delta_q;
      expect_close(g.at("DeltaQ"), {dq[0], dq[1], dq[2], dq[3]}, "dq");
    }
    EXPECT_EQ(m->has(F::kMagneticField), g.count("MagneticField") != 0);
    if (g.count("MagneticField") != 0) {
      const auto& b = m->magnetic_field;
      expect_close(g.at("MagneticField"), {b[0], b[1], b[2]}, "mag");
    }
    EXPECT_EQ(m->has(F::kTemperature), g.count("Temperature") != 0);
    if (g.count("Temperature") != 0) expect_close(g.at("Temperature"), {m->temperature_degc}, "T");
    EXPECT_EQ(m->has(F::kBaroPressure), g.count("BaroPressure") != 0);
    if (g.count("BaroPressure") != 0)
      expect_close(g.at("BaroPressure"), {m->baro_pressure_pa}, "p");
    EXPECT_EQ(m->packets, g.size());
    EXPECT_EQ(m->unknown_packets + m->size_mismatch_packets, 0);
  }
  EXPECT_EQ(samples, 6U);
  EXPECT_EQ(fr.stats.bad_checksums, 0U);
  EXPECT_EQ(fr.stats.garbage_bytes, 0U);
}

// "{(PacketCounter, Freq: 65535), (Quaternion|Float|ENU, Freq: 400), ...}" -> (type, rate).
std::vector<OutputConfigEntry> parse_mtmanager_config(const std::string& line) {
  static const std::map<std::string, std::uint16_t> kTypes{
      {"PacketCounter", xdi::kPacketCounter},
      {"SampleTimeFine", xdi::kSampleTimeFine},
      {"Quaternion", xdi::kQuaternion},
      {"Acceleration", xdi::kAcceleration},
      {"DeltaV", xdi::kDeltaV},
      {"FreeAcceleration", xdi::kFreeAcceleration},
      {"RateOfTurn", xdi::kRateOfTurn},
      {"DeltaQ", xdi::kDeltaQ},
      {"MagneticField", xdi::kMagneticField},
      {"Temperature", xdi::kTemperature},
      {"BaroPressure", xdi::kBaroPressure},
      {"StatusWord", xdi::kStatusWord}};
  std::vector<OutputConfigEntry> out;
  std::size_t at = 0;
  while ((at = line.find('(', at)) != std::string::npos) {
    const std::size_t comma = line.find(',', at);
    const std::string name = line.substr(at + 1, comma - at - 1);
    const std::size_t freq = line.find("Freq:", comma);
    const auto t = kTypes.find(name.substr(0, name.find('|')));
    EXPECT_NE(t, kTypes.end()) << name;
    out.push_back({t == kTypes.end() ? std::uint16_t{0} : t->second,
                   static_cast<std::uint16_t>(std::stoul(line.substr(freq + 5)))});
    at = freq;
  }
  return out;
}

TEST(XsensScottapotamasCapture, ConfigurationMessagesMatchMtManager) {
  LINS_REQUIRE_SHARED_FILE(bin, "xsens/scottapotamas_mti300_packets_rebuilt.bin");
  LINS_REQUIRE_SHARED_FILE(md, "xsens/scottapotamas_mti300_mtmanager_packets.md");
  const Framed fr = frame_file(bin, 5);
  std::vector<std::uint8_t> mids;
  for (const auto& f : fr.frames) {
    if (f.first != mid::kMtData2) mids.push_back(f.first);
  }
  // The sequence in the .md: bytes written (two configuration rounds), then the replies.
  const std::vector<std::uint8_t> want{0x30, 0x8E, 0xC0, 0x02, 0x0C, 0x12, 0x62, 0x62,
                                       0x10, 0x30, 0x02, 0x0C, 0x12, 0x62, 0x90, 0x62,
                                       0x10, 0x31, 0x8F, 0xC1, 0x03, 0x0D, 0x13, 0x63};
  EXPECT_EQ(mids, want);
  std::vector<std::vector<OutputConfigEntry>> md_configs;
  std::istringstream lines(lins::test::read_file(md));
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("{(PacketCounter, Freq:", 0) == 0)
      md_configs.push_back(parse_mtmanager_config(line));
  }
  ASSERT_EQ(md_configs.size(), 2U);  // the SetOutputConfiguration and its acknowledgement
  std::size_t config_seen = 0;
  for (const auto& [m, payload] : fr.frames) {
    if (m == mid::kSetOutputConfiguration || m == mid::kOutputConfiguration) {
      const auto c = decode_output_configuration(payload);
      ASSERT_TRUE(c.has_value());
      const auto& want_list = md_configs[m == mid::kSetOutputConfiguration ? 0 : 1];
      ASSERT_EQ(c->count, want_list.size());
      for (std::size_t i = 0; i < c->count; ++i) {
        EXPECT_EQ(xdi_type(c->entries[i].xdi), want_list[i].xdi) << i;
        EXPECT_EQ(xdi_format(c->entries[i].xdi), NumberFormat::kFloat32) << i;
        EXPECT_EQ(c->entries[i].rate_hz, want_list[i].rate_hz) << i;
      }
      ++config_seen;
    } else if (m == 0x03 || m == mid::kConfiguration) {  // InitMTResults / Configuration
      ASSERT_GE(payload.size(), 4U);
      const auto id = decode_device_id(ByteSpan(payload).first(4));
      ASSERT_TRUE(id.has_value());
      EXPECT_EQ(id->id, 0x037003F8U);  // "Device ID: 037003F8"
      if (m == mid::kConfiguration) {
        EXPECT_EQ(payload.size(), 118U);
      }
    } else if (m == mid::kFirmwareRev) {
      const auto r = decode_firmware_rev(payload);
      ASSERT_TRUE(r.has_value());
      EXPECT_EQ(r->major, 1);  // "Firmware: 1.8.2 build 37 rev 70964"
      EXPECT_EQ(r->minor, 8);
      EXPECT_EQ(r->revision, 2);
      EXPECT_EQ(r->build, 37U);
      EXPECT_EQ(r->svn_revision, 70964U);
    } else if (m == mid::kGoToConfigAck) {
      EXPECT_TRUE(payload.empty());
    }
  }
  EXPECT_EQ(config_seen, 2U);
}

}  // namespace
}  // namespace lins::xsens

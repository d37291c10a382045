// Position packet (wire-formats.md §1.9) and NMEA parsing: encoder round trips, checksum
// validation, RMC / GGA, empty and malformed sentences.
#include "drivers/velodyne/vlp16_position.hpp"

#include <gtest/gtest.h>

#include <string>

#include "drivers/velodyne/nmea.hpp"
#include "drivers/velodyne/vlp16_encoder.hpp"

namespace lins {
namespace {

// Sample from a real VLP-16 (gadomski/velodyne data/position.pcap, quoted in wire-formats §1.9).
constexpr std::string_view kRmc =
    "$GPRMC,214106,A,3707.8178,N,12139.2690,W,010.3,188.2,230715,013.8,E,D*05\r\n";

TEST(Vlp16Position, RoundTripWithRealRmcSentence) {
  const auto bytes = encode_vlp16_position_packet(2'467'110'195U, 2, kRmc);
  EXPECT_EQ(bytes[206], '$');
  const auto r = decode_vlp16_position_packet(bytes);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->timestamp_us, 2'467'110'195U);
  EXPECT_EQ(r->pps, Vlp16PpsStatus::kLocked);
  EXPECT_EQ(r->nmea_status, NmeaStatus::kOk);
  EXPECT_EQ(r->sentence_text(), kRmc.substr(0, kRmc.size() - 2));
  const NmeaFix& f = r->nmea;
  EXPECT_EQ(f.sentence, NmeaSentence::kRmc);
  EXPECT_TRUE(f.valid);
  EXPECT_EQ(f.hour, 21);
  EXPECT_EQ(f.minute, 41);
  EXPECT_EQ(f.second, 6);
  EXPECT_EQ(f.year, 2015);
  EXPECT_EQ(f.month, 7);
  EXPECT_EQ(f.day, 23);
  EXPECT_NEAR(f.latitude_deg, 37.130296667, 1e-9);
  EXPECT_NEAR(f.longitude_deg, -121.654483333, 1e-9);
  ASSERT_TRUE(f.utc_time_ns().has_value());
  EXPECT_EQ(*f.utc_time_ns(), 1'437'687'666LL * 1'000'000'000LL);
  // 41 min 7.11 s past the hour in the timestamp vs 21:41:06 in the sentence: consistent.
  EXPECT_EQ(r->timestamp_us / 60'000'000U, f.minute);
}

TEST(Vlp16Position, ChecksumIsValidated) {
  std::string bad(kRmc);
  bad[bad.size() - 3] = '6';  // *06
  const auto r = decode_vlp16_position_packet(encode_vlp16_position_packet(5, 1, bad));
  ASSERT_TRUE(r.has_value());  // the timestamp is still good
  EXPECT_EQ(r->timestamp_us, 5U);
  EXPECT_EQ(r->pps, Vlp16PpsStatus::kSynchronizing);
  EXPECT_EQ(r->nmea_status, NmeaStatus::kBadChecksum);
  std::string flipped(kRmc);
  flipped[10] = '7';  // a data character changed, checksum kept
  EXPECT_EQ(parse_nmea_sentence(flipped).status, NmeaStatus::kBadChecksum);
  EXPECT_EQ(parse_nmea_sentence("$GPRMC,214106,A").status, NmeaStatus::kMissingChecksum);
}

TEST(Vlp16Position, GgaIsTolerated) {
  const std::string gga =
      make_nmea_sentence("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,");
  EXPECT_EQ(gga.substr(gga.size() - 5), "*47\r\n");  // checksum computed independently
  EXPECT_EQ(parse_nmea_sentence(gga).status, NmeaStatus::kOk);
  const auto p = parse_nmea_sentence(
      make_nmea_sentence("GPGGA,123519.25,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"));
  ASSERT_EQ(p.status, NmeaStatus::kOk);
  EXPECT_EQ(p.fix.sentence, NmeaSentence::kGga);
  EXPECT_TRUE(p.fix.valid);
  EXPECT_EQ(p.fix.fix_quality, 1);
  EXPECT_EQ(p.fix.hour, 12);
  EXPECT_EQ(p.fix.microsecond, 250'000U);
  EXPECT_FALSE(p.fix.has_date);
  EXPECT_FALSE(p.fix.utc_time_ns().has_value());
  EXPECT_NEAR(p.fix.latitude_deg, 48.1173, 1e-9);
  EXPECT_NEAR(p.fix.longitude_deg, 11.516666667, 1e-9);
}

TEST(Vlp16Position, NoFixAndOtherSentences) {
  auto p = parse_nmea_sentence(make_nmea_sentence("GPRMC,000012,V,,,,,,,010100,,"));
  ASSERT_EQ(p.status, NmeaStatus::kOk);
  EXPECT_FALSE(p.fix.valid);
  EXPECT_FALSE(p.fix.has_position);
  EXPECT_EQ(*p.fix.utc_time_ns(), (946'684'800LL + 12) * 1'000'000'000LL);  // 2000-01-01
  EXPECT_EQ(parse_nmea_sentence(make_nmea_sentence("GPGSV,1,1,00")).status,
            NmeaStatus::kUnsupported);
  EXPECT_EQ(parse_nmea_sentence(make_nmea_sentence("GPRMC,256106,A,,,,,,,230715,,")).status,
            NmeaStatus::kMalformed);  // hour 25
  EXPECT_EQ(
      parse_nmea_sentence(make_nmea_sentence("GPRMC,214106,A,3707.8178,X,1,W,,,230715,,")).status,
      NmeaStatus::kMalformed);
  EXPECT_EQ(parse_nmea_sentence("GPRMC*00").status, NmeaStatus::kMalformed);
  EXPECT_EQ(parse_nmea_sentence("").status, NmeaStatus::kAbsent);
}

TEST(Vlp16Position, EmptySentenceWrongSizeAndPps) {
  auto r = decode_vlp16_position_packet(encode_vlp16_position_packet(42, 0, ""));
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->nmea_status, NmeaStatus::kAbsent);
  EXPECT_EQ(r->pps, Vlp16PpsStatus::kAbsent);
  r = decode_vlp16_position_packet(encode_vlp16_position_packet(42, 7, ""));
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->pps, Vlp16PpsStatus::kInvalid);
  EXPECT_EQ(r->pps_raw, 7);
  const auto full = encode_vlp16_position_packet(42, 3, kRmc);
  EXPECT_FALSE(decode_vlp16_position_packet(ByteSpan(full).first(511)).has_value());
  const auto late = encode_vlp16_position_packet(3'600'000'000U, 3, kRmc);
  ASSERT_FALSE(decode_vlp16_position_packet(late).has_value());
  EXPECT_EQ(decode_vlp16_position_packet(late).error(), Vlp16Error::kTimestampOutOfRange);
  // A 128-byte field with no terminator is read to its end, never beyond.
  const std::string long_sentence(200, 'A');
  r = decode_vlp16_position_packet(encode_vlp16_position_packet(1, 2, long_sentence));
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->sentence_length, 128);
  EXPECT_EQ(r->nmea_status, NmeaStatus::kMalformed);
}

}  // namespace
}  // namespace lins

// The simulator's bytes decode with the project's own drivers back to the ray-cast hits
// within quantisation: VLP-16 (strongest and dual) and RS-16 data packets, VLP-16 position
// packets, and the MTi's MTData2 frames; and the files of a run read back with the io layer.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "drivers/robosense/rs16_calibration.hpp"
#include "drivers/robosense/rs16_msop.hpp"
#include "drivers/velodyne/nmea.hpp"
#include "drivers/velodyne/vlp16_decoder.hpp"
#include "drivers/velodyne/vlp16_position.hpp"
#include "drivers/xsens/mtdata2_decoder.hpp"
#include "drivers/xsens/xbus_framer.hpp"
#include "lins/io/pcap_source.hpp"
#include "lins/io/xlog.hpp"
#include "lins/trajectory/tum.hpp"
#include "sim_recording_sink.hpp"
#include "tools/lins-sim/file_sink.hpp"
#include "tools/lins-sim/lidar_stream.hpp"
#include "tools/lins-sim/metadata.hpp"
#include "tools/lins-sim/sim_world.hpp"

namespace lins::sim {
namespace {

struct DecodeCase {
  LidarModel model;
  bool dual;
};

class SimLidarDecode : public ::testing::TestWithParam<DecodeCase> {};

// Expected sensor-frame point of a (noise-free) return: exact ray-cast distance quantised to the
// distance LSB, along the beam at the true firing azimuth.
Eigen::Vector3d expected_point(const LidarScanner& sc, std::size_t laser, double az, double range) {
  const double unit = sc.spec().distance_unit_m;
  const double q = std::round(range / unit) * unit;
  return sc.beam_origin(laser, az) + q * sc.beam_direction(laser, az);
}

TEST_P(SimLidarDecode, PacketsDecodeToTheRayCastHits) {
  const DecodeCase c = GetParam();
  const SimWorld w = make_world(SceneKind::kPark, 4, 8.0);
  LidarSensorSpec spec = lidar_sensor_spec(c.model, c.dual);
  spec.range_sigma_m = 0.0;
  spec.dropout_probability = 0.0;
  Eigen::Isometry3d ext = Eigen::Isometry3d::Identity();
  ext.translation() = Eigen::Vector3d(0.3, -0.1, 0.8);
  const TimeNs start = 1'717'229'700LL * kNsPerSec;
  LidarScanner scanner(spec, *w.scene, *w.trajectory, ext, start, 4);
  const FaultPlan plan({}, 4, 0, 0);
  FaultLog log;
  LidarStream stream(scanner, *w.trajectory, start + 4 * kNsPerSec, start + 5 * kNsPerSec, plan,
                     log, 4);
  const Vlp16Decoder vlp(
      {c.model == LidarModel::kRs16 ? LidarModel::kVlp16 : c.model, 0.4F, 130.F});
  Rs16Calibration rs_cal;
  if (c.dual) rs_cal.set_return_mode(ReturnMode::kDual);
  Rs16DecodeOptions rs_opt;
  rs_opt.max_range_m = 200.0;
  Datagram d;
  PacketPoints pts;
  std::size_t packets = 0;
  std::size_t points = 0;
  double worst = 0.0;
  while (stream.next(d)) {
    if (!d.is_data) continue;
    const LidarPacket& truth = stream.last_packet();
    const ByteSpan bytes(d.bytes.data(), d.size);
    if (c.model == LidarModel::kRs16) {
      ASSERT_TRUE(decode_rs16_msop(bytes, rs_cal, rs_opt, pts).has_value());
      EXPECT_EQ(pts.stamp.utc_ns, truth.first_firing);
    } else {
      const auto info = vlp.decode(bytes, pts);
      ASSERT_TRUE(info.has_value());
      EXPECT_FALSE(info->product_mismatch);  // the product byte names the simulated model
      EXPECT_EQ(vlp16_model_from_product_id(info->product_id), c.model);
      EXPECT_EQ(pts.stamp.us_past_hour, micros_past_hour(truth.first_firing));
    }
    // Single: one point per valid strongest return. Dual: the last return, plus the other
    // block's return when its raw distance differs (equal raws are emitted once).
    auto raw = [&](const LaserReturn& r) { return quantize_range(r.range, spec.distance_unit_m); };
    auto valid = [&](const LaserReturn& r) { return raw(r) != 0 && r.range >= 0.4; };
    std::size_t expected_count = 0;
    for (std::size_t s = 0; s < truth.sequence_count; ++s) {
      for (std::size_t l = 0; l < 16; ++l) {
        const FiringSequence& seq = truth.sequences[s];
        if (!c.dual) {
          expected_count += valid(seq.strongest(l)) ? 1 : 0;
          continue;
        }
        const LaserReturn& other =
            c.model == LidarModel::kRs16 ? seq.strongest(l) : seq.second_return(l);
        expected_count +=
            (valid(seq.last[l]) ? 1 : 0) + (valid(other) && raw(other) != raw(seq.last[l]) ? 1 : 0);
      }
    }
    EXPECT_EQ(pts.count, expected_count);
    for (std::size_t i = 0; i < pts.count; ++i) {
      const LidarPoint& p = pts.points[i];
      const auto seq_i = static_cast<std::size_t>(p.time_ns / spec.sequence_ns);
      const auto laser = static_cast<std::size_t>((p.time_ns % spec.sequence_ns) / spec.firing_ns);
      ASSERT_LT(seq_i, truth.sequence_count);
      const FiringSequence& seq = truth.sequences[seq_i];
      const TimeNs tf = truth.first_firing + p.time_ns;
      const double az = scanner.azimuth_deg(tf);
      const bool is_last = (p.return_flags & kReturnLast) != 0 || !c.dual;
      // Single: the strongest return. Dual: a point tagged last is the last return; one tagged
      // strongest only is the other block's return (VLP-16: the second-strongest when the
      // strongest is also the last; RS-16: the strongest).
      const LaserReturn& other =
          c.model == LidarModel::kRs16 ? seq.strongest(laser) : seq.second_return(laser);
      const double range = !c.dual   ? seq.strongest(laser).range
                           : is_last ? seq.last[laser].range
                                     : other.range;
      const Eigen::Vector3d e = expected_point(scanner, laser, az, range);
      const double err = (Eigen::Vector3d(p.x, p.y, p.z) - e).norm();
      worst = std::max(worst, err / (1.0 + range));
      // 0.5 LSB of distance + block azimuth rounding (0.005 deg) and vertical-offset model.
      EXPECT_LT(err, spec.distance_unit_m + range * 2.0e-4 + 1e-4) << "point " << i;
      ++points;
    }
    ++packets;
  }
  EXPECT_GT(packets, 700U);
  EXPECT_GT(points, packets * 150);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(Models, SimLidarDecode,
                         ::testing::Values(DecodeCase{LidarModel::kVlp16, false},
                                           DecodeCase{LidarModel::kVlp16, true},
                                           DecodeCase{LidarModel::kVlp16HiRes, false},
                                           DecodeCase{LidarModel::kVlp16HiRes, true},
                                           DecodeCase{LidarModel::kRs16, false},
                                           DecodeCase{LidarModel::kRs16, true}));

TEST(SimPositionPacket, CarriesAValidGprmcAndLockedPps) {
  const auto bytes = build_position_packet(1'717'229'701LL * kNsPerSec + 500'000, 1'717'229'701,
                                           22.3364, 114.2655, 5.0, 90.0);
  const auto info = decode_vlp16_position_packet(ByteSpan(bytes.data(), bytes.size()));
  ASSERT_TRUE(info.has_value());
  EXPECT_EQ(info->pps, Vlp16PpsStatus::kLocked);
  EXPECT_EQ(info->timestamp_us, micros_past_hour(1'717'229'701LL * kNsPerSec + 500'000));
  EXPECT_EQ(info->nmea_status, NmeaStatus::kOk);
  EXPECT_TRUE(info->nmea.valid);
  EXPECT_EQ(info->nmea.hour, 8);
  EXPECT_EQ(info->nmea.minute, 15);
  EXPECT_EQ(info->nmea.second, 1);
  EXPECT_EQ(info->nmea.year, 2024);
  EXPECT_EQ(info->nmea.month, 6);
  EXPECT_EQ(info->nmea.day, 1);
  EXPECT_NEAR(info->nmea.latitude_deg, 22.3364, 1e-5);
  EXPECT_NEAR(info->nmea.longitude_deg, 114.2655, 1e-5);
}

// A whole run through the files: pcap via PcapSource, imu.mtb via the Xbus framer and the
// MTData2 decoder, imu.xlog via XlogSource, ground truth via the TUM reader.
TEST(SimFiles, RunReadsBackThroughTheDrivers) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("lins_sim_files_" + std::to_string(::getpid()));
  SimOptions o;
  o.scene = SceneKind::kCity;
  o.seconds = 2.0;
  o.seed = 3;
  test::RecordingSink mem;
  const SimSummary ref = test::record(o, mem);
  SimSummary s;
  {
    FileSink sink(dir);
    s = run_simulation(o, sink);
    sink.close();
    write_metadata(dir, o, s);
  }
  io::PcapSource pcap(dir / "lidar.pcap");
  io::SourceRecord rec;
  std::size_t n = 0;
  while (pcap.read(rec, std::chrono::milliseconds(0)) == io::ReadStatus::kOk) {
    ASSERT_LT(n, mem.datagrams.size());
    const auto& m = mem.datagrams[n];
    EXPECT_EQ(rec.receive_time / kNsPerUs, m.receive_time / kNsPerUs);  // microsecond pcap
    EXPECT_EQ(rec.dst_port, m.dst_port);
    EXPECT_EQ(rec.src_ip, 0xC0A801C9U);
    ASSERT_EQ(rec.data.size(), m.bytes.size());
    EXPECT_TRUE(std::equal(rec.data.begin(), rec.data.end(), m.bytes.begin()));
    ++n;
  }
  EXPECT_EQ(n, ref.lidar.data_packets_sent + ref.lidar.aux_packets_sent);
  EXPECT_EQ(ref.lidar.aux_packets_sent, 2U);

  // imu.mtb: every frame decodes to the sample's values (float32 on the wire).
  std::vector<std::uint8_t> mtb;
  {
    std::FILE* f = std::fopen((dir / "imu.mtb").c_str(), "rb");
    ASSERT_NE(f, nullptr);
    std::uint8_t buf[4096];
    std::size_t got = 0;
    while ((got = std::fread(buf, 1, sizeof buf, f)) > 0) mtb.insert(mtb.end(), buf, buf + got);
    std::fclose(f);
  }
  xsens::XbusFramer framer;
  std::size_t k = 0;
  framer.push(ByteSpan(mtb.data(), mtb.size()), [&](const xsens::XbusFrame& fr) {
    const auto msg = xsens::decode_mtdata2(fr.payload);
    ASSERT_TRUE(msg.has_value());
    ASSERT_LT(k, mem.frames.size());
    const auto& truth = mem.frames[k];
    EXPECT_EQ(msg->packet_counter, truth.counter);
    EXPECT_TRUE(msg->utc_valid());
    EXPECT_EQ(msg->utc_time_ns, truth.sample_time);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(msg->acceleration[a], truth.reading.accel[a],
                  2e-6 * std::abs(truth.reading.accel[a]) + 1e-7);
      EXPECT_NEAR(msg->rate_of_turn[a], truth.reading.gyro[a],
                  2e-6 * std::abs(truth.reading.gyro[a]) + 1e-9);
    }
    if (k > 0) {
      EXPECT_EQ(static_cast<std::uint16_t>(msg->packet_counter - mem.frames[k - 1].counter), 1);
    }
    ++k;
  });
  EXPECT_EQ(k, 800U);  // 2 s at 400 Hz
  EXPECT_EQ(framer.stats().bad_checksums, 0U);

  io::XlogSource xlog(dir / "imu.xlog");
  std::size_t x = 0;
  TimeNs prev = 0;
  while (xlog.read(rec, std::chrono::milliseconds(0)) == io::ReadStatus::kOk) {
    ASSERT_LT(x, mem.frames.size());
    EXPECT_EQ(rec.receive_time, mem.frames[x].receive_time);
    EXPECT_GT(rec.receive_time, mem.frames[x].sample_time);
    EXPECT_GT(rec.receive_time, prev);
    prev = rec.receive_time;
    ++x;
  }
  EXPECT_EQ(x, 800U);

  const auto gt = trajectory::read_tum(dir / "groundtruth.tum");
  ASSERT_EQ(gt.size(), 800U);
  EXPECT_EQ(gt.front().time, o.start_time);
  EXPECT_EQ(gt.front().p.norm(), 0.0);
  EXPECT_EQ(gt[1].time - gt[0].time, 2'500'000);
  EXPECT_TRUE(fs::exists(dir / "config.yaml"));
  EXPECT_TRUE(fs::exists(dir / "meta.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lins::sim

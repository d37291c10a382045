// --set overrides: every value type, sections, ordering, and bad overrides named in the error.
#include <gtest/gtest.h>

#include <string>

#include "lins/core/config_loader.hpp"

namespace lins {
namespace {

ConfigError override_error(const std::vector<std::string>& sets) {
  try {
    (void)default_config(sets);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for " << sets.front();
  return ConfigError("", "", 0, 0, "none");
}

void expect_override_error(const std::string& set, const std::string& key,
                           const std::string& reason_part) {
  const ConfigError e = override_error({set});
  const std::string what = e.what();
  EXPECT_EQ(e.source(), "--set '" + set + "'") << what;
  EXPECT_EQ(e.key(), key) << what;
  EXPECT_NE(what.find(set), std::string::npos) << what;
  EXPECT_NE(what.find(reason_part), std::string::npos) << what;
}

TEST(ConfigOverride, EveryValueType) {
  const Config c = default_config({
      "lidar.model=vlp16_hires",                         // enum
      "lidar.port=2369",                                 // uint16
      "lidar.receive_buffer_bytes=8388608",              // uint32
      "lidar.min_range=0.9",                             // double
      "lidar.sensor_address=10.0.0.7",                   // string (checked)
      "lidar.vertical_angles_deg=[-15, -13, 1.5]",       // list of doubles
      "imu.configure_device=false",                      // bool
      "imu.device=/dev/ttyACM3",                         // string
      "extrinsic.lidar_in_imu.translation=[0.1,0,0.7]",  // [x,y,z]
      "extrinsic.lidar_in_imu.quaternion=[1, 0, 0, 0]",  // [x,y,z,w]
      "output.format=mavlink",                           // string enum
      "output.destination=\"[::1]:9000\"",               // host:port (IPv6, quoted)
  });
  EXPECT_EQ(c.lidar.model, LidarModel::kVlp16HiRes);
  EXPECT_EQ(c.lidar.port, 2369);
  EXPECT_EQ(c.lidar.receive_buffer_bytes, 8388608U);
  EXPECT_EQ(c.lidar.min_range, 0.9);
  EXPECT_EQ(c.lidar.sensor_address, "10.0.0.7");
  EXPECT_EQ(c.lidar.vertical_angles_deg, (std::vector<double>{-15, -13, 1.5}));
  EXPECT_FALSE(c.imu.configure_device);
  EXPECT_EQ(c.imu.device, "/dev/ttyACM3");
  EXPECT_EQ(c.extrinsic.translation, (std::array<double, 3>{0.1, 0.0, 0.7}));
  EXPECT_EQ(c.extrinsic.quaternion, (std::array<double, 4>{1.0, 0.0, 0.0, 0.0}));
  EXPECT_EQ(c.output.format, "mavlink");
  EXPECT_EQ(c.output.destination, "[::1]:9000");
}

TEST(ConfigOverride, AppliesOverTheFileAndLaterWins) {
  const Config c = load_config_from_string("lidar:\n  port: 2000\n  min_range: 1\n", "f.yaml",
                                           {"lidar.port=3000", "lidar.port=4000"});
  EXPECT_EQ(c.lidar.port, 4000);
  EXPECT_EQ(c.lidar.min_range, 1.0);
}

TEST(ConfigOverride, SectionMappingValue) {
  const Config c = default_config({"imu.noise={accel_density: 0.003, gyro_bias_walk: 2e-5}"});
  EXPECT_EQ(c.imu.noise.accel_density, 0.003);
  EXPECT_EQ(c.imu.noise.gyro_bias_walk, 2e-5);
  EXPECT_EQ(c.imu.noise.gyro_density, default_config().imu.noise.gyro_density);
}

TEST(ConfigOverride, EmptyStringValue) {
  EXPECT_EQ(default_config({"lidar.sensor_address=\"\""}).lidar.sensor_address, "");
}

TEST(ConfigOverride, BadOverridesNameTheOverride) {
  expect_override_error("lidar.port", "", "expected key=value");
  expect_override_error("=5", "", "expected key=value");
  expect_override_error("lidar.prot=5", "lidar.prot", "unknown key");
  expect_override_error("lidar=5", "lidar", "is a section");
  expect_override_error("lidar.port=abc", "lidar.port", "expected uint16");
  expect_override_error("lidar.port=", "lidar.port", "null");
  expect_override_error("lidar.port=[1, 2", "lidar.port", "not valid YAML");
  expect_override_error("lidar.min_range=-1", "lidar.min_range", "out of range");
  expect_override_error("extrinsic.lidar_in_imu.translation=[0.1,0]",
                        "extrinsic.lidar_in_imu.translation", "sequence of 3");
  expect_override_error("extrinsic.lidar_in_imu.quaternion=[0,0,0,2]",
                        "extrinsic.lidar_in_imu.quaternion", "unit norm");
  expect_override_error("output.destination=host:99999", "output.destination", "invalid port");
  expect_override_error("imu.noise={accel_density: 1, bogus: 2}", "imu.noise.bogus", "unknown key");
  expect_override_error("imu.configure_device=1", "imu.configure_device", "true or false");
}

TEST(ConfigOverride, CrossKeyCheckNamesTheOverride) {
  const ConfigError e = override_error({"lidar.max_range=0.2"});
  EXPECT_EQ(e.key(), "lidar.max_range");
  EXPECT_EQ(e.source(), "--set 'lidar.max_range=0.2'");
}

}  // namespace
}  // namespace lins

namespace lins {
namespace {

// `lidar.model: rs16` alone selects the RS-16's factory ports and address; given keys win, and
// a dumped configuration reads back to the same values.
TEST(ConfigOverride, Rs16ModelSelectsItsFactoryPortsUnlessGiven) {
  const Config rs = default_config({"lidar.model=rs16"});
  EXPECT_EQ(rs.lidar.port, 6699);
  EXPECT_EQ(rs.lidar.aux_port, 7788);
  EXPECT_EQ(rs.lidar.sensor_address, "192.168.1.200");
  const Config given =
      default_config({"lidar.model=rs16", "lidar.port=2400", "lidar.sensor_address=10.0.0.5"});
  EXPECT_EQ(given.lidar.port, 2400);
  EXPECT_EQ(given.lidar.aux_port, 7788);
  EXPECT_EQ(given.lidar.sensor_address, "10.0.0.5");
  const Config file = load_config_from_string("lidar:\n  model: rs16\n  aux_port: 7789\n", "t.yaml");
  EXPECT_EQ(file.lidar.port, 6699);
  EXPECT_EQ(file.lidar.aux_port, 7789);
  EXPECT_EQ(load_config_from_string(dump_config(rs), "dump.yaml"), rs);
  const Config vlp = default_config({});
  EXPECT_EQ(vlp.lidar.port, 2368);
  EXPECT_EQ(vlp.lidar.aux_port, 8308);
  EXPECT_EQ(vlp.lidar.sensor_address, "192.168.1.201");
}

}  // namespace
}  // namespace lins

// Config loading: round trips, the shipped files, and every error kind with file/key/line.
#include "lins/core/config_loader.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>

#include "lins/core/config_schema.hpp"
#include "tests/support/shared_data.hpp"

namespace lins {
namespace {

std::filesystem::path source_file(const std::string& rel) {
  return std::filesystem::path(LINS_SOURCE_DIR) / rel;
}

/// Loads `text` expecting a ConfigError; returns it.
ConfigError load_error(const std::string& text) {
  try {
    (void)load_config_from_string(text, "test.yaml");
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return ConfigError("", "", 0, 0, "none");
}

void expect_error(const std::string& text, const std::string& key, int line,
                  const std::string& reason_part) {
  const ConfigError e = load_error(text);
  const std::string what = e.what();
  EXPECT_EQ(e.source(), "test.yaml") << what;
  EXPECT_EQ(e.key(), key) << what;
  EXPECT_EQ(e.line(), line) << what;
  EXPECT_NE(what.find("test.yaml:" + std::to_string(line) + ":"), std::string::npos) << what;
  if (!key.empty()) {
    EXPECT_NE(what.find("'" + key + "'"), std::string::npos) << what;
  }
  EXPECT_NE(what.find(reason_part), std::string::npos) << what;
}

TEST(ConfigLoader, DefaultsRoundTripThroughDump) {
  const Config d = default_config();
  const std::string yaml = dump_config(d);
  EXPECT_EQ(load_config_from_string(yaml, "dump"), d) << yaml;
}

TEST(ConfigLoader, NonDefaultValuesRoundTripThroughDump) {
  const Config c = default_config(
      {"lidar.model=rs16", "lidar.port=6699", "lidar.min_range=0.25", "lidar.sensor_address=\"\"",
       "lidar.vertical_angles_deg=[-15, 1.5, 13]", "imu.configure_device=false",
       "imu.noise.gyro_density=3.3e-5", "extrinsic.lidar_in_imu.translation=[0.1, -0.02, 0.7]",
       "extrinsic.lidar_in_imu.quaternion=[0, 0, 0.7071067811865476, 0.7071067811865476]",
       "output.destination=example.org:14550", "output.format=mavlink",
       "imu.device=\"/dev/tty: weird\""});
  ASSERT_NE(c, default_config());
  EXPECT_EQ(c.imu.device, "/dev/tty: weird");
  const std::string yaml = dump_config(c);
  EXPECT_EQ(load_config_from_string(yaml, "dump"), c) << yaml;
}

TEST(ConfigLoader, ShippedVlp16FileEqualsTheDefaults) {
  EXPECT_EQ(load_config(source_file("config/vlp16_mti.yaml")), default_config());
}

TEST(ConfigLoader, ShippedRs16FileDiffersOnlyInLidarIdentity) {
  Config expected = default_config();
  expected.lidar.model = LidarModel::kRs16;
  expected.lidar.port = 6699;
  expected.lidar.aux_port = 7788;
  expected.lidar.sensor_address = "192.168.1.200";
  expected.lidar.max_range = 150.0;
  EXPECT_EQ(load_config(source_file("config/rs16_mti.yaml")), expected);
}

TEST(ConfigLoader, ShippedFilesSetEveryKey) {
  // Every key appears in the reference file, so the file documents the whole schema.
  const std::string text = test::read_file(source_file("config/vlp16_mti.yaml"));
  for (const auto& key : config::config_keys()) {
    const std::string leaf(key.name.substr(key.name.rfind('.') + 1));
    EXPECT_NE(text.find("  " + leaf + ":"), std::string::npos) << key.name;
  }
}

TEST(ConfigLoader, SchemaNamesAreUniqueDocumentedAndSectionsContiguous) {
  std::set<std::string> names;
  std::set<std::string> closed_sections;
  std::string section;
  for (const auto& key : config::config_keys()) {
    EXPECT_TRUE(names.insert(std::string(key.name)).second) << key.name;
    EXPECT_FALSE(key.doc.empty()) << key.name;
    const std::string s(key.name.substr(0, key.name.rfind('.')));
    if (s != section) {
      EXPECT_EQ(closed_sections.count(s), 0U) << key.name << " reopens section " << s;
      closed_sections.insert(section);
      section = s;
    }
  }
}

TEST(ConfigLoader, EmptyDocumentAndEmptySectionKeepDefaults) {
  EXPECT_EQ(load_config_from_string("", "empty"), default_config());
  EXPECT_EQ(load_config_from_string("# only a comment\n", "c"), default_config());
  EXPECT_EQ(load_config_from_string("lidar:\nimu:\n", "c"), default_config());
}

TEST(ConfigLoader, PartialFileOverridesOnlyItsKeys) {
  const Config c = load_config_from_string(
      "lidar:\n  cut_azimuth_deg: 180\nimu:\n  noise:\n    accel_density: 0.002\n", "p");
  Config expected = default_config();
  expected.lidar.cut_azimuth_deg = 180.0;
  expected.imu.noise.accel_density = 0.002;
  EXPECT_EQ(c, expected);
}

TEST(ConfigErrors, UnknownKeysNameKeyAndLine) {
  expect_error("lidar:\n  port: 2368\n  prot: 1\n", "lidar.prot", 3, "unknown key");
  expect_error("lidar:\n  port: 2368\npipeline:\n  x: 1\n", "pipeline", 3, "unknown key");
  expect_error("imu:\n  noise:\n    accel_densty: 1\n", "imu.noise.accel_densty", 3, "unknown key");
}

TEST(ConfigErrors, WrongTypesNameKeyAndLine) {
  expect_error("lidar:\n  port: abc\n", "lidar.port", 2, "expected uint16");
  expect_error("lidar:\n  port: \"2368\"\n", "lidar.port", 2, "expected uint16");
  expect_error("lidar:\n\n  min_range: [1, 2]\n", "lidar.min_range", 3, "a sequence");
  expect_error("lidar:\n  min_range:\n", "lidar.min_range", 2, "null");
  expect_error("imu:\n  configure_device: maybe\n", "imu.configure_device", 2, "true or false");
  expect_error("extrinsic:\n  lidar_in_imu:\n    translation: [1, 2]\n",
               "extrinsic.lidar_in_imu.translation", 3, "sequence of 3");
  expect_error("extrinsic:\n  lidar_in_imu:\n    translation: [1, x, 2]\n",
               "extrinsic.lidar_in_imu.translation", 3, "element 1");
  expect_error("lidar:\n  vertical_angles_deg: 5\n", "lidar.vertical_angles_deg", 2, "expected");
  expect_error("lidar: 5\n", "lidar", 1, "is a section");
  expect_error("output:\n  destination: {a: 1}\n", "output.destination", 2, "a mapping");
}

TEST(ConfigErrors, OutOfRangeAndBadEnumsNameKeyAndLine) {
  expect_error("lidar:\n  port: 0\n", "lidar.port", 2, "out of range");
  expect_error("lidar:\n  port: 70000\n", "lidar.port", 2, "expected uint16");
  expect_error("lidar:\n  port: -1\n", "lidar.port", 2, "expected uint16");
  expect_error("lidar:\n  cut_azimuth_deg: 360\n", "lidar.cut_azimuth_deg", 2,
               "out of range [0, 360)");
  expect_error("lidar:\n  min_range: .nan\n", "lidar.min_range", 2, "finite number");
  expect_error("lidar:\n  model: hdl32\n", "lidar.model", 2, "vlp16 | vlp16_hires | rs16");
  expect_error("output:\n  format: json\n", "output.format", 2, "linsd | mavlink");
  expect_error("imu:\n  baud: 115201\n", "imu.baud", 2, "baud");
  expect_error("imu:\n  noise:\n    gyro_density: 0\n", "imu.noise.gyro_density", 3,
               "out of range (0, 1]");
  expect_error("lidar:\n  rs16_distance_resolution: 0.0025\n", "lidar.rs16_distance_resolution", 2,
               "0.005 or 0.01");
  expect_error("lidar:\n  vertical_angles_deg: [1, 2, 95]\n", "lidar.vertical_angles_deg", 2,
               "element 2");
}

TEST(ConfigErrors, SemanticChecksNameKeyAndLine) {
  expect_error("extrinsic:\n  lidar_in_imu:\n    quaternion: [0, 0, 0.5, 0.5]\n",
               "extrinsic.lidar_in_imu.quaternion", 3, "unit norm");
  expect_error("output:\n  destination: localhost\n", "output.destination", 2, "host:port");
  expect_error("output:\n  destination: \"10.0.0.1:0\"\n", "output.destination", 2, "invalid port");
  expect_error("output:\n  destination: \"bad host:80\"\n", "output.destination", 2,
               "invalid host");
  expect_error("lidar:\n  sensor_address: 192.168.1.300\n", "lidar.sensor_address", 2, "IPv4");
  expect_error("lidar:\n  min_range: 5\n  max_range: 2\n", "lidar.max_range", 3,
               "below lidar.max_range");
}

TEST(ConfigErrors, StringsMustBePrintableUtf8) {
  expect_error("imu:\n  device: \"/dev/tty\\x01\"\n", "imu.device", 2, "UTF-8");
  expect_error("imu:\n  device: \"/dev/\xff\"\n", "imu.device", 2, "UTF-8");
  EXPECT_EQ(load_config_from_string("imu:\n  device: /dev/capteur-\xc3\xa9\n", "u").imu.device,
            "/dev/capteur-\xc3\xa9");
}

TEST(ConfigErrors, StructureErrors) {
  expect_error("lidar:\n  port: 1\n  port: 2\n", "lidar.port", 3, "duplicate key");
  expect_error("lidar:\n  port: [1,\n", "", 3, "YAML syntax error");
  expect_error("- a\n- b\n", "", 1, "expected a mapping");
}

TEST(ConfigErrors, QuaternionNearUnitIsNormalised) {
  const Config c = load_config_from_string(
      "extrinsic:\n  lidar_in_imu:\n    quaternion: [0, 0, 0.7071, 0.7071]\n", "q");
  const auto& q = c.extrinsic.quaternion;
  EXPECT_NEAR(q[2] * q[2] + q[3] * q[3], 1.0, 1e-12);
}

TEST(ConfigErrors, MissingFileNamesTheFile) {
  try {
    (void)load_config("/nonexistent/linsd.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/linsd.yaml"), std::string::npos);
  }
}

TEST(ConfigErrors, FileErrorsNameTheRealPath) {
  const auto path = std::filesystem::temp_directory_path() / "core_test_bad.yaml";
  {
    std::ofstream out(path);
    out << "lidar:\n  model: vlp16\n  max_columns: 12\n";
  }
  try {
    (void)load_config(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.source(), path.string());
    EXPECT_EQ(e.key(), "lidar.max_columns");
    EXPECT_EQ(e.line(), 3);
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace lins

namespace lins {
namespace {

// Issue 17: an error quotes at most kQuotedValueBytes of a value (never a huge message), cut on a
// UTF-8 boundary, with the value's size.
TEST(ConfigLoader, LongValuesAreQuotedBounded) {
  const std::string value = std::string(79, 'a') + "\xC3\xA9" + std::string(5000, 'b');
  const ConfigError e = load_error("output:\n  destination: \"" + value + "\"\n");
  const std::string what = e.what();
  EXPECT_LT(what.size(), 400U) << what;
  EXPECT_NE(what.find("'" + std::string(79, 'a') + "\xE2\x80\xA6' (5081 bytes)"), std::string::npos)
      << what;
  EXPECT_EQ(config::quoted_excerpt("short"), "'short'");
}

// Only regular files are read: a directory or a device is an error naming the path.
TEST(ConfigLoader, OnlyRegularFilesAreRead) {
  for (const char* path : {"/", "/dev/zero", "/dev/null"}) {
    try {
      (void)load_config(path);
      ADD_FAILURE() << path << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.source(), path);
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace lins

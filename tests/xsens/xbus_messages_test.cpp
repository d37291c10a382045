// Device messages: Error / Warning / DeviceID / FirmwareRev / ProductCode / OutputConfiguration.
#include "drivers/xsens/xbus_messages.hpp"

#include <gtest/gtest.h>

#include "tests/xsens/test_bytes.hpp"

namespace lins::xsens {
namespace {

using test::hex;

TEST(XsensMessages, AckConvention) {
  EXPECT_TRUE(is_ack_of(mid::kGoToConfig, mid::kGoToConfigAck));
  EXPECT_TRUE(is_ack_of(mid::kSetOutputConfiguration, mid::kOutputConfiguration));
  EXPECT_TRUE(is_ack_of(mid::kReqDid, mid::kDeviceId));
  EXPECT_FALSE(is_ack_of(mid::kGoToConfig, mid::kGoToMeasurementAck));
}

TEST(XsensMessages, ErrorCodesAndText) {
  const auto e = decode_error_message(hex("21"));
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->code, 33);
  EXPECT_EQ(xbus_error_text(33), "invalid parameter");
  EXPECT_EQ(xbus_error_text(4), "invalid or not implemented message");
  EXPECT_EQ(xbus_error_text(41).substr(0, 20), "device generates mor");
  EXPECT_EQ(xbus_error_text(200), "unknown error code");
  EXPECT_FALSE(decode_error_message({}).has_value());
}

TEST(XsensMessages, Warning) {
  const auto w = decode_warning_message(hex("00 00 01 0A 41 42"));
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->code, 266U);
  EXPECT_EQ(w->extra_bytes, 2U);
  EXPECT_EQ(decode_warning_message(hex("00 01")).error(), XbusMessageError::kTooShort);
}

TEST(XsensMessages, DeviceId) {
  const auto d = decode_device_id(hex("03 70 03 F8"));  // MTi-300 of the scottapotamas capture
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->id, 0x037003F8U);
  EXPECT_EQ(decode_device_id(hex("01 02 03 04 05 06 07 08"))->id, 0x0102030405060708ULL);
  EXPECT_FALSE(decode_device_id(hex("01 02 03")).has_value());
  EXPECT_FALSE(decode_device_id(hex("01 02 03 04 05")).has_value());
}

TEST(XsensMessages, FirmwareRevision) {
  // MT Manager: major 1, minor 8, revision 2, buildnr 37, svnrev 70964.
  const auto r = decode_firmware_rev(hex("01 08 02 00 00 00 25 00 01 15 34"));
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->major, 1);
  EXPECT_EQ(r->minor, 8);
  EXPECT_EQ(r->revision, 2);
  EXPECT_TRUE(r->has_build);
  EXPECT_EQ(r->build, 37U);
  EXPECT_EQ(r->svn_revision, 70964U);
  const auto short_form = decode_firmware_rev(hex("01 02 03"));
  ASSERT_TRUE(short_form.has_value());
  EXPECT_FALSE(short_form->has_build);
  EXPECT_FALSE(decode_firmware_rev(hex("01 02")).has_value());
}

TEST(XsensMessages, ProductCode) {
  const std::string code = "MTi-300-2A5G4       ";
  const auto p = decode_product_code(std::vector<std::uint8_t>(code.begin(), code.end()));
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->view(), "MTi-300-2A5G4");
  EXPECT_FALSE(decode_product_code(std::vector<std::uint8_t>(21, 'A')).has_value());
}

TEST(XsensMessages, OutputConfigurationList) {
  const auto c = decode_output_configuration(hex("10 20 FF FF 10 60 FF FF"));
  ASSERT_TRUE(c.has_value());
  ASSERT_EQ(c->count, 2);
  EXPECT_EQ(c->entries[0], (OutputConfigEntry{0x1020, 0xFFFF}));
  EXPECT_EQ(c->entries[1], (OutputConfigEntry{0x1060, 0xFFFF}));
  EXPECT_EQ(decode_output_configuration(hex("10 20 FF")).error(), XbusMessageError::kBadLength);
  EXPECT_EQ(decode_output_configuration(std::vector<std::uint8_t>(132)).error(),
            XbusMessageError::kTooLong);
  EXPECT_EQ(decode_output_configuration({})->count, 0);
}

}  // namespace
}  // namespace lins::xsens

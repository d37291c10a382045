// .xlog round trip, byte layout, truncation and corruption; raw .mtb replay.
#include <gtest/gtest.h>

#include <stdexcept>

#include "lins/io/mtb_source.hpp"
#include "lins/io/xlog.hpp"
#include "test_frames.hpp"
#include "tests/support/shared_data.hpp"

namespace lins::io {
namespace {

using test::Bytes;
using namespace std::chrono_literals;

TEST(Xlog, MatchesTheDocumentedExampleByteForByte) {
  test::TempDir dir("xlog_doc");
  const auto path = dir.file("a.xlog");
  {
    XlogWriter w(path);
    const Bytes payload = {0xFA, 0xFF, 0x30};
    EXPECT_TRUE(w.write(1'700'000'000'000'000'001, payload));
  }
  const std::string file = lins::test::read_file(path);
  const Bytes expected = {0x4C, 0x49, 0x4E, 0x53, 0x58, 0x4C, 0x4F, 0x47, 0x01, 0x00, 0x10,
                          0x00, 0x00, 0x00, 0x00, 0x00, 0x01, 0x00, 0x2A, 0x36, 0xFE, 0x9C,
                          0x97, 0x17, 0x03, 0x00, 0x00, 0x00, 0xFA, 0xFF, 0x30};
  EXPECT_EQ(Bytes(file.begin(), file.end()), expected);
}

TEST(Xlog, RoundTripKeepsBytesAndTimes) {
  test::TempDir dir("xlog_rt");
  const auto path = dir.file("a.xlog");
  std::vector<Bytes> chunks;
  for (std::size_t i = 0; i < 50; ++i)
    chunks.push_back(test::pattern((i * 37) % 300, static_cast<std::uint8_t>(i)));
  {
    XlogWriter w(path);
    for (std::size_t i = 0; i < chunks.size(); ++i) {
      EXPECT_TRUE(w.write(-5 + static_cast<TimeNs>(i) * 2'500'000, chunks[i]));
    }
    EXPECT_EQ(w.records(), 50U);
  }
  EXPECT_TRUE(is_xlog_file(path));
  XlogSource src(path);
  SourceRecord rec;
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    ASSERT_EQ(src.read(rec, 0ms), ReadStatus::kOk) << i;
    EXPECT_EQ(rec.kind, SourceRecord::Kind::kSerialBytes);
    EXPECT_EQ(rec.receive_time, -5 + static_cast<TimeNs>(i) * 2'500'000);
    EXPECT_EQ(Bytes(rec.data.begin(), rec.data.end()), chunks[i]) << i;
  }
  EXPECT_EQ(src.read(rec, 0ms), ReadStatus::kEndOfStream);
  EXPECT_EQ(src.stats().records, 50U);
  EXPECT_EQ(src.stats().truncated, 0U);
  EXPECT_FALSE(src.truncated_tail_offset().has_value());
}

TEST(Xlog, CutOffLastRecordWarnsWithOffset) {
  for (const std::size_t cut : {std::size_t{1}, std::size_t{100}, std::size_t{108}}) {
    test::TempDir dir("xlog_cut" + std::to_string(cut));
    const auto path = dir.file("cut.xlog");
    {
      XlogWriter w(path);
      for (int i = 0; i < 3; ++i)
        w.write(1000 + i, test::pattern(100, static_cast<std::uint8_t>(i)));
    }
    std::filesystem::resize_file(path, 16 + 3 * 112 - cut);
    test::LogCapture log;
    XlogSource src(path);
    SourceRecord rec;
    ASSERT_EQ(src.read(rec, 0ms), ReadStatus::kOk);
    EXPECT_EQ(Bytes(rec.data.begin(), rec.data.end()), test::pattern(100, 0));
    ASSERT_EQ(src.read(rec, 0ms), ReadStatus::kOk);
    EXPECT_EQ(Bytes(rec.data.begin(), rec.data.end()), test::pattern(100, 1));
    EXPECT_EQ(src.read(rec, 0ms), ReadStatus::kEndOfStream);
    EXPECT_EQ(src.read(rec, 0ms), ReadStatus::kEndOfStream);
    EXPECT_EQ(src.truncated_tail_offset(), std::optional<std::uint64_t>(16 + 2 * 112));
    EXPECT_EQ(src.stats().truncated, 1U);
    EXPECT_EQ(src.stats().records, 2U);
    EXPECT_NE(log.text().find(path.string()), std::string::npos);
    EXPECT_NE(log.text().find("offset 240"), std::string::npos) << log.text();
  }
}

TEST(Xlog, ImpossibleLengthIsAnErrorAfterTheGoodRecords) {
  test::TempDir dir("xlog_bad");
  const auto path = dir.file("bad.xlog");
  {
    XlogWriter w(path);
    w.write(1, test::pattern(10, 1));
  }
  {
    std::FILE* f = std::fopen(path.c_str(), "ab");
    const std::uint8_t bogus[12] = {0, 0, 0, 0, 0, 0, 0, 0, 0xFF, 0xFF, 0xFF, 0x7F};
    std::fwrite(bogus, 1, sizeof bogus, f);
    std::fclose(f);
  }
  XlogSource src(path);
  SourceRecord rec;
  EXPECT_EQ(src.read(rec, 0ms), ReadStatus::kOk);
  EXPECT_EQ(src.read(rec, 0ms), ReadStatus::kError);
  EXPECT_EQ(src.read(rec, 0ms), ReadStatus::kEndOfStream);
  EXPECT_EQ(src.stats().errors, 1U);
}

TEST(Xlog, RejectsOtherFilesNamingThem) {
  test::TempDir dir("xlog_rej");
  const auto raw = dir.file("raw.mtb");
  test::write_bytes(raw, std::string("\xFA\xFF\x36\x00\xCB", 5));
  EXPECT_FALSE(is_xlog_file(raw));
  try {
    XlogSource src(raw);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(raw.string()), std::string::npos);
  }
  const auto v2 = dir.file("v2.xlog");
  test::write_bytes(v2, std::string("LINSXLOG\x02\x00\x10\x00\x00\x00\x00\x00", 16));
  EXPECT_THROW(XlogSource{v2}, std::runtime_error);
}

TEST(MtbSource, ReplaysRawBytesInChunksWithoutTimes) {
  test::TempDir dir("mtb");
  const auto path = dir.file("raw.mtb");
  const Bytes all = test::pattern(10'000, 3);
  test::write_bytes(path, std::string(all.begin(), all.end()));
  MtbSource src(path, 4096);
  Bytes got;
  SourceRecord rec;
  std::vector<std::size_t> sizes;
  while (src.read(rec, 0ms) == ReadStatus::kOk) {
    EXPECT_EQ(rec.receive_time, 0);
    EXPECT_EQ(rec.kind, SourceRecord::Kind::kSerialBytes);
    sizes.push_back(rec.data.size());
    got.insert(got.end(), rec.data.begin(), rec.data.end());
  }
  EXPECT_EQ(got, all);
  EXPECT_EQ(sizes, (std::vector<std::size_t>{4096, 4096, 1808}));
  EXPECT_EQ(src.stats().bytes, 10'000U);
}

TEST(MtbSource, OpenSerialLogDetectsByMagic) {
  test::TempDir dir("detect");
  const auto x = dir.file("log.bin");  // the extension does not matter
  {
    XlogWriter w(x);
    w.write(42, test::pattern(5, 1));
  }
  const auto m = dir.file("log.xlog");
  test::write_bytes(m, std::string("\xFA\xFF\x36\x00\xCB", 5));
  SourceRecord rec;
  auto xs = open_serial_log(x);
  ASSERT_EQ(xs->read(rec, 0ms), ReadStatus::kOk);
  EXPECT_EQ(rec.receive_time, 42);
  auto ms = open_serial_log(m);
  ASSERT_EQ(ms->read(rec, 0ms), ReadStatus::kOk);
  EXPECT_EQ(rec.receive_time, 0);
  EXPECT_EQ(rec.data.size(), 5U);
  try {
    (void)open_serial_log(dir.file("missing.mtb"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.mtb"), std::string::npos);
  }
  EXPECT_THROW(MtbSource{dir.file("missing2.mtb")}, std::runtime_error);
}

TEST(MtbSource, RealRawCaptureIsReplayedWhole) {
  LINS_REQUIRE_SHARED_FILE(path, "xsens/aarondewindt_mti_400hz_raw.bin");
  MtbSource src(path);
  SourceRecord rec;
  std::uint64_t preambles = 0;
  while (src.read(rec, 0ms) == ReadStatus::kOk) {
    for (std::size_t i = 0; i + 1 < rec.data.size(); ++i) {
      preambles += (rec.data[i] == 0xFA && rec.data[i + 1] == 0xFF) ? 1 : 0;
    }
  }
  EXPECT_EQ(src.stats().bytes, std::filesystem::file_size(path));
  EXPECT_GE(preambles, 4023U);  // at least one FA FF per MTData2 message (README: 4023)
}

}  // namespace
}  // namespace lins::io

#include <sys/stat.h>

#include <thread>

namespace lins::io {
namespace {

/// Writes `bytes` into the FIFO `path` from a thread (the reader opens it once).
std::thread feed_fifo(const std::filesystem::path& path, Bytes bytes) {
  return std::thread([path, bytes = std::move(bytes)] {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) return;
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
  });
}

// Issue 17: open_serial_log opens the input once and never seeks, so a FIFO replays like the
// file: an .xlog (its magic read once, header skipped by reading) and a raw .mtb (the probed
// bytes delivered first).
TEST(SerialLog, OpensAFifoOnceForXlogAndMtb) {
  test::TempDir dir("serial_log_fifo");
  const auto xlog = dir.file("a.xlog");
  {
    XlogWriter w(xlog);
    for (int i = 0; i < 20; ++i) EXPECT_TRUE(w.write(1000 + i, test::pattern(100, 7)));
  }
  const std::string xbytes = lins::test::read_file(xlog);
  const Bytes raw = test::pattern(10'000, 3);
  struct Input {
    Bytes bytes;
    bool xlog;
  };
  for (const Input& in : {Input{Bytes(xbytes.begin(), xbytes.end()), true}, Input{raw, false}}) {
    const auto fifo = dir.file("input.fifo");
    std::filesystem::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::thread writer = feed_fifo(fifo, in.bytes);
    auto src = open_serial_log(fifo);
    Bytes got;
    SourceRecord rec;
    std::size_t records = 0;
    while (src->read(rec, 0ms) == ReadStatus::kOk) {
      got.insert(got.end(), rec.data.begin(), rec.data.end());
      ++records;
    }
    writer.join();
    if (in.xlog) {
      EXPECT_EQ(records, 20U);
      EXPECT_EQ(got.size(), 20U * 100U);
    } else {
      EXPECT_EQ(got, raw);
    }
  }
}

}  // namespace
}  // namespace lins::io

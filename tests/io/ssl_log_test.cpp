// The SSL log container (ssl-protocols.md §4) and the recorder that writes it off the frame: the
// layout byte for byte on a hand-made example, round trips plain and gzip, a log cut at every
// byte, files that are not logs.

#include "playmaker/io/ssl_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "playmaker/io/log_recorder.h"

namespace playmaker::io {
namespace {

class SslLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("playmaker-ssl-log-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

std::string bytes_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<LogRecord> read_all(const std::filesystem::path& p, bool* truncated = nullptr) {
  LogReader reader(p);
  std::vector<LogRecord> out;
  while (auto r = reader.next()) out.push_back(std::move(*r));
  if (truncated != nullptr) *truncated = reader.truncated();
  return out;
}

const std::vector<LogRecord> kRecords{
    {.timestamp_ns = 1'500'000'000, .type = 4, .payload = std::string("\x0a\x02\x08\x01", 4)},
    {.timestamp_ns = 1'516'666'667, .type = 3, .payload = "referee"},
    {.timestamp_ns = 1'516'666'667, .type = 1000, .payload = std::string(300, 'f')},
    {.timestamp_ns = -5, .type = 0, .payload = ""},
};

TEST_F(SslLogTest, TheHeaderAndARecordAreTheDocumentedBytes) {
  // "SSL_LOG_FILE", int32 BE 1; then int64 BE time (ns), int32 BE type, int32 BE size, payload.
  EXPECT_EQ(encode_log_header(), std::string("SSL_LOG_FILE\x00\x00\x00\x01", 16));
  std::string r;
  append_record(r, {.timestamp_ns = 0x0102030405060708, .type = 4, .payload = "ab"});
  EXPECT_EQ(r, std::string("\x01\x02\x03\x04\x05\x06\x07\x08"
                           "\x00\x00\x00\x04"
                           "\x00\x00\x00\x02"
                           "ab",
                           18));
  const auto path = dir_ / "one.log";
  {
    LogWriter w(path);
    w.write({.timestamp_ns = 0x0102030405060708, .type = 4, .payload = "ab"});
  }
  EXPECT_EQ(bytes_of(path), encode_log_header() + r);
}

TEST_F(SslLogTest, RecordsReadBackPlainAndGzipped) {
  for (const char* name : {"game.log", "game.log.gz"}) {
    const auto path = dir_ / name;
    {
      LogWriter w(path);
      for (const LogRecord& r : kRecords) w.write(r);
      EXPECT_EQ(w.records(), kRecords.size());
    }
    bool truncated = true;
    EXPECT_EQ(read_all(path, &truncated), kRecords) << name;
    EXPECT_FALSE(truncated);
  }
  // The .gz is gzip (RFC 1952: 1f 8b) and smaller than the plain log of the same records.
  const std::string gz = bytes_of(dir_ / "game.log.gz");
  ASSERT_GE(gz.size(), 2u);
  EXPECT_EQ(static_cast<unsigned char>(gz[0]), 0x1f);
  EXPECT_EQ(static_cast<unsigned char>(gz[1]), 0x8b);
  EXPECT_LT(gz.size(), bytes_of(dir_ / "game.log").size());
}

TEST_F(SslLogTest, ALogCutAtAnyByteReadsUpToItsLastWholeRecord) {
  const auto whole = dir_ / "whole.log";
  {
    LogWriter w(whole);
    for (const LogRecord& r : kRecords) w.write(r);
  }
  const std::string bytes = bytes_of(whole);
  std::vector<std::size_t> record_ends;  // where each record ends in the file
  std::size_t end = kLogHeaderBytes;
  for (const LogRecord& r : kRecords)
    record_ends.push_back(end += kRecordHeaderBytes + r.payload.size());
  for (std::size_t cut = kLogHeaderBytes; cut <= bytes.size(); ++cut) {
    const auto path = dir_ / "cut.log";
    std::ofstream(path, std::ios::binary) << bytes.substr(0, cut);
    std::size_t whole_records = 0;
    while (whole_records < record_ends.size() && record_ends[whole_records] <= cut) ++whole_records;
    bool truncated = false;
    const auto got = read_all(path, &truncated);
    ASSERT_EQ(got.size(), whole_records) << "cut at byte " << cut;
    const bool at_a_boundary =
        cut == kLogHeaderBytes ||
        std::find(record_ends.begin(), record_ends.end(), cut) != record_ends.end();
    EXPECT_EQ(truncated, !at_a_boundary) << "cut at byte " << cut;
  }
  // Cut inside the header: not a log to read, said so.
  for (std::size_t cut = 0; cut < kLogHeaderBytes; ++cut) {
    const auto path = dir_ / "cut.log";
    std::ofstream(path, std::ios::binary) << bytes.substr(0, cut);
    EXPECT_THROW(LogReader{path}, LogFormatError) << "cut at byte " << cut;
  }
}

TEST_F(SslLogTest, AGzippedLogCutAnywhereReadsAPrefixOfItsRecords) {
  const auto whole = dir_ / "whole.log.gz";
  {
    LogWriter w(whole);
    for (int i = 0; i < 40; ++i)
      w.write({.timestamp_ns = i,
               .type = 4,
               .payload = std::string(static_cast<std::size_t>(200 + i),
                                      static_cast<char>('a' + i % 26))});
  }
  const std::vector<LogRecord> all = read_all(whole);
  ASSERT_EQ(all.size(), 40u);
  const std::string bytes = bytes_of(whole);
  for (std::size_t cut = 30; cut < bytes.size(); cut += 7) {
    const auto path = dir_ / "cut.log.gz";
    std::ofstream(path, std::ios::binary) << bytes.substr(0, cut);
    std::vector<LogRecord> got;
    try {
      got = read_all(path);
    } catch (const LogFormatError&) {
      continue;  // cut before the header's bytes came out of the stream
    }
    ASSERT_LE(got.size(), all.size());
    for (std::size_t i = 0; i < got.size(); ++i) ASSERT_EQ(got[i], all[i]) << "cut " << cut;
  }
}

TEST_F(SslLogTest, AFileThatIsNotALogIsRefusedWithItsName) {
  const auto text = dir_ / "notes.txt";
  std::ofstream(text) << "these are not the logs you are looking for\n";
  const auto expect_error = [](const std::filesystem::path& p, const std::string& what) {
    try {
      LogReader r(p);
      ADD_FAILURE() << p << ": no error";
    } catch (const LogFormatError& e) {
      EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expect_error(text, "not an SSL log file");
  expect_error(dir_ / "missing.log", "cannot be read");
  const auto v2 = dir_ / "v2.log";
  std::ofstream(v2, std::ios::binary) << std::string("SSL_LOG_FILE\x00\x00\x00\x02", 16);
  expect_error(v2, "version 2");
  const auto huge = dir_ / "huge.log";
  std::ofstream(huge, std::ios::binary)
      << encode_log_header() << std::string("\0\0\0\0\0\0\0\1\0\0\0\2\x7f\xff\xff\xff", 16);
  LogReader r(huge);
  EXPECT_THROW((void)r.next(), LogFormatError);
}

TEST_F(SslLogTest, TheRecorderWritesOffTheCallersThreadAndSyncsOnRequest) {
  const auto path = dir_ / "rec.log.gz";
  {
    LogRecorder rec(path, {.flush_period_s = 0.05});
    for (const LogRecord& r : kRecords) EXPECT_TRUE(rec.record(r));
    rec.sync();
    EXPECT_EQ(rec.written(), kRecords.size());
    // Flushed while still open: a reader (or what a crash leaves) has every record.
    EXPECT_EQ(read_all(path), kRecords);
    EXPECT_TRUE(rec.error().empty());
  }
  EXPECT_EQ(read_all(path), kRecords);
}

TEST_F(SslLogTest, TheRecorderDropsAndCountsWhatDoesNotFitItsQueue) {
  const auto path = dir_ / "small.log";
  LogRecorder rec(path, {.flush_period_s = 10.0, .max_queued_bytes = 100});
  int accepted = 0;
  for (int i = 0; i < 50; ++i)
    accepted += rec.record({.timestamp_ns = i, .type = 1, .payload = std::string(60, 'x')}) ? 1 : 0;
  rec.sync();
  EXPECT_EQ(rec.written() + rec.dropped(), 50u);
  EXPECT_EQ(rec.written(), static_cast<std::uint64_t>(accepted));
}

// A batch of `count` records made on the writer thread, each saying which thread made it.
class CountingBatch final : public DeferredRecords {
 public:
  CountingBatch(std::int64_t first, int count, bool fail = false)
      : first_(first), count_(count), fail_(fail) {}
  void make(std::vector<LogRecord>& out) override {
    if (fail_) throw std::runtime_error("cannot encode");
    ++makes;
    made_on = std::this_thread::get_id();
    for (int i = 0; i < count_; ++i)
      out.push_back({.timestamp_ns = first_ + i, .type = 7, .payload = std::to_string(first_ + i)});
  }
  [[nodiscard]] std::size_t approx_bytes() const override {
    return static_cast<std::size_t>(count_) * 20;
  }
  int makes = 0;
  std::thread::id made_on;

 private:
  std::int64_t first_;
  int count_;
  bool fail_;
};

TEST_F(SslLogTest, DeferredBatchesAreMadeOnTheWriterInQueueOrderAndComeBackForReuse) {
  const auto path = dir_ / "deferred.log";
  LogRecorder rec(path, {.flush_period_s = 10.0});
  EXPECT_EQ(rec.reuse(), nullptr);
  EXPECT_TRUE(rec.record({.timestamp_ns = 0, .type = 7, .payload = "0"}));
  EXPECT_TRUE(rec.record(std::make_unique<CountingBatch>(1, 3)));
  EXPECT_TRUE(rec.record({.timestamp_ns = 4, .type = 7, .payload = "4"}));
  EXPECT_TRUE(rec.record(std::make_unique<CountingBatch>(5, 2)));
  rec.sync();
  EXPECT_EQ(rec.written(), 7u);
  std::vector<LogRecord> expected;
  for (int i = 0; i < 7; ++i)
    expected.push_back({.timestamp_ns = i, .type = 7, .payload = std::to_string(i)});
  EXPECT_EQ(read_all(path), expected);
  // Both batches are back, made once each, off this thread.
  for (int i = 0; i < 2; ++i) {
    std::unique_ptr<DeferredRecords> spent = rec.reuse();
    ASSERT_NE(spent, nullptr);
    const auto* batch = dynamic_cast<CountingBatch*>(spent.get());
    ASSERT_NE(batch, nullptr);
    EXPECT_EQ(batch->makes, 1);
    EXPECT_NE(batch->made_on, std::this_thread::get_id());
  }
  EXPECT_EQ(rec.reuse(), nullptr);
}

TEST_F(SslLogTest, ABatchThatCannotBeMadeStopsTheRecordingWithItsError) {
  const auto path = dir_ / "failing.log";
  LogRecorder rec(path, {.flush_period_s = 10.0});
  EXPECT_TRUE(rec.record(std::make_unique<CountingBatch>(0, 2)));
  EXPECT_TRUE(rec.record(std::make_unique<CountingBatch>(2, 2, true)));
  rec.sync();
  EXPECT_NE(rec.error().find("cannot encode"), std::string::npos) << rec.error();
  EXPECT_FALSE(rec.record(std::make_unique<CountingBatch>(4, 1)));
  EXPECT_EQ(rec.dropped(), 1u);
  // What was made before the failure is in the file.
  EXPECT_EQ(read_all(path).size(), 2u);
}

TEST_F(SslLogTest, AFileThatCannotBeCreatedSaysWhy) {
  try {
    LogWriter w(dir_ / "no" / "such" / "folder" / "x.log");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("x.log: cannot be written"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace playmaker::io

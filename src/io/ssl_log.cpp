#include "playmaker/io/ssl_log.h"

#include <fmt/format.h>
#include <zlib.h>

#include <array>
#include <cerrno>
#include <cstring>

namespace playmaker::io {
namespace {

gzFile gz(void* f) {
  return static_cast<gzFile>(f);
}

void put_be(std::string& out, std::uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

std::uint64_t get_be(const unsigned char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

bool ends_with_gz(const std::filesystem::path& path) {
  return path.extension() == ".gz";
}

}  // namespace

std::string to_string(std::int32_t type) {
  switch (static_cast<LogMessageType>(type)) {
    case LogMessageType::kBlank:
      return "blank";
    case LogMessageType::kUnknown:
      return "unknown";
    case LogMessageType::kVision2010:
      return "vision-2010";
    case LogMessageType::kRefbox2013:
      return "refbox-2013";
    case LogMessageType::kVision2014:
      return "vision-2014";
    case LogMessageType::kTracker2020:
      return "tracker-2020";
    case LogMessageType::kIndex2021:
      return "index-2021";
    case LogMessageType::kPlaymakerFrame:
      return "playmaker-frame";
  }
  return fmt::format("type-{}", type);
}

std::string encode_log_header() {
  std::string out(kLogMagic);
  put_be(out, static_cast<std::uint32_t>(kLogVersion), 4);
  return out;
}

void append_record(std::string& out, const LogRecord& r) {
  put_be(out, static_cast<std::uint64_t>(r.timestamp_ns), 8);
  put_be(out, static_cast<std::uint32_t>(r.type), 4);
  put_be(out, static_cast<std::uint32_t>(r.payload.size()), 4);
  out += r.payload;
}

LogWriter::LogWriter(const std::filesystem::path& path) : path_(path) {
  // "T": zlib writes a plain file through the same calls.
  errno = 0;
  file_ = gzopen(path.c_str(), ends_with_gz(path) ? "wb9" : "wbT");
  if (file_ == nullptr) {
    throw std::runtime_error(fmt::format("{}: cannot be written: {}", path.string(),
                                         errno != 0 ? std::strerror(errno) : "zlib refused it"));
  }
  const std::string header = encode_log_header();
  if (gzwrite(gz(file_), header.data(), static_cast<unsigned>(header.size())) !=
      static_cast<int>(header.size())) {
    gzclose(gz(file_));
    file_ = nullptr;
    throw std::runtime_error(path.string() + ": cannot write the log header");
  }
}

LogWriter::~LogWriter() {
  if (file_ != nullptr) gzclose(gz(file_));
}

void LogWriter::write(const LogRecord& record) {
  std::string bytes;
  bytes.reserve(kRecordHeaderBytes + record.payload.size());
  append_record(bytes, record);
  if (gzwrite(gz(file_), bytes.data(), static_cast<unsigned>(bytes.size())) !=
      static_cast<int>(bytes.size())) {
    int code = 0;
    const char* why = gzerror(gz(file_), &code);
    throw std::runtime_error(fmt::format("{}: write failed: {}", path_.string(),
                                         code == Z_ERRNO ? std::strerror(errno) : why));
  }
  ++records_;
}

void LogWriter::flush() {
  if (gzflush(gz(file_), Z_SYNC_FLUSH) != Z_OK) {
    int code = 0;
    const char* why = gzerror(gz(file_), &code);
    throw std::runtime_error(fmt::format("{}: flush failed: {}", path_.string(),
                                         code == Z_ERRNO ? std::strerror(errno) : why));
  }
}

LogReader::LogReader(const std::filesystem::path& path) : path_(path) {
  errno = 0;
  file_ = gzopen(path.c_str(), "rb");
  if (file_ == nullptr) {
    throw LogFormatError(fmt::format("{}: cannot be read: {}", path.string(),
                                     errno != 0 ? std::strerror(errno) : "zlib refused it"));
  }
  // Reads of a few hundred bytes a record: a larger buffer than zlib's 8 KB halves the calls.
  (void)gzbuffer(gz(file_), 256 * 1024);
  std::array<unsigned char, kLogHeaderBytes> h{};
  const std::size_t got = read(h.data(), h.size());
  if (got < kLogMagic.size() ||
      std::string_view(reinterpret_cast<const char*>(h.data()), kLogMagic.size()) != kLogMagic) {
    gzclose(gz(file_));
    file_ = nullptr;
    throw LogFormatError(fmt::format(
        "{}: not an SSL log file (it does not start with \"SSL_LOG_FILE\")", path.string()));
  }
  const auto version =
      got == h.size() ? static_cast<std::int32_t>(get_be(h.data() + kLogMagic.size(), 4)) : -1;
  if (version != kLogVersion) {
    gzclose(gz(file_));
    file_ = nullptr;
    throw LogFormatError(version < 0
                             ? fmt::format("{}: the log header is cut short", path.string())
                             : fmt::format("{}: log format version {}; only version {} is read",
                                           path.string(), version, kLogVersion));
  }
}

LogReader::~LogReader() {
  if (file_ != nullptr) gzclose(gz(file_));
}

std::size_t LogReader::read(void* data, std::size_t size) {
  std::size_t done = 0;
  auto* p = static_cast<unsigned char*>(data);
  while (done < size) {
    const int n = gzread(gz(file_), p + done, static_cast<unsigned>(size - done));
    if (n <= 0) break;  // the end, or a gzip stream cut short: what came before is kept
    done += static_cast<std::size_t>(n);
  }
  offset_ += done;
  return done;
}

std::optional<LogRecord> LogReader::next() {
  LogRecord r;
  if (!next(r)) return std::nullopt;
  return r;
}

bool LogReader::next(LogRecord& r) {
  if (truncated_) return false;
  std::array<unsigned char, kRecordHeaderBytes> h{};
  const std::uint64_t at = offset_;
  const std::size_t got = read(h.data(), h.size());
  if (got == 0) return false;
  if (got < h.size()) {
    truncated_ = true;
    return false;
  }
  r.timestamp_ns = static_cast<std::int64_t>(get_be(h.data(), 8));
  r.type = static_cast<std::int32_t>(get_be(h.data() + 8, 4));
  const auto size = static_cast<std::int32_t>(get_be(h.data() + 12, 4));
  if (size < 0 || size > kMaxRecordBytes) {
    throw LogFormatError(
        fmt::format("{}: the record at byte {} says it holds {} bytes", path_.string(), at, size));
  }
  r.payload.resize(static_cast<std::size_t>(size));
  if (read(r.payload.data(), r.payload.size()) < r.payload.size()) {
    truncated_ = true;
    return false;
  }
  return true;
}

}  // namespace playmaker::io

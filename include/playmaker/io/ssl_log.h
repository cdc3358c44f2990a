#pragma once
// The SSL log file, as the SSL's own tools write and read it (ssl-logtools, ssl-go-tools;
// ssl-protocols.md §4): the 12 bytes "SSL_LOG_FILE", an int32 version (1), then records of an
// int64 receive time in nanoseconds, an int32 message type, an int32 payload size and the payload,
// every integer big-endian. A name ending in ".gz" is the whole file gzip-compressed (zlib reads a
// plain file through the same calls, so the reader takes either).
//
// Vision and referee records carry the standard encodings (an SSL_WrapperPacket, a Referee
// message); Playmaker's own frame record has a type of its own, which the SSL's tools skip.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace playmaker::io {

enum class LogMessageType : std::int32_t {
  kBlank = 0,        // ignored
  kUnknown = 1,      // guess by parsing
  kVision2010 = 2,   // SSL_WrapperPacket
  kRefbox2013 = 3,   // Referee (game controller)
  kVision2014 = 4,   // SSL_WrapperPacket with the 2014 geometry
  kTracker2020 = 5,  // TrackerWrapperPacket
  kIndex2021 = 6,    // ssl-go-tools' index, the file's last record
  // Ours, above the SSL's range: one Playmaker frame record (proto/playmaker_frame.proto).
  kPlaymakerFrame = 1000,
};
// "vision-2014", "refbox-2013", "playmaker-frame", ...; "type-N" for any other N.
[[nodiscard]] std::string to_string(std::int32_t type);

inline constexpr std::string_view kLogMagic = "SSL_LOG_FILE";
inline constexpr std::int32_t kLogVersion = 1;
inline constexpr std::size_t kLogHeaderBytes = 16;     // magic + version
inline constexpr std::size_t kRecordHeaderBytes = 16;  // time + type + size
// A payload larger than this is taken as a corrupt size field, not a record to read.
inline constexpr std::int32_t kMaxRecordBytes = 64 * 1024 * 1024;

struct LogRecord {
  std::int64_t timestamp_ns = 0;  // when it was received (or made), on the recorder's clock
  std::int32_t type = 0;          // a LogMessageType, or another team's
  std::string payload;
  bool operator==(const LogRecord&) const = default;
};

// The bytes of the file header and of one record, as the file holds them.
[[nodiscard]] std::string encode_log_header();
void append_record(std::string& out, const LogRecord& record);

// A file that is not an SSL log, or that is broken: the message names the file and says what.
class LogFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes a log on the calling thread (AsyncLogWriter keeps it off the frame). Not copyable.
class LogWriter {
 public:
  // Creates or truncates `path` and writes the header; gzip when the name ends in ".gz". Throws
  // std::runtime_error naming the path and the system's reason.
  explicit LogWriter(const std::filesystem::path& path);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  // Throws std::runtime_error on a write error (a full disk, a removed device).
  void write(const LogRecord& record);
  // Hands everything written to the OS (for gzip: a sync flush, so that a reader of the file,
  // or what is left after a crash, has every record so far).
  void flush();
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::uint64_t records() const { return records_; }

 private:
  std::filesystem::path path_;
  void* file_ = nullptr;  // a zlib gzFile (plain files are written with gzip's "T" mode)
  std::uint64_t records_ = 0;
};

// Reads a log record by record. Not copyable.
class LogReader {
 public:
  // Opens `path` (plain or gzip) and checks the header. Throws LogFormatError naming the file
  // when it cannot be read, is not an SSL log or has another version.
  explicit LogReader(const std::filesystem::path& path);
  ~LogReader();
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  // The next record; nullopt at the end. A record cut short (the writer stopped mid-record, a
  // copy cut at any byte) ends the log as well, with truncated() true: every whole record before
  // it is read. Throws LogFormatError on a size field no writer makes (negative, or more than
  // kMaxRecordBytes).
  [[nodiscard]] std::optional<LogRecord> next();
  // The same into `record`, reusing its storage (a reader of a whole log allocates little).
  // False at the end.
  [[nodiscard]] bool next(LogRecord& record);
  [[nodiscard]] bool truncated() const { return truncated_; }
  // Bytes of the (uncompressed) log read so far.
  [[nodiscard]] std::uint64_t offset() const { return offset_; }

 private:
  [[nodiscard]] std::size_t read(void* data, std::size_t size);

  std::filesystem::path path_;
  void* file_ = nullptr;  // a zlib gzFile
  bool truncated_ = false;
  std::uint64_t offset_ = 0;
};

}  // namespace playmaker::io

#include "playmaker/play/weights.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace playmaker::play {
namespace {

[[nodiscard]] bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

[[nodiscard]] std::string errno_text(int err) {
  return std::strerror(err);
}

// Writes all of `data` to `fd`, retrying short writes and EINTR.
[[nodiscard]] bool write_all(int fd, std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace

std::string format_weights(std::span<const WeightEntry> entries, std::string_view header) {
  std::string out;
  std::size_t start = 0;
  while (start < header.size()) {
    std::size_t end = header.find('\n', start);
    if (end == std::string_view::npos) end = header.size();
    out += "# ";
    out += header.substr(start, end - start);
    out += '\n';
    start = end + 1;
  }
  for (const auto& e : entries) out += fmt::format("{:.17g}\t{}\n", e.weight, e.name);
  return out;
}

WeightsParse parse_weights(std::string_view text, std::string_view file_name) {
  WeightsParse result;
  int line_no = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    ++line_no;
    start = end + 1;

    std::size_t i = 0;
    while (i < line.size() && is_space(line[i])) ++i;
    if (i == line.size() || line[i] == '#') {
      if (end == text.size()) break;
      continue;
    }
    const auto error = [&](std::size_t col, const std::string& msg) {
      result.errors.push_back(fmt::format("{}:{}:{}: error: {}", file_name, line_no, col + 1, msg));
    };
    const std::size_t weight_begin = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    const std::string_view weight_text = line.substr(weight_begin, i - weight_begin);
    double weight = 0.0;
    const auto [ptr, ec] =
        std::from_chars(weight_text.data(), weight_text.data() + weight_text.size(), weight);
    if (ec != std::errc() || ptr != weight_text.data() + weight_text.size()) {
      error(weight_begin, fmt::format("expected a weight, saw '{}'", weight_text));
    } else if (!std::isfinite(weight) || weight <= 0.0) {
      error(weight_begin, fmt::format("a weight must be finite and > 0, saw '{}'", weight_text));
    } else {
      while (i < line.size() && is_space(line[i])) ++i;
      const std::size_t name_begin = i;
      while (i < line.size() && !is_space(line[i])) ++i;
      const std::string_view name = line.substr(name_begin, i - name_begin);
      while (i < line.size() && is_space(line[i])) ++i;
      if (name.empty()) {
        error(name_begin, "expected a play name after the weight");
      } else if (i != line.size()) {
        error(i, fmt::format("unexpected '{}' after the play name", line.substr(i)));
      } else {
        result.entries.push_back({std::string(name), weight});
      }
    }
    if (end == text.size()) break;
  }
  return result;
}

WriteResult write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  WriteResult result;
  std::filesystem::path folder = path.parent_path();
  if (folder.empty()) folder = ".";
  // The temporary file must be in the same folder (rename is atomic only within a file system);
  // the pid keeps two processes writing the same file from sharing a temporary.
  const std::filesystem::path tmp =
      folder / fmt::format(".{}.tmp.{}", path.filename().string(), ::getpid());

  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    result.error = fmt::format("{}: cannot create: {}", tmp.string(), errno_text(errno));
    return result;
  }
  const auto fail = [&](const char* what) {
    result.error = fmt::format("{}: {}: {}", tmp.string(), what, errno_text(errno));
    ::unlink(tmp.c_str());
    return result;
  };
  if (!write_all(fd, contents)) {
    ::close(fd);
    return fail("write failed");
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    return fail("fsync failed");
  }
  if (::close(fd) != 0) return fail("close failed");
  if (::rename(tmp.c_str(), path.c_str()) != 0) return fail("rename failed");
  // Make the rename itself durable.
  const int dir_fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    (void)::fsync(dir_fd);
    ::close(dir_fd);
  }
  result.ok = true;
  return result;
}

WriteResult save_weights(const std::filesystem::path& path, std::span<const WeightEntry> entries,
                         std::string_view header) {
  return write_file_atomically(path, format_weights(entries, header));
}

std::optional<WeightsParse> load_weights(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return parse_weights(text.str(), path.string());
}

}  // namespace playmaker::play

#pragma once
// Typed configuration from YAML. A config struct has default member initialisers (the documented
// defaults) and a `read(config::Node&, T&)` function next to it that takes what the file sets:
//
//   void read(config::Node& n, RobotModel& m) {
//     n.get("radius_m", m.radius_m, 0.05, 0.2);
//     n.get("max_speed_mps", m.max_speed_mps, 0.1, 10.0);
//     n.finish();  // every key the file has and nobody read is an error
//   }
//
// Every error names the file, the line, the column and the key, GNU style:
//   config/robot.yaml:4:16: error: max_speed_mps: expected a number, saw 'fast'

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "playmaker/core/geometry.h"

namespace playmaker::config {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, int column, const std::string& message);

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }      // 1-based; 0 when unknown
  [[nodiscard]] int column() const { return column_; }  // 1-based; 0 when unknown
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string message_;
};

// What is wrong with a value that was read (from a file or a packet): the config key it concerns
// and why, e.g. {"length_m", "45 is out of range [1, 30]"}. The validate() functions beside the
// config structs return it; a reader turns it into a ConfigError located at the key.
struct Problem {
  std::string key;
  std::string message;

  [[nodiscard]] std::string to_string() const { return key + ": " + message; }
  bool operator==(const Problem&) const = default;
};

// One value of a YAML document: a handle on yaml-cpp's node (shared with its document), so that
// yaml-cpp stays out of the headers: only config.cpp sees it. Copyable; copies share the value.
class Value {
 public:
  struct Impl;  // defined in config.cpp
  explicit Value(std::unique_ptr<Impl> impl);
  Value(const Value& other);
  Value(Value&& other) noexcept;
  Value& operator=(const Value& other);
  Value& operator=(Value&& other) noexcept;
  ~Value();

  [[nodiscard]] bool is_sequence() const;
  // Of a sequence: its length, and one element.
  [[nodiscard]] std::size_t size() const;
  [[nodiscard]] Value operator[](std::size_t index) const;
  [[nodiscard]] const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// One YAML mapping being read into a struct, with the file it came from. Not thread-safe.
class Node {
 public:
  // Throws ConfigError when the file cannot be read or is not valid YAML, or is not a mapping.
  [[nodiscard]] static Node load_file(const std::filesystem::path& path);
  [[nodiscard]] static Node load_string(std::string_view text, std::string name = "<string>");

  Node(Value node, std::string file, std::string key_path);

  [[nodiscard]] bool has(std::string_view key) const;

  // Reads `key` into `value` when present; keeps the default when absent.
  // T: bool, int, double, std::string, Vec2 ([x, y]), std::vector of those.
  template <typename T>
  Node& get(std::string_view key, T& value) {
    if (const auto v = take(key)) value = convert<T>(*v, key);
    return *this;
  }
  // As get, with an inclusive range check.
  Node& get(std::string_view key, double& value, double lo, double hi);
  Node& get(std::string_view key, int& value, int lo, int hi);
  // As get, but absent is an error.
  template <typename T>
  Node& require(std::string_view key, T& value) {
    if (!has(key)) throw error_here(fmt_missing(key));
    return get(key, value);
  }
  // A string from a fixed set of names mapped to an enum.
  template <typename E>
  Node& get_enum(std::string_view key, E& value,
                 std::initializer_list<std::pair<std::string_view, E>> names) {
    if (const auto v = take(key)) {
      const std::string text = convert<std::string>(*v, key);
      for (const auto& [name, e] : names) {
        if (name == text) {
          value = e;
          return *this;
        }
      }
      std::string expected;
      for (const auto& [name, e] : names)
        expected += (expected.empty() ? "" : ", ") + std::string(name);
      throw error_at(*v, key, "expected one of " + expected + ", saw '" + text + "'");
    }
    return *this;
  }

  // A nested mapping under `key`. When the value is a string it is the path of another YAML file,
  // relative to this file's folder, whose top level is the mapping. nullopt when absent.
  [[nodiscard]] std::optional<Node> child(std::string_view key);
  // Every element of a sequence of mappings under `key` (empty when absent).
  [[nodiscard]] std::vector<Node> children(std::string_view key);

  // Throws ConfigError for the first key of this mapping that nothing read (an unknown key).
  void finish() const;

  // An error located at `key` (or at this mapping when the key is absent).
  [[nodiscard]] ConfigError error(std::string_view key, const std::string& message) const;

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] std::filesystem::path folder() const;
  // An error located at the YAML value `at`, which belongs to `key`.
  [[nodiscard]] ConfigError error_at(const Value& at, std::string_view key,
                                     const std::string& message) const;
  // Marks every key as read (for a section another component reads later).
  void mark_all_read();

 private:
  std::optional<Value> take(std::string_view key);
  [[nodiscard]] ConfigError error_here(const std::string& message) const;
  [[nodiscard]] std::string fmt_missing(std::string_view key) const;
  [[nodiscard]] std::string qualified(std::string_view key) const;

  template <typename T>
  T convert(const Value& v, std::string_view key) const;

  Value node_;
  std::string file_;
  std::string key_path_;  // "sim.camera" for messages; empty at the top
  std::vector<std::string> read_keys_;
};

// Conversion of one scalar or sequence; throws ConfigError located at `v`.
[[nodiscard]] double as_double(const Node& owner, const Value& v, std::string_view key);
[[nodiscard]] int as_int(const Node& owner, const Value& v, std::string_view key);
[[nodiscard]] bool as_bool(const Node& owner, const Value& v, std::string_view key);
[[nodiscard]] std::string as_string(const Node& owner, const Value& v, std::string_view key);
[[nodiscard]] Vec2 as_vec2(const Node& owner, const Value& v, std::string_view key);

namespace detail {
template <typename T>
struct IsVector : std::false_type {};
template <typename T, typename A>
struct IsVector<std::vector<T, A>> : std::true_type {};
}  // namespace detail

template <typename T>
T Node::convert(const Value& v, std::string_view key) const {
  if constexpr (std::is_same_v<T, double>) {
    return as_double(*this, v, key);
  } else if constexpr (std::is_same_v<T, bool>) {
    return as_bool(*this, v, key);
  } else if constexpr (std::is_same_v<T, int>) {
    return as_int(*this, v, key);
  } else if constexpr (std::is_same_v<T, std::string>) {
    return as_string(*this, v, key);
  } else if constexpr (std::is_same_v<T, Vec2>) {
    return as_vec2(*this, v, key);
  } else if constexpr (detail::IsVector<T>::value) {
    if (!v.is_sequence()) throw error_at(v, key, "expected a list");
    T out;
    for (std::size_t i = 0; i < v.size(); ++i)
      out.push_back(convert<typename T::value_type>(v[i], key));
    return out;
  } else {
    static_assert(sizeof(T) == 0, "unsupported config type");
  }
}

}  // namespace playmaker::config

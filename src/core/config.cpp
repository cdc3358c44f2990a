#include "playmaker/core/config.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace playmaker::config {

// The one place yaml-cpp's node type is seen (config.h keeps it out of every other header).
struct Value::Impl {
  YAML::Node node;
};

namespace {

Value wrap(YAML::Node node) {
  return Value(std::make_unique<Value::Impl>(Value::Impl{std::move(node)}));
}
const YAML::Node& yaml(const Value& v) {
  return v.impl().node;
}

std::string scalar_text(const YAML::Node& v) {
  if (v.IsScalar()) return v.Scalar();
  if (v.IsSequence()) return "a list";
  if (v.IsMap()) return "a mapping";
  return "nothing";
}

std::string location(const std::string& file, int line, int column) {
  if (line <= 0) return file;
  return fmt::format("{}:{}:{}", file, line, column);
}

}  // namespace

Value::Value(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Value::Value(const Value& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
Value::Value(Value&& other) noexcept = default;
Value& Value::operator=(const Value& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
Value& Value::operator=(Value&& other) noexcept = default;
Value::~Value() = default;

bool Value::is_sequence() const {
  return impl_->node.IsSequence();
}
std::size_t Value::size() const {
  return impl_->node.size();
}
Value Value::operator[](std::size_t index) const {
  return wrap(impl_->node[index]);
}

ConfigError::ConfigError(std::string file, int line, int column, const std::string& message)
    : std::runtime_error(location(file, line, column) + ": error: " + message),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(message) {}

Node Node::load_file(const std::filesystem::path& path) {
  // A folder opens as a stream that reads nothing: it would load as an empty mapping, all defaults
  // (`field: .`, or `field: ""`, the section's own folder).
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ConfigError(path.string(), 0, 0, "is a folder, not a YAML file");
  std::ifstream in(path);
  if (!in) throw ConfigError(path.string(), 0, 0, "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return load_string(text.str(), path.string());
}

Node Node::load_string(std::string_view text, std::string name) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::ParserException& e) {
    throw ConfigError(name, e.mark.line + 1, e.mark.column + 1, e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) {
    throw ConfigError(name, root.Mark().line + 1, root.Mark().column + 1,
                      "expected a mapping of keys at the top of the file");
  }
  return Node(wrap(root), std::move(name), "");
}

Node::Node(Value node, std::string file, std::string key_path)
    : node_(std::move(node)), file_(std::move(file)), key_path_(std::move(key_path)) {}

bool Node::has(std::string_view key) const {
  for (const auto& kv : yaml(node_)) {
    if (kv.first.Scalar() == key) return true;
  }
  return false;
}

std::optional<Value> Node::take(std::string_view key) {
  for (const auto& kv : yaml(node_)) {
    if (kv.first.Scalar() == key) {
      read_keys_.emplace_back(key);
      return wrap(kv.second);
    }
  }
  return std::nullopt;
}

Node& Node::get(std::string_view key, double& value, double lo, double hi) {
  if (const auto v = take(key)) {
    const double d = as_double(*this, *v, key);  // finite, or it throws
    if (!(d >= lo && d <= hi)) {
      throw error_at(*v, key, fmt::format("{} is out of range [{}, {}]", d, lo, hi));
    }
    value = d;
  }
  return *this;
}

Node& Node::get(std::string_view key, int& value, int lo, int hi) {
  if (const auto v = take(key)) {
    const int i = as_int(*this, *v, key);
    if (i < lo || i > hi) {
      throw error_at(*v, key, fmt::format("{} is out of range [{}, {}]", i, lo, hi));
    }
    value = i;
  }
  return *this;
}

std::optional<Node> Node::child(std::string_view key) {
  const auto taken = take(key);
  if (!taken) return std::nullopt;
  const YAML::Node& v = yaml(*taken);
  if (v.IsScalar()) {
    const std::filesystem::path path = folder() / v.Scalar();
    try {
      Node sub = load_file(path);
      sub.key_path_ = qualified(key);
      return sub;
    } catch (const ConfigError& e) {
      if (e.line() == 0) throw error_at(*taken, key, "cannot open '" + path.string() + "'");
      throw;
    }
  }
  if (v.IsNull()) return Node(wrap(YAML::Node(YAML::NodeType::Map)), file_, qualified(key));
  if (!v.IsMap()) throw error_at(*taken, key, "expected a mapping or the path of a YAML file");
  return Node(*taken, file_, qualified(key));
}

std::vector<Node> Node::children(std::string_view key) {
  std::vector<Node> out;
  const auto taken = take(key);
  if (!taken || yaml(*taken).IsNull()) return out;
  if (!taken->is_sequence()) throw error_at(*taken, key, "expected a list of mappings");
  int index = 0;
  for (const auto& e : yaml(*taken)) {
    const std::string path = fmt::format("{}[{}]", qualified(key), index++);
    if (!e.IsMap())
      throw ConfigError(file_, e.Mark().line + 1, e.Mark().column + 1,
                        path + ": expected a mapping");
    out.emplace_back(wrap(e), file_, path);
  }
  return out;
}

void Node::finish() const {
  for (const auto& kv : yaml(node_)) {
    const std::string& key = kv.first.Scalar();
    if (std::find(read_keys_.begin(), read_keys_.end(), key) == read_keys_.end()) {
      const auto mark = kv.first.Mark();
      throw ConfigError(file_, mark.line + 1, mark.column + 1,
                        "unknown key '" + qualified(key) + "'");
    }
  }
}

void Node::mark_all_read() {
  for (const auto& kv : yaml(node_)) read_keys_.push_back(kv.first.Scalar());
}

ConfigError Node::error(std::string_view key, const std::string& message) const {
  for (const auto& kv : yaml(node_)) {
    if (kv.first.Scalar() == key) return error_at(wrap(kv.second), key, message);
  }
  return error_here(qualified(key) + ": " + message);
}

std::filesystem::path Node::folder() const {
  return std::filesystem::path(file_).parent_path();
}

ConfigError Node::error_at(const Value& at, std::string_view key,
                           const std::string& message) const {
  const auto mark = yaml(at).Mark();
  return ConfigError(file_, mark.line + 1, mark.column + 1, qualified(key) + ": " + message);
}

ConfigError Node::error_here(const std::string& message) const {
  const auto mark = yaml(node_).Mark();
  return ConfigError(file_, mark.line + 1, mark.column + 1, message);
}

std::string Node::fmt_missing(std::string_view key) const {
  return "missing required key '" + qualified(key) + "'";
}

std::string Node::qualified(std::string_view key) const {
  return key_path_.empty() ? std::string(key) : key_path_ + "." + std::string(key);
}

namespace {
ConfigError located(const Node& owner, const Value& value, std::string_view key,
                    const std::string& what) {
  return owner.error_at(value, key, "expected " + what + ", saw " + scalar_text(yaml(value)));
}
}  // namespace

double as_double(const Node& owner, const Value& value, std::string_view key) {
  const YAML::Node& v = yaml(value);
  if (!v.IsScalar()) throw located(owner, value, key, "a number");
  double d = 0.0;
  try {
    d = v.as<double>();
  } catch (const YAML::Exception&) {
    throw owner.error_at(value, key, "expected a number, saw '" + v.Scalar() + "'");
  }
  // yaml-cpp reads .nan, .inf and -.inf (1e999 fails above). No setting of ours means
  // any of them, and NaN would pass a range check (each comparison is false).
  if (!std::isfinite(d))
    throw owner.error_at(value, key, "expected a finite number, saw '" + v.Scalar() + "'");
  return d;
}

int as_int(const Node& owner, const Value& value, std::string_view key) {
  const YAML::Node& v = yaml(value);
  if (!v.IsScalar()) throw located(owner, value, key, "an integer");
  try {
    return v.as<int>();
  } catch (const YAML::Exception&) {
    throw owner.error_at(value, key, "expected an integer, saw '" + v.Scalar() + "'");
  }
}

bool as_bool(const Node& owner, const Value& value, std::string_view key) {
  const YAML::Node& v = yaml(value);
  if (!v.IsScalar()) throw located(owner, value, key, "true or false");
  try {
    return v.as<bool>();
  } catch (const YAML::Exception&) {
    throw owner.error_at(value, key, "expected true or false, saw '" + v.Scalar() + "'");
  }
}

std::string as_string(const Node& owner, const Value& value, std::string_view key) {
  const YAML::Node& v = yaml(value);
  if (!v.IsScalar()) throw located(owner, value, key, "a string");
  return v.Scalar();
}

Vec2 as_vec2(const Node& owner, const Value& value, std::string_view key) {
  const YAML::Node& v = yaml(value);
  if (!v.IsSequence() || v.size() != 2) {
    throw owner.error_at(value, key, "expected a pair [x, y]");
  }
  return {as_double(owner, value[0], key), as_double(owner, value[1], key)};
}

}  // namespace playmaker::config

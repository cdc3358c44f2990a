#pragma once
// Reading back what an experiment wrote (`experiment plays`, `league`: a shard's JSON for
// `merge`): parsed, and checked to be the right experiment's, before its fields are read.

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

namespace playmaker::app::experiment {

// The JSON object in `text` whose "experiment" is `kind`; std::invalid_argument "SOURCE: what"
// when it is not JSON, or not what `command` writes.
inline nlohmann::json parse_result_json(std::string_view text, std::string_view source,
                                        std::string_view kind, std::string_view command) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument(fmt::format("{}: not JSON: {}", source, e.what()));
  }
  if (!j.is_object() || j.value("experiment", "") != kind) {
    throw std::invalid_argument(
        fmt::format("{}: not the JSON of `{}` (no \"experiment\": \"{}\")", source, command, kind));
  }
  return j;
}

}  // namespace playmaker::app::experiment

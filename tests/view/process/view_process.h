#pragma once
// What the tests of real playmaker processes with the live view share: the address line the
// process prints.

#include <chrono>
#include <filesystem>
#include <optional>
#include <regex>
#include <string>
#include <thread>

#include "support.h"

namespace playmaker::safety {

// The port of the "view: http://127.0.0.1:PORT/" line in the process's stderr file, once it is
// there; nullopt after `timeout_s`.
inline std::optional<int> wait_for_view_port(const std::filesystem::path& stderr_path,
                                             double timeout_s) {
  const std::regex line(R"(view: http://127\.0\.0\.1:(\d+)/)");
  const double start = now_s();
  while (now_s() - start < timeout_s) {
    std::smatch m;
    const std::string text = read_text(stderr_path);
    if (std::regex_search(text, m, line)) return std::stoi(m[1].str());
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return std::nullopt;
}

// Waits until the process's stderr file holds `text`; false after `timeout_s`.
inline bool wait_for_text(const std::filesystem::path& stderr_path, const std::string& text,
                          double timeout_s) {
  const double start = now_s();
  while (now_s() - start < timeout_s) {
    if (read_text(stderr_path).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

}  // namespace playmaker::safety

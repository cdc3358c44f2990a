#pragma once
// playmaker view LOG [PORT] [--view-address ADDR] [--speed X]
//   serves the live view of a log (ours from `sim --log`, or any team's) at
//   http://127.0.0.1:PORT/ (default 8090): the page plays it, pauses, steps frame by frame,
//   seeks on a timeline with the goals and play changes marked, and changes speed. Runs until
//   SIGINT or SIGTERM (exit 0); exit 1 when the log cannot be read or the port is taken.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "view/view_server.h"

namespace playmaker::app {

void add_view_command(CLI::App& app, int* exit_code);

namespace view {
// A live view's port from the command line: empty gives the default 8090; nullopt when the text
// is not a port 0..65535 (0: any free one).
[[nodiscard]] std::optional<int> parse_view_port(const std::string& text);
// `--view [PORT] --view-address ADDR` of `playmaker <command>`: starts the server into `out` and
// prints its address on stderr, flushed (stdout stays the command's, and a script waits for the
// line). False, having said why, when the port is not one.
[[nodiscard]] bool start_view_server(std::string_view command, const std::string& port_text,
                                     const std::string& address, std::optional<ViewServer>& out);
}  // namespace view

}  // namespace playmaker::app

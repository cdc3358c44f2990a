#pragma once
// SIGINT and SIGTERM for the commands that serve the live view until they are stopped
// (`playmaker sim --view` after the match, `playmaker view`): the first one asks them to stop
// (they close the server and exit 0).

namespace playmaker::app::view {

// Installs the handlers (replacing the default, which would kill the process at once).
void install_stop_handlers();
// A SIGINT or SIGTERM came since install_stop_handlers().
[[nodiscard]] bool stop_requested();

}  // namespace playmaker::app::view

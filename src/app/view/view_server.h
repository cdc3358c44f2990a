#pragma once
// The live view's server (issue 16): an embedded HTTP and WebSocket server (civetweb, on threads
// of its own) that serves the page in web/view/ and pushes the latest ViewSnapshot, as JSON, to
// every connected browser at most `max_rate_hz` times a second.
//
// The frame loop only ever calls publish(): a swap into a mutex-guarded slot, no allocation, no
// I/O, so that the loop's frame time does not depend on the browsers. A serialiser thread turns
// the newest snapshot into JSON once per display frame, and each WebSocket client has a sender
// thread that sends the newest JSON when it is ready for more: a slow client skips frames, a
// client that stops reading only blocks its own sender (until civetweb's write timeout gives up
// on it), and nothing it does reaches the loop.
//
//   ViewServer server({.port = 8090});          // throws std::runtime_error if it cannot listen
//   fmt::print("{}\n", server.url());
//   every frame: fill_snapshot(h, ours, s); server.publish(s);
//
// GET /snapshot.json answers the newest snapshot (tests, scripts); GET /timeline.json what
// set_timeline() gave; GET / the page; the WebSocket is at /ws, and what the page sends on it
// (text messages, e.g. a replay's seek) waits in a queue for take_messages(). Owns the server's
// threads: not copyable, not movable; the destructor stops them.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "view/snapshot.h"

namespace playmaker::app::view {

struct ViewServerSettings {
  // The interface to listen on; loopback unless the user asks (`--view-address`), since the
  // view has no authentication.
  std::string address = "127.0.0.1";
  int port = 8090;                   // 0: any free port (port() says which)
  std::filesystem::path web_root{};  // the page's files; empty: default_web_root()
  double max_rate_hz = 30.0;         // snapshots sent to one client per second, at most
  int max_clients = 16;              // WebSocket clients at once; more are refused
  // How long a write to a client that does not read may block its sender before it gives up on
  // that client.
  int write_timeout_ms = 2000;
};

// A text message from a page, and the client that sent it (for ViewServer::reply).
struct ViewMessage {
  std::uint64_t client = 0;
  std::string text;
};

// The reply a page gets for a message that was refused (web/view/README.md):
// {"reply":"error","message":TEXT,"error":WHY}.
[[nodiscard]] std::string error_reply(std::string_view message, std::string_view error);

// Where the page's files are: <exe dir>/web/view (copied there by the build), else
// <exe dir>/../share/playmaker/web/view (an install), else web/view of the source tree; the first
// with an index.html.
[[nodiscard]] std::filesystem::path default_web_root();

class ViewServer {
 public:
  // Starts listening. Throws std::runtime_error naming the address when it cannot (port taken,
  // bad address) or when the web root is not a folder.
  explicit ViewServer(const ViewServerSettings& settings);
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;
  ViewServer(ViewServer&&) = delete;
  ViewServer& operator=(ViewServer&&) = delete;

  // The frame loop's one call: `snapshot` becomes the newest and gets the previous one back, so
  // that its storage is reused by the next fill. Cheap: a lock held for a swap.
  void publish(ViewSnapshot& snapshot);
  // The match is over: the newest snapshot is published again with match_over set, so that the
  // page shows it as the final state.
  void end_match();

  // The page's messages since the last call, oldest first (at most kMaxMessages are kept, the
  // oldest dropped; longer than kMaxMessageBytes: dropped), each with the client that sent it.
  // Called by the loop.
  [[nodiscard]] std::vector<ViewMessage> take_messages();
  // Sends `json` to the client that sent a message (ViewMessage::client), ahead of its next
  // snapshot: the answer to a command (an error the page shows). Nothing when it has gone. Cheap:
  // a queue under a lock; the client's sender does the writing.
  void reply(std::uint64_t client, std::string json);
  static constexpr std::size_t kMaxMessages = 64;
  static constexpr std::size_t kMaxMessageBytes = 4096;
  // What GET /timeline.json answers (a replay's goals and play changes); "{}" until set.
  void set_timeline(std::string json);

  [[nodiscard]] int port() const;
  [[nodiscard]] std::string url() const;  // http://ADDRESS:PORT/
  [[nodiscard]] std::uint64_t published() const;
  [[nodiscard]] std::size_t clients() const;          // WebSocket clients connected now
  [[nodiscard]] std::uint64_t messages_sent() const;  // WebSocket messages sent, all clients

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace playmaker::app::view

#include "view/view_server.h"

#include <arpa/inet.h>
#include <civetweb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <iterator>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "playmaker/source_tree.h"

namespace playmaker::app::view {

std::string error_reply(std::string_view message, std::string_view error) {
  // The message may be anything the page sent: dumped with replacement of bad UTF-8.
  return nlohmann::json{{"reply", "error"}, {"message", std::string(message)}, {"error", error}}
      .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

namespace {

// Opens and closes a TCP connection to our own listening socket (an address of "any" is reached
// on loopback). Errors are of no interest: the knock is only to wake civetweb's poll().
void knock(const std::string& address, int port) {
  const bool any = address.empty() || address == "0.0.0.0" || address == "::";
  sockaddr_storage storage{};
  socklen_t length = 0;
  auto* v4 = reinterpret_cast<sockaddr_in*>(&storage);
  auto* v6 = reinterpret_cast<sockaddr_in6*>(&storage);
  if (any || ::inet_pton(AF_INET, address.c_str(), &v4->sin_addr) == 1) {
    v4->sin_family = AF_INET;
    v4->sin_port = htons(static_cast<std::uint16_t>(port));
    if (any) v4->sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    length = sizeof(sockaddr_in);
  } else if (::inet_pton(AF_INET6, address.c_str(), &v6->sin6_addr) == 1) {
    v6->sin6_family = AF_INET6;
    v6->sin6_port = htons(static_cast<std::uint16_t>(port));
    length = sizeof(sockaddr_in6);
  } else {
    return;
  }
  const int fd = ::socket(storage.ss_family, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return;
  (void)::connect(fd, reinterpret_cast<const sockaddr*>(&storage), length);
  ::close(fd);
}

}  // namespace

std::filesystem::path default_web_root() {
  // Beside the executable first (the build copies the page there; an install puts it under
  // share/), so that a copied or installed playmaker serves the page it was built with; then the
  // source tree it was built from.
  std::vector<std::filesystem::path> candidates;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path() / "web" / "view");
    candidates.push_back(exe.parent_path().parent_path() / "share" / "playmaker" / "web" / "view");
  }
  for (const std::filesystem::path& p : candidates) {
    if (std::filesystem::is_regular_file(p / "index.html", ec)) return p;
  }
  return std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "web" / "view";
}

struct ViewServer::Impl {
  // One WebSocket client: its sender thread and what it has sent.
  struct Client {
    mg_connection* conn = nullptr;
    std::uint64_t id = 0;
    std::thread sender;
    bool closing = false;             // guarded by json_mutex
    std::deque<std::string> replies;  // guarded by json_mutex; sent before the next snapshot
  };
  // Answers waiting for one client, at most: a page that floods commands and never reads loses
  // the oldest.
  static constexpr std::size_t kMaxReplies = 16;

  ViewServerSettings settings;
  mg_context* ctx = nullptr;
  int port = 0;

  // The newest snapshot, as published by the loop.
  std::mutex slot_mutex;
  ViewSnapshot slot;
  std::uint64_t slot_version = 0;
  std::atomic<std::uint64_t> published{0};

  // The newest snapshot's JSON, made by the serialiser thread, and the senders' wake-up.
  std::mutex json_mutex;
  std::condition_variable json_cv;
  std::shared_ptr<const std::string> json;
  std::uint64_t json_version = 0;
  bool stopping = false;
  std::size_t goodbyes = 0;  // senders that have sent their close frame since `stopping`
  std::thread serialiser;

  // The pages' messages, and the timeline.
  std::mutex inbox_mutex;
  std::deque<ViewMessage> inbox;
  std::string timeline = "{}";

  std::mutex clients_mutex;
  std::map<const mg_connection*, std::unique_ptr<Client>> clients;
  std::uint64_t next_client_id = 1;  // guarded by clients_mutex
  std::atomic<std::uint64_t> messages{0};

  [[nodiscard]] std::chrono::nanoseconds frame_period() const {
    return std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / settings.max_rate_hz));
  }

  // Once per display frame: the newest snapshot, if it is new, into JSON.
  void serialise_loop() {
    ViewSnapshot local;
    std::uint64_t done = 0;
    auto next = std::chrono::steady_clock::now();
    std::unique_lock lock(json_mutex);
    while (!stopping) {
      lock.unlock();
      std::uint64_t version = 0;
      {
        const std::lock_guard slot_lock(slot_mutex);
        version = slot_version;
        if (version != done) local = slot;
      }
      std::shared_ptr<const std::string> text;
      if (version != done) text = std::make_shared<const std::string>(to_json(local));
      lock.lock();
      if (text) {
        json = std::move(text);
        json_version = version;
        done = version;
        json_cv.notify_all();
      }
      next += frame_period();
      json_cv.wait_until(lock, next, [this] { return stopping; });
    }
  }

  // A client's sender: the newest JSON whenever there is one it has not sent, at most once per
  // display frame. A write that fails (the client went, or did not read for write_timeout_ms)
  // ends it; the connection itself is civetweb's to close.
  void send_loop(Client* c) {
    std::uint64_t sent = 0;
    std::unique_lock lock(json_mutex);
    while (true) {
      json_cv.wait(lock, [&] {
        return stopping || c->closing || json_version != sent || !c->replies.empty();
      });
      if (c->closing) return;
      if (stopping) {
        // A close frame: the page answers it at once, which wakes the connection's worker
        // thread for mg_stop (it looks at its stop flag only every 2 s while nothing arrives).
        lock.unlock();
        mg_websocket_write(c->conn, MG_WEBSOCKET_OPCODE_CONNECTION_CLOSE, "", 0);
        lock.lock();
        ++goodbyes;
        json_cv.notify_all();
        return;
      }
      if (!c->replies.empty()) {
        const std::string reply = std::move(c->replies.front());
        c->replies.pop_front();
        lock.unlock();
        const int n =
            mg_websocket_write(c->conn, MG_WEBSOCKET_OPCODE_TEXT, reply.data(), reply.size());
        lock.lock();
        if (n <= 0) return;
        continue;
      }
      const std::shared_ptr<const std::string> text = json;
      sent = json_version;
      lock.unlock();
      const int n =
          mg_websocket_write(c->conn, MG_WEBSOCKET_OPCODE_TEXT, text->data(), text->size());
      lock.lock();
      if (n <= 0) return;
      messages.fetch_add(1, std::memory_order_relaxed);
      json_cv.wait_for(lock, frame_period(),
                       [&] { return stopping || c->closing || !c->replies.empty(); });
    }
  }

  // The newest JSON, made here if the serialiser has not made one yet.
  std::shared_ptr<const std::string> latest_json() {
    {
      const std::lock_guard lock(json_mutex);
      if (json) return json;
    }
    ViewSnapshot local;
    {
      const std::lock_guard lock(slot_mutex);
      local = slot;
    }
    return std::make_shared<const std::string>(to_json(local));
  }

  static Impl& of(const mg_connection* conn) {
    return *static_cast<Impl*>(mg_get_user_data(mg_get_context(conn)));
  }

  static int on_snapshot(mg_connection* conn, void* /*cbdata*/) {
    const std::shared_ptr<const std::string> text = of(conn).latest_json();
    mg_printf(conn,
              "HTTP/1.1 200 OK\r\nContent-Type: application/json\r\nContent-Length: %zu\r\n"
              "Cache-Control: no-store\r\nConnection: close\r\n\r\n",
              text->size());
    mg_write(conn, text->data(), text->size());
    return 200;
  }

  static int on_ws_connect(const mg_connection* conn, void* /*cbdata*/) {
    Impl& self = of(conn);
    const std::lock_guard lock(self.clients_mutex);
    // Non-zero refuses the connection.
    return static_cast<int>(self.clients.size()) >= self.settings.max_clients ? 1 : 0;
  }

  static void on_ws_ready(mg_connection* conn, void* /*cbdata*/) {
    Impl& self = of(conn);
    auto client = std::make_unique<Client>();
    client->conn = conn;
    Client* c = client.get();
    const std::lock_guard lock(self.clients_mutex);
    c->id = self.next_client_id++;
    c->sender = std::thread([&self, c] { self.send_loop(c); });
    self.clients.emplace(conn, std::move(client));
  }

  static int on_timeline(mg_connection* conn, void* /*cbdata*/) {
    Impl& self = of(conn);
    std::string text;
    {
      const std::lock_guard lock(self.inbox_mutex);
      text = self.timeline;
    }
    mg_printf(conn,
              "HTTP/1.1 200 OK\r\nContent-Type: application/json\r\nContent-Length: %zu\r\n"
              "Cache-Control: no-store\r\nConnection: close\r\n\r\n",
              text.size());
    mg_write(conn, text.data(), text.size());
    return 200;
  }

  static int on_ws_data(mg_connection* conn, int bits, char* data, size_t len, void* /*cbdata*/) {
    const int opcode = bits & 0x0f;
    // A close frame ends the connection.
    if (opcode == MG_WEBSOCKET_OPCODE_CONNECTION_CLOSE) return 0;
    if (opcode != MG_WEBSOCKET_OPCODE_TEXT || len > kMaxMessageBytes) return 1;
    Impl& self = of(conn);
    std::uint64_t client = 0;
    {
      const std::lock_guard lock(self.clients_mutex);
      const auto it = self.clients.find(conn);
      if (it != self.clients.end()) client = it->second->id;
    }
    const std::lock_guard lock(self.inbox_mutex);
    if (self.inbox.size() >= kMaxMessages) self.inbox.pop_front();
    self.inbox.push_back({.client = client, .text = std::string(data, len)});
    return 1;
  }

  // civetweb calls this on the connection's own thread before it frees the connection: the
  // sender must be done with it first.
  static void on_ws_close(const mg_connection* conn, void* /*cbdata*/) {
    Impl& self = of(conn);
    std::unique_ptr<Client> client;
    {
      const std::lock_guard lock(self.clients_mutex);
      const auto it = self.clients.find(conn);
      if (it == self.clients.end()) return;
      client = std::move(it->second);
      self.clients.erase(it);
    }
    {
      const std::lock_guard lock(self.json_mutex);
      client->closing = true;
    }
    self.json_cv.notify_all();
    client->sender.join();
  }
};

ViewServer::ViewServer(const ViewServerSettings& settings) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.settings = settings;
  if (!(settings.max_rate_hz > 0.0)) {
    throw std::runtime_error("view: max_rate_hz must be > 0");
  }
  const std::filesystem::path root =
      settings.web_root.empty() ? default_web_root() : settings.web_root;
  if (!std::filesystem::is_directory(root)) {
    throw std::runtime_error("view: the page's folder " + root.string() + " is not there");
  }
  const std::string ports = settings.address + ":" + std::to_string(settings.port);
  const std::string root_text = root.string();
  const std::string timeout = std::to_string(settings.write_timeout_ms);
  // A WebSocket client with a live connection holds one worker thread; the rest serve files.
  const std::string threads = std::to_string(settings.max_clients + 8);
  const char* options[] = {"listening_ports", ports.c_str(), "document_root", root_text.c_str(),
                           "num_threads", threads.c_str(), "request_timeout_ms", timeout.c_str(),
                           "websocket_timeout_ms", "5000",
                           // A quiet page is pinged, not dropped, when websocket_timeout_ms passes.
                           "enable_websocket_ping_pong", "yes", "enable_directory_listing", "no",
                           // The page's files change while a developer works on them.
                           "static_file_max_age", "0", nullptr};
  mg_init_library(0);
  mg_callbacks callbacks{};
  // civetweb's own messages (a malformed request, a refused client) are the client's problem,
  // not the operator's: kept off stderr.
  callbacks.log_message = [](const mg_connection*, const char*) { return 1; };
  m.ctx = mg_start(&callbacks, &m, options);
  if (m.ctx == nullptr) {
    mg_exit_library();
    throw std::runtime_error("view: cannot listen on " + ports +
                             " (is the port taken, or the address not this machine's?)");
  }
  mg_server_port server_ports[4]{};
  if (mg_get_server_ports(m.ctx, 4, server_ports) > 0) m.port = server_ports[0].port;
  mg_set_request_handler(m.ctx, "/snapshot.json$", &Impl::on_snapshot, nullptr);
  mg_set_request_handler(m.ctx, "/timeline.json$", &Impl::on_timeline, nullptr);
  mg_set_websocket_handler(m.ctx, "/ws$", &Impl::on_ws_connect, &Impl::on_ws_ready,
                           &Impl::on_ws_data, &Impl::on_ws_close, nullptr);
  m.serialiser = std::thread([&m] { m.serialise_loop(); });
}

ViewServer::~ViewServer() {
  Impl& m = *impl_;
  std::size_t senders = 0;
  {
    const std::lock_guard lock(m.clients_mutex);
    senders = m.clients.size();
  }
  {
    std::unique_lock lock(m.json_mutex);
    m.stopping = true;
    m.json_cv.notify_all();
    // The senders' close frames go out before mg_stop sets its stop flag, after which civetweb
    // writes nothing. A sender stuck on a page that does not read gives up within this.
    m.json_cv.wait_for(lock, std::chrono::milliseconds(250),
                       [&m, senders] { return m.goodbyes >= senders; });
  }
  // mg_stop closes every connection (each client's close handler joins its sender) and joins
  // civetweb's threads. Its master thread waits in poll() on the listening socket for up to
  // SOCKET_TIMEOUT_QUANTUM (2 s in civetweb 1.15) before it looks at the stop flag again, and
  // that was the 2 s every shutdown took: a connection to our own port wakes it. One that comes
  // before mg_stop has set the flag is taken as a request and the master sleeps again, so the
  // waker knocks every 10 ms until mg_stop returns.
  std::atomic<bool> stopped{false};
  std::thread waker([&m, &stopped] {
    while (!stopped.load()) {
      knock(m.settings.address, m.port);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  mg_stop(m.ctx);
  stopped.store(true);
  waker.join();
  m.serialiser.join();
  mg_exit_library();
}

void ViewServer::publish(ViewSnapshot& snapshot) {
  {
    const std::lock_guard lock(impl_->slot_mutex);
    snapshot.frame = ++impl_->slot_version;
    std::swap(impl_->slot, snapshot);
  }
  impl_->published.fetch_add(1, std::memory_order_relaxed);
}

void ViewServer::end_match() {
  const std::lock_guard lock(impl_->slot_mutex);
  impl_->slot.match_over = true;
  impl_->slot.frame = ++impl_->slot_version;
}

std::vector<ViewMessage> ViewServer::take_messages() {
  const std::lock_guard lock(impl_->inbox_mutex);
  if (impl_->inbox.empty()) return {};
  std::vector<ViewMessage> out(std::make_move_iterator(impl_->inbox.begin()),
                               std::make_move_iterator(impl_->inbox.end()));
  impl_->inbox.clear();
  return out;
}

void ViewServer::reply(std::uint64_t client, std::string json) {
  Impl& m = *impl_;
  {
    const std::lock_guard lock(m.clients_mutex);
    Impl::Client* c = nullptr;
    for (const auto& [conn, cl] : m.clients) {
      if (cl->id == client) c = cl.get();
    }
    if (c == nullptr) return;
    const std::lock_guard json_lock(m.json_mutex);
    if (c->replies.size() >= Impl::kMaxReplies) c->replies.pop_front();
    c->replies.push_back(std::move(json));
  }
  m.json_cv.notify_all();
}

void ViewServer::set_timeline(std::string json) {
  const std::lock_guard lock(impl_->inbox_mutex);
  impl_->timeline = std::move(json);
}

int ViewServer::port() const {
  return impl_->port;
}

std::string ViewServer::url() const {
  return "http://" + impl_->settings.address + ":" + std::to_string(impl_->port) + "/";
}

std::uint64_t ViewServer::published() const {
  return impl_->published.load(std::memory_order_relaxed);
}

std::size_t ViewServer::clients() const {
  const std::lock_guard lock(impl_->clients_mutex);
  return impl_->clients.size();
}

std::uint64_t ViewServer::messages_sent() const {
  return impl_->messages.load(std::memory_order_relaxed);
}

}  // namespace playmaker::app::view

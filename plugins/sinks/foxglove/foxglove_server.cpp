#include "perspecta/sinks/foxglove_server.hpp"

#include <array>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

namespace perspecta::sinks {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using nlohmann::json;

namespace {

constexpr const char* kSubprotocol = "foxglove.websocket.v1";
constexpr std::uint8_t kMessageDataOpcode = 0x01;  // spec: "Message Data" (binary, server -> client)
enum StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };  // spec: "Status" levels

struct Channel {
  std::string topic, encoding, schema_name, schema, schema_encoding;
};

json channel_json(std::uint32_t id, const Channel& c) {
  return {{"id", id}, {"topic", c.topic}, {"encoding", c.encoding}, {"schemaName", c.schema_name},
          {"schema", c.schema}, {"schemaEncoding", c.schema_encoding}};
}

std::shared_ptr<const std::string> text_of(const json& j) {
  return std::make_shared<const std::string>(j.dump(-1, ' ', false, json::error_handler_t::replace));
}

json status(int level, const std::string& message) { return {{"op", "status"}, {"level", level}, {"message", message}}; }

// True when the comma-separated Sec-WebSocket-Protocol list offers `wanted`.
bool offers(beast::string_view list, beast::string_view wanted) {
  while (!list.empty()) {
    const auto comma = list.find(',');
    beast::string_view item = list.substr(0, comma);
    while (!item.empty() && (item.front() == ' ' || item.front() == '\t')) item.remove_prefix(1);
    while (!item.empty() && (item.back() == ' ' || item.back() == '\t')) item.remove_suffix(1);
    if (item == wanted) return true;
    if (comma == beast::string_view::npos) break;
    list.remove_prefix(comma + 1);
  }
  return false;
}

// One frame to send: text (a JSON control message) or binary (a header, then the payload
// shared by every client it goes to).
struct Outgoing {
  std::array<std::uint8_t, 13> header{};
  std::size_t header_size = 0;
  std::shared_ptr<const std::string> payload;
  bool binary = false;
};

// A field of a client message that must be an unsigned 32-bit integer (ids).
std::uint32_t id_field(const json& object, const char* key) {
  const json& v = object.at(key);
  if (!v.is_number_unsigned() || v.get<std::uint64_t>() > 0xffffffffULL) {
    throw std::invalid_argument(std::string("field '") + key + "' is not an unsigned 32-bit integer: " + v.dump());
  }
  return v.get<std::uint32_t>();
}

void put_le(std::uint8_t* p, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

}  // namespace

struct FoxgloveServer::Impl {
  struct Session {
    Session(tcp::socket socket, std::uint32_t id) : ws(std::move(socket)) { stats.id = id; }
    websocket::stream<beast::tcp_stream> ws;
    beast::flat_buffer buffer;
    http::request<http::string_body> request;
    // Guarded by Impl::mutex:
    std::deque<Outgoing> control, data;
    Outgoing current;
    bool open = false, handshaken = false, writing = false, kick_posted = false, closing = false;
    std::map<std::uint32_t, std::uint32_t> channel_of_subscription, subscription_of_channel;
    ClientStats stats;
  };
  using SessionPtr = std::shared_ptr<Session>;

  explicit Impl(Options o) : options(std::move(o)), acceptor(ioc), work(asio::make_work_guard(ioc)), timer(ioc) {}

  // ---- state (members in destruction order: the sessions go before the io_context) ----
  Options options;
  asio::io_context ioc;
  tcp::acceptor acceptor;
  asio::executor_work_guard<asio::io_context::executor_type> work;
  asio::steady_timer timer;
  std::thread thread;
  int port = 0;
  std::string session_id;

  mutable std::mutex mutex;
  mutable std::condition_variable subscribed_cv;
  std::map<std::uint32_t, Channel> channels;
  std::uint32_t next_channel = 1;
  std::vector<SessionPtr> sessions;  // every client since the start
  bool stopping = false;

  std::mutex log_mutex;
  std::vector<std::string> log_lines;

  // Lines wait for take_log(); past kMaxLogLines (a client flooding bad messages between two
  // ticks) they are counted, and the count is one line.
  static constexpr std::size_t kMaxLogLines = 1000;
  std::size_t log_suppressed = 0;
  void log(std::string line) {
    std::lock_guard<std::mutex> lock(log_mutex);
    if (log_lines.size() < kMaxLogLines) {
      log_lines.push_back(std::move(line));
    } else {
      ++log_suppressed;
    }
  }
  static std::string who(const Session& s) { return "client " + std::to_string(s.stats.id) + " (" + s.stats.remote + ")"; }

  // ---- sending (mutex held) ----
  void schedule_kick(const SessionPtr& s) {
    if (!s->open || s->writing || s->kick_posted || s->closing) return;
    s->kick_posted = true;
    asio::post(ioc, [this, s] { kick(s); });
  }
  void send_control(const SessionPtr& s, const json& message) {
    Outgoing o;
    o.payload = text_of(message);
    s->control.push_back(std::move(o));
    schedule_kick(s);
  }

  // A status answer to a client's message. A client that sends faster than it reads gets no
  // more than kMaxQueuedStatus of them queued (the rest are only logged).
  static constexpr std::size_t kMaxQueuedStatus = 64;
  void send_status(const SessionPtr& s, int level, const std::string& message) {
    if (s->control.size() < kMaxQueuedStatus) send_control(s, status(level, message));
  }

  // ---- the I/O thread ----
  void accept() {
    acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
      if (ec) {
        if (ec != asio::error::operation_aborted) log("sink.foxglove: accept failed: " + ec.message());
        if (!acceptor.is_open()) return;
      } else {
        SessionPtr s;
        {
          std::lock_guard<std::mutex> lock(mutex);
          s = std::make_shared<Session>(std::move(socket), static_cast<std::uint32_t>(sessions.size() + 1));
          beast::error_code ignored;
          const auto remote = beast::get_lowest_layer(s->ws).socket().remote_endpoint(ignored);
          s->stats.remote = remote.address().to_string() + ":" + std::to_string(remote.port());
          sessions.push_back(s);
        }
        read_request(s);
      }
      accept();
    });
  }

  void read_request(const SessionPtr& s) {
    beast::get_lowest_layer(s->ws).expires_after(std::chrono::seconds(10));
    http::async_read(s->ws.next_layer(), s->buffer, s->request, [this, s](beast::error_code ec, std::size_t) {
      if (ec) {
        log("sink.foxglove: " + who(*s) + ": no WebSocket handshake (" + ec.message() + ")");
        return close_socket(s);
      }
      if (!websocket::is_upgrade(s->request) || !offers(s->request[http::field::sec_websocket_protocol], kSubprotocol)) {
        return refuse(s);
      }
      beast::get_lowest_layer(s->ws).expires_never();
      s->buffer.consume(s->buffer.size());  // a client sends nothing before the 101 answer
      websocket::stream_base::timeout t;
      t.handshake_timeout = std::chrono::seconds(2);  // also bounds the closing handshake
      t.idle_timeout = websocket::stream_base::none();
      t.keep_alive_pings = false;
      s->ws.set_option(t);
      s->ws.set_option(websocket::stream_base::decorator([](websocket::response_type& res) {
        res.set(http::field::server, "perspecta sink.foxglove");
        res.set(http::field::sec_websocket_protocol, kSubprotocol);
      }));
      s->ws.read_message_max(1 << 20);
      s->ws.async_accept(s->request, [this, s](beast::error_code ec) {
        if (ec) {
          log("sink.foxglove: " + who(*s) + ": WebSocket handshake failed (" + ec.message() + ")");
          return close_socket(s);
        }
        on_open(s);
      });
    });
  }

  // Not a WebSocket upgrade to foxglove.websocket.v1: an HTTP 400 saying what is expected.
  void refuse(const SessionPtr& s) {
    auto res = std::make_shared<http::response<http::string_body>>(http::status::bad_request, s->request.version());
    res->set(http::field::server, "perspecta sink.foxglove");
    res->set(http::field::content_type, "text/plain");
    res->body() = std::string("this is a Foxglove WebSocket server: connect with the subprotocol ") + kSubprotocol + "\n";
    res->prepare_payload();
    res->keep_alive(false);
    log("sink.foxglove: " + who(*s) + ": refused (not a WebSocket upgrade offering " + kSubprotocol + ")");
    http::async_write(s->ws.next_layer(), *res, [this, s, res](beast::error_code, std::size_t) { close_socket(s); });
  }

  void on_open(const SessionPtr& s) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (stopping) {
        close_socket(s);
        return;
      }
      s->open = s->handshaken = true;
      s->stats.connected = true;
      send_control(s, {{"op", "serverInfo"}, {"name", options.name}, {"capabilities", json::array()},
                       {"metadata", json::object()}, {"sessionId", session_id}});
      json list = json::array();
      for (const auto& [id, c] : channels) list.push_back(channel_json(id, c));
      if (!list.empty()) send_control(s, {{"op", "advertise"}, {"channels", list}});
    }
    log("sink.foxglove: " + who(*s) + " connected");
    read(s);
  }

  void read(const SessionPtr& s) {
    s->ws.async_read(s->buffer, [this, s](beast::error_code ec, std::size_t) {
      if (ec) {
        return disconnect(s, ec == websocket::error::closed ? std::string("closed by the client") : ec.message());
      }
      const bool text = s->ws.got_text();
      std::string message = beast::buffers_to_string(s->buffer.data());
      s->buffer.consume(s->buffer.size());
      if (text) {
        handle(s, message);
      } else {
        log("sink.foxglove: " + who(*s) + ": binary message ignored (client publish is not supported)");
        std::lock_guard<std::mutex> lock(mutex);
        send_status(s, kWarning, "binary client messages (client publish) are not supported; ignored");
      }
      read(s);
    });
  }

  // A client's JSON message: subscribe / unsubscribe; anything else is logged and answered
  // with a status message, and the connection is kept.
  void handle(const SessionPtr& s, const std::string& text) {
    std::vector<std::string> problems;
    try {
      const json m = json::parse(text);
      if (!m.is_object() || !m.contains("op") || !m["op"].is_string()) throw std::invalid_argument("no string field 'op'");
      const std::string op = m["op"];
      std::lock_guard<std::mutex> lock(mutex);
      if (op == "subscribe") {
        if (!m.at("subscriptions").is_array()) throw std::invalid_argument("'subscriptions' is not an array");
        for (const json& sub : m["subscriptions"]) {
          const auto id = id_field(sub, "id");
          const auto channel = id_field(sub, "channelId");
          if (!channels.count(channel)) {
            problems.push_back("subscribe: no channel " + std::to_string(channel));
          } else if (s->channel_of_subscription.count(id)) {
            problems.push_back("subscribe: subscription id " + std::to_string(id) + " is already in use");
          } else if (s->subscription_of_channel.count(channel)) {
            problems.push_back("subscribe: channel " + std::to_string(channel) + " is already subscribed");
          } else {
            s->channel_of_subscription[id] = channel;
            s->subscription_of_channel[channel] = id;
          }
        }
        subscribed_cv.notify_all();
      } else if (op == "unsubscribe") {
        if (!m.at("subscriptionIds").is_array()) throw std::invalid_argument("'subscriptionIds' is not an array");
        for (const json& j : m["subscriptionIds"]) {
          if (!j.is_number_unsigned()) throw std::invalid_argument("subscription id " + j.dump() + " is not an unsigned integer");
          const auto id = j.get<std::uint32_t>();
          const auto it = s->channel_of_subscription.find(id);
          if (it == s->channel_of_subscription.end()) {
            problems.push_back("unsubscribe: no subscription " + std::to_string(id));
            continue;
          }
          s->subscription_of_channel.erase(it->second);
          s->channel_of_subscription.erase(it);
        }
      } else {
        problems.push_back("op '" + op + "' is not supported by this server; ignored");
      }
      for (const auto& p : problems) send_status(s, kWarning, p);
    } catch (const std::exception& e) {
      const std::string what = "malformed client message ignored (" + std::string(e.what()) + "): " + text.substr(0, 200);
      problems = {what};
      std::lock_guard<std::mutex> lock(mutex);
      send_status(s, kError, what);
    }
    for (const auto& p : problems) log("sink.foxglove: " + who(*s) + ": " + p);
  }

  void kick(const SessionPtr& s) {
    std::unique_lock<std::mutex> lock(mutex);
    s->kick_posted = false;
    if (!s->open || s->writing || s->closing) return;
    std::deque<Outgoing>& q = !s->control.empty() ? s->control : s->data;
    if (q.empty()) return;
    s->current = std::move(q.front());
    q.pop_front();
    s->writing = true;
    lock.unlock();
    s->ws.binary(s->current.binary);
    const std::array<asio::const_buffer, 2> buffers{asio::buffer(s->current.header.data(), s->current.header_size),
                                                    asio::buffer(*s->current.payload)};
    s->ws.async_write(buffers, [this, s](beast::error_code ec, std::size_t) {
      bool closing = false;
      {
        std::lock_guard<std::mutex> lock(mutex);
        s->writing = false;
        if (!ec && s->current.binary) ++s->stats.sent;
        s->current.payload.reset();
        closing = s->closing;
      }
      if (ec) return disconnect(s, "write failed: " + ec.message());
      if (closing) return close_handshake(s);
      kick(s);
    });
  }

  void close_socket(const SessionPtr& s) {
    beast::error_code ignored;
    beast::get_lowest_layer(s->ws).socket().shutdown(tcp::socket::shutdown_both, ignored);
    beast::get_lowest_layer(s->ws).socket().close(ignored);
  }

  void disconnect(const SessionPtr& s, const std::string& reason) {
    bool last = false;
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (!s->open) return;
      s->open = false;
      s->stats.connected = false;
      s->control.clear();
      s->data.clear();
      s->channel_of_subscription.clear();
      s->subscription_of_channel.clear();
      last = stopping;
      for (const auto& other : sessions) last = last && !other->open;
    }
    log("sink.foxglove: " + who(*s) + " disconnected: " + reason);
    close_socket(s);
    if (last) finish_stop();
  }

  // Stopping and no client left: nothing more to do. Beast's own timers (the closing
  // handshake's) may still be pending on sockets closed under them: stop the loop rather
  // than wait for them; their handlers are destroyed with the io_context.
  void finish_stop() {
    timer.cancel();
    ioc.stop();
  }

  // Stopping: a close frame (bounded by the handshake timeout) once no write is in flight.
  void close_handshake(const SessionPtr& s) {
    s->ws.async_close(websocket::close_code::going_away,
                      [this, s](beast::error_code ec) { disconnect(s, ec ? "closed (" + ec.message() + ")" : "server stopped"); });
  }

  void begin_stop() {
    std::vector<SessionPtr> open, opening;
    {
      std::lock_guard<std::mutex> lock(mutex);
      stopping = true;
      for (const auto& s : sessions) {
        if (s->open) {
          s->closing = true;
          if (!s->writing) open.push_back(s);  // a session mid-write closes when the write ends
        } else {
          opening.push_back(s);
        }
      }
    }
    beast::error_code ignored;
    acceptor.close(ignored);
    for (const auto& s : opening) close_socket(s);
    for (const auto& s : open) close_handshake(s);
    // A client that stopped reading never completes a write or a close: cut it after 2 s.
    timer.expires_after(std::chrono::seconds(2));
    timer.async_wait([this](beast::error_code ec) {
      if (ec) return;
      std::vector<SessionPtr> left;
      {
        std::lock_guard<std::mutex> lock(mutex);
        left = sessions;
      }
      for (const auto& s : left) {
        close_socket(s);
        disconnect(s, "closed by the server (the client did not read)");
      }
    });
    bool none = true;
    {
      std::lock_guard<std::mutex> lock(mutex);
      for (const auto& s : sessions) none = none && !s->open;
    }
    if (none) finish_stop();
  }
};

FoxgloveServer::FoxgloveServer(Options options) : impl_(std::make_shared<Impl>(std::move(options))) {
  Impl& m = *impl_;
  const std::string where = m.options.address + ":" + std::to_string(m.options.port);
  beast::error_code ec;
  const auto address = asio::ip::make_address(m.options.address, ec);
  if (ec) throw std::runtime_error("'" + m.options.address + "' is not an IP address (" + ec.message() + ")");
  if (m.options.port < 0 || m.options.port > 65535) throw std::runtime_error("port " + std::to_string(m.options.port) + " is not in 0..65535");
  const tcp::endpoint endpoint(address, static_cast<unsigned short>(m.options.port));
  m.acceptor.open(endpoint.protocol(), ec);
  if (!ec) m.acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) m.acceptor.bind(endpoint, ec);
  if (!ec) m.acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    throw std::runtime_error("cannot listen on " + where + ": " + ec.message() +
                             (ec == asio::error::address_in_use ? " (port " + std::to_string(m.options.port) +
                                                                      " is taken: choose another port, or 0 for any free one)"
                                                                : std::string()));
  }
  m.port = m.acceptor.local_endpoint().port();
  m.session_id = std::to_string(std::chrono::system_clock::now().time_since_epoch().count());
  m.accept();
  m.thread = std::thread([&m] { m.ioc.run(); });
}

FoxgloveServer::~FoxgloveServer() { stop(); }

int FoxgloveServer::port() const { return impl_->port; }

std::uint32_t FoxgloveServer::add_channel(const std::string& topic, const std::string& encoding,
                                          const std::string& schema_name, const std::string& schema,
                                          const std::string& schema_encoding) {
  Impl& m = *impl_;
  std::lock_guard<std::mutex> lock(m.mutex);
  const std::uint32_t id = m.next_channel++;
  const Channel& c = m.channels[id] = {topic, encoding, schema_name, schema, schema_encoding};
  const json advertise = {{"op", "advertise"}, {"channels", json::array({channel_json(id, c)})}};
  for (const auto& s : m.sessions) {
    if (s->open && !s->closing) m.send_control(s, advertise);
  }
  return id;
}

bool FoxgloveServer::subscribed(std::uint32_t channel) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  for (const auto& s : impl_->sessions) {
    if (s->open && s->subscription_of_channel.count(channel)) return true;
  }
  return false;
}

void FoxgloveServer::publish(std::uint32_t channel, std::uint64_t log_time_ns, std::shared_ptr<const std::string> payload) {
  Impl& m = *impl_;
  std::lock_guard<std::mutex> lock(m.mutex);
  for (const auto& s : m.sessions) {
    if (!s->open || s->closing) continue;
    const auto sub = s->subscription_of_channel.find(channel);
    if (sub == s->subscription_of_channel.end()) continue;
    Outgoing o;
    o.binary = true;
    o.header[0] = kMessageDataOpcode;
    put_le(&o.header[1], sub->second, 4);   // subscription id, uint32 little-endian
    put_le(&o.header[5], log_time_ns, 8);   // log time, uint64 ns little-endian
    o.header_size = 13;
    o.payload = payload;
    s->data.push_back(std::move(o));
    while (s->data.size() > m.options.queue_limit) {  // drop oldest, for this client alone
      s->data.pop_front();
      ++s->stats.dropped;
    }
    m.schedule_kick(s);
  }
}

bool FoxgloveServer::wait_for_subscriptions(const std::vector<std::uint32_t>& channels,
                                            std::chrono::milliseconds timeout) const {
  Impl& m = *impl_;
  std::unique_lock<std::mutex> lock(m.mutex);
  return m.subscribed_cv.wait_for(lock, timeout, [&] {
    for (const auto& s : m.sessions) {
      if (!s->open) continue;
      bool all = true;
      for (const auto c : channels) all = all && s->subscription_of_channel.count(c);
      if (all) return true;
    }
    return false;
  });
}

std::vector<FoxgloveServer::ClientStats> FoxgloveServer::clients() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<ClientStats> out;
  for (const auto& s : impl_->sessions) {
    if (!s->handshaken) continue;
    out.push_back(s->stats);
    out.back().subscriptions = s->channel_of_subscription.size();
  }
  return out;
}

std::vector<std::string> FoxgloveServer::take_log() {
  std::lock_guard<std::mutex> lock(impl_->log_mutex);
  std::vector<std::string> out;
  out.swap(impl_->log_lines);
  if (impl_->log_suppressed) {
    out.push_back("sink.foxglove: " + std::to_string(impl_->log_suppressed) + " more lines not shown");
    impl_->log_suppressed = 0;
  }
  return out;
}

void FoxgloveServer::stop() {
  Impl& m = *impl_;
  if (!m.thread.joinable()) return;
  asio::post(m.ioc, [&m] { m.begin_stop(); });
  m.work.reset();
  m.thread.join();
}

}  // namespace perspecta::sinks

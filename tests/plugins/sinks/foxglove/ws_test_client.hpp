// A blocking Foxglove WebSocket client for the tests of sink.foxglove (Boost.Beast): connects
// with the subprotocol foxglove.websocket.v1, sends JSON, reads text and binary messages.
// Every read gives up after 20 s (SO_RCVTIMEO), so a broken server fails a test, never hangs it.
#pragma once

#include <sys/socket.h>
#include <sys/time.h>

#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

namespace perspecta::testing {

class WsTestClient {
 public:
  struct Data {  // a binary message-data frame: opcode, subscription id, log time, payload
    std::uint8_t opcode = 0;
    std::uint32_t subscription = 0;
    std::uint64_t log_time = 0;
    std::string payload;
  };

  // receive_buffer > 0: SO_RCVBUF set before connecting (a client that never reads fills it soon).
  explicit WsTestClient(int port, bool subprotocol = true, int receive_buffer = 0) : ws_(ioc_) {
    auto& socket = ws_.next_layer();
    socket.open(boost::asio::ip::tcp::v4());
    if (receive_buffer > 0) socket.set_option(boost::asio::socket_base::receive_buffer_size(receive_buffer));
    timeval tv{20, 0};
    ::setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    socket.connect({boost::asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)});
    if (subprotocol) {
      ws_.set_option(boost::beast::websocket::stream_base::decorator([](boost::beast::websocket::request_type& req) {
        req.set(boost::beast::http::field::sec_websocket_protocol, "foxglove.websocket.v1");
      }));
    }
    boost::beast::websocket::response_type res;
    ws_.handshake(res, "127.0.0.1:" + std::to_string(port), "/");
    subprotocol_ = std::string(res[boost::beast::http::field::sec_websocket_protocol]);
  }

  const std::string& subprotocol() const { return subprotocol_; }
  // The close code of the server's close frame (after a read failed with error::closed).
  int close_code() const { return static_cast<int>(ws_.reason().code); }

  std::variant<nlohmann::json, Data> read() {
    boost::beast::flat_buffer buffer;
    ws_.read(buffer);
    std::string bytes = boost::beast::buffers_to_string(buffer.data());
    if (ws_.got_text()) return nlohmann::json::parse(bytes);
    Data d;
    if (bytes.size() < 13) throw std::runtime_error("binary message of " + std::to_string(bytes.size()) + " bytes");
    d.opcode = static_cast<std::uint8_t>(bytes[0]);
    for (int i = 0; i < 4; ++i) d.subscription |= std::uint32_t(std::uint8_t(bytes[1 + i])) << (8 * i);
    for (int i = 0; i < 8; ++i) d.log_time |= std::uint64_t(std::uint8_t(bytes[5 + i])) << (8 * i);
    d.payload = bytes.substr(13);
    return d;
  }
  // The next text message (binary ones are skipped).
  nlohmann::json read_json() {
    for (;;) {
      auto m = read();
      if (auto* j = std::get_if<nlohmann::json>(&m)) return *j;
    }
  }
  // The next message-data frame (text messages are kept in `texts`).
  Data read_data() {
    for (;;) {
      auto m = read();
      if (auto* d = std::get_if<Data>(&m)) return *d;
      texts.push_back(std::get<nlohmann::json>(m));
    }
  }
  // Reads until every topic has been advertised: topic -> channel id of all advertised so far.
  std::map<std::string, std::uint32_t> read_advertised(const std::vector<std::string>& topics) {
    for (;;) {
      bool all = true;
      for (const auto& t : topics) all = all && channels.count(t);
      if (all) return channels;
      const nlohmann::json m = read_json();
      texts.push_back(m);
      if (m.value("op", "") == "advertise") {
        for (const auto& c : m["channels"]) channels[c["topic"].get<std::string>()] = c["id"].get<std::uint32_t>();
      }
    }
  }
  void send(const std::string& text) {
    ws_.text(true);
    ws_.write(boost::asio::buffer(text));
  }
  void send(const nlohmann::json& j) { send(j.dump()); }

  std::map<std::string, std::uint32_t> channels;  // advertised so far
  std::vector<nlohmann::json> texts;              // text messages read on the way

 private:
  boost::asio::io_context ioc_;
  boost::beast::websocket::stream<boost::asio::ip::tcp::socket> ws_;
  std::string subprotocol_;
};

}  // namespace perspecta::testing

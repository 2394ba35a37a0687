#include "monitor/live_server.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <deque>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

#include <unistd.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include "record/json_text.hpp"

namespace uavsim::monitor {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

constexpr const char* kSubprotocol = "foxglove.websocket.v1";
constexpr int kClientSendBufferBytes = 128 * 1024;

std::string Esc(const std::string& s) { return record::JsonQuoted(s); }

void PutLe(unsigned char* p, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) p[i] = static_cast<unsigned char>((v >> (8 * i)) & 0xFF);
}

// Only page files: a plain name with a page extension, never a dot file.
std::optional<std::string> ContentType(const std::string& name) {
  if (name.empty() || name[0] == '.' ||
      name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_.-") != std::string::npos) {
    return std::nullopt;
  }
  const auto ends = [&](const char* ext) {
    const std::string e(ext);
    return name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  return std::nullopt;
}

struct Channel {
  std::uint32_t id = 0;
  record::SceneChannel spec;
  std::shared_ptr<const std::string> last;  // its newest message, for late subscribers
  std::uint64_t last_ns = 0;
};

}  // namespace

class WsSession;

struct LiveServer::Impl {
  // Declared first, destroyed last: handlers and sessions refer to it.
  net::io_context ioc{1};
  LiveServerOptions opt;
  tcp::acceptor acceptor{ioc};
  net::steady_timer timer{ioc};
  std::thread thread;
  std::uint16_t port = 0;

  // The inbox, filled by the monitor's thread.
  mutable std::mutex mu;
  struct NewRun {
    core::Scenario scenario;
    std::string label;
  };
  std::optional<NewRun> new_run;
  std::optional<record::SceneStep> pending;  // newest step; events of skipped steps merged in

  std::atomic<std::uint64_t> steps_in{0}, steps_published{0}, frames_dropped{0}, clients{0};

  // Server-thread state.
  std::unique_ptr<record::FoxgloveScene> scene;
  std::vector<Channel> channels;  // of the current run
  std::map<std::string, std::uint32_t> topic_ids;
  std::uint32_t next_channel_id = 1;
  std::vector<std::weak_ptr<WsSession>> sessions;

  explicit Impl(LiveServerOptions o) : opt(std::move(o)) {}
  void Accept();
  void Tick();
  void ApplyRun(NewRun run);
  void Publish(const record::SceneStep& step);
  std::string Advertise(const std::vector<Channel>& chans) const;
  std::string ServerInfo() const;
  void ServeHttp(std::shared_ptr<beast::tcp_stream> stream);
  std::optional<std::string> ReadPageFile(const std::string& target, std::string& type) const;
};

// One WebSocket client: its subscriptions and its bounded write queue.
class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket&& socket, LiveServer::Impl& server) : ws_(std::move(socket)), server_(server) {}

  void Start(http::request<http::string_body> req) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.set_option(websocket::stream_base::decorator(
        [](websocket::response_type& res) { res.set(http::field::sec_websocket_protocol, kSubprotocol); }));
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      self->Send(self->server_.ServerInfo(), false, false);
      self->Send(self->server_.Advertise(self->server_.channels), false, false);
      self->Read();
    });
  }

  // Queues a frame; data frames (droppable) are dropped when the queue is full.
  void Send(std::string text, bool binary, bool droppable) {
    Queue(std::make_shared<const std::string>(std::move(text)), {}, 0, binary, droppable);
  }
  void SendMessage(std::uint32_t channel_id, std::uint64_t t_ns, const std::shared_ptr<const std::string>& json) {
    for (const auto& [sub, ch] : subs_) {
      if (ch != channel_id) continue;
      std::array<unsigned char, 13> head{};
      head[0] = 0x01;  // message data
      PutLe(&head[1], sub, 4);
      PutLe(&head[5], t_ns, 8);
      Queue(json, head, head.size(), true, true);
    }
  }
  void SendTime(std::uint64_t t_ns) {
    std::string t(9, '\0');
    t[0] = 0x02;  // time
    PutLe(reinterpret_cast<unsigned char*>(&t[1]), t_ns, 8);
    Send(std::move(t), true, true);
  }
  void Unadvertised(const std::vector<std::uint32_t>& ids) {
    for (auto it = subs_.begin(); it != subs_.end();) {
      it = std::find(ids.begin(), ids.end(), it->second) != ids.end() ? subs_.erase(it) : std::next(it);
    }
  }
  bool closed() const { return closed_; }

 private:
  struct Out {
    std::shared_ptr<const std::string> data;
    std::array<unsigned char, 13> head;
    std::size_t head_len;
    bool binary;
  };
  void Queue(std::shared_ptr<const std::string> data, std::array<unsigned char, 13> head, std::size_t head_len,
             bool binary, bool droppable) {
    if (closed_) return;
    if (droppable && queue_.size() >= server_.opt.client_queue_frames) {
      ++server_.frames_dropped;
      return;
    }
    queue_.push_back({std::move(data), head, head_len, binary});
    Write();
  }
  void Write() {
    if (writing_ || queue_.empty() || closed_) return;
    writing_ = true;
    const Out& o = queue_.front();
    ws_.binary(o.binary);
    const std::array<net::const_buffer, 2> bufs{net::buffer(o.head.data(), o.head_len), net::buffer(*o.data)};
    ws_.async_write(bufs, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      self->writing_ = false;
      if (ec) {
        self->closed_ = true;
        self->queue_.clear();
        return;
      }
      self->queue_.pop_front();
      self->Write();
    });
  }
  void Read() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) {
        self->closed_ = true;
        self->queue_.clear();
        return;
      }
      const std::string text = beast::buffers_to_string(self->in_.data());
      self->in_.consume(self->in_.size());
      if (self->ws_.got_text()) self->OnText(text);
      self->Read();
    });
  }
  void OnText(const std::string& text) {
    namespace pt = boost::property_tree;
    try {
      pt::ptree msg;
      std::istringstream in(text);
      pt::read_json(in, msg);
      const std::string op = msg.get<std::string>("op");
      if (op == "subscribe") {
        for (const auto& s : msg.get_child("subscriptions")) {
          const auto sub = s.second.get<std::uint32_t>("id");
          const auto ch = s.second.get<std::uint32_t>("channelId");
          subs_[sub] = ch;
          for (const Channel& c : server_.channels) {
            if (c.id == ch && c.last) {
              std::array<unsigned char, 13> head{};
              head[0] = 0x01;
              PutLe(&head[1], sub, 4);
              PutLe(&head[5], c.last_ns, 8);
              Queue(c.last, head, head.size(), true, true);
            }
          }
        }
      } else if (op == "unsubscribe") {
        for (const auto& v : msg.get_child("subscriptionIds")) subs_.erase(v.second.get_value<std::uint32_t>());
      } else {
        Status(1, "unsupported operation '" + op + "'");
      }
    } catch (const std::exception& e) {  // ptree parse and path errors
      Status(2, std::string("malformed request: ") + e.what());
    }
  }
  void Status(int level, const std::string& message) {
    Send("{\"op\":\"status\",\"level\":" + std::to_string(level) + ",\"message\":" + Esc(message) + "}", false, false);
  }

  websocket::stream<beast::tcp_stream> ws_;
  LiveServer::Impl& server_;
  beast::flat_buffer in_;
  std::map<std::uint32_t, std::uint32_t> subs_;  // subscription id -> channel id
  std::deque<Out> queue_;
  bool writing_ = false;
  bool closed_ = false;
};

std::string LiveServer::Impl::ServerInfo() const {
  return std::string("{\"op\":\"serverInfo\",\"name\":\"uavsim-monitor\",\"capabilities\":[\"time\"],") +
         "\"supportedEncodings\":[],\"metadata\":{},\"sessionId\":\"" + std::to_string(::getpid()) + "-" +
         std::to_string(clients.load()) + "\"}";
}

std::string LiveServer::Impl::Advertise(const std::vector<Channel>& chans) const {
  std::string o = "{\"op\":\"advertise\",\"channels\":[";
  for (std::size_t i = 0; i < chans.size(); ++i) {
    const Channel& c = chans[i];
    if (i > 0) o += ',';
    o += "{\"id\":" + std::to_string(c.id) + ",\"topic\":" + Esc(c.spec.topic) +
         ",\"encoding\":\"json\",\"schemaName\":" + Esc(c.spec.schema_name) + ",\"schema\":" + Esc(c.spec.schema_json) +
         ",\"schemaEncoding\":\"jsonschema\"}";
  }
  return o + "]}";
}

void LiveServer::Impl::Accept() {
  acceptor.async_accept(ioc, [this](beast::error_code ec, tcp::socket socket) {
    if (ec) return;  // closed at shutdown
    // A bounded kernel send buffer per client: a client that stops reading
    // fills it (and then its own frame queue) within a few frames instead of
    // the several MB that send-buffer autotuning would let pile up, so its
    // frames are dropped early and its memory stays bounded.
    beast::error_code opt_ec;
    socket.set_option(net::socket_base::send_buffer_size(kClientSendBufferBytes), opt_ec);
    ServeHttp(std::make_shared<beast::tcp_stream>(std::move(socket)));
    Accept();
  });
}

std::optional<std::string> LiveServer::Impl::ReadPageFile(const std::string& target, std::string& type) const {
  std::string path = target.substr(0, target.find('?'));
  if (path == "/") path = "/index.html";
  std::string dir = opt.web_dir;
  if (path.rfind("/three/", 0) == 0) {
    dir += "/node_modules/three/build";
    path = path.substr(6);
  }
  const std::string name = path.substr(1);
  const std::optional<std::string> t = ContentType(name);
  if (path.empty() || path[0] != '/' || !t) return std::nullopt;
  std::ifstream in(dir + "/" + name, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream body;
  body << in.rdbuf();
  type = *t;
  return body.str();
}

void LiveServer::Impl::ServeHttp(std::shared_ptr<beast::tcp_stream> stream) {
  auto buffer = std::make_shared<beast::flat_buffer>();
  auto req = std::make_shared<http::request<http::string_body>>();
  stream->expires_after(std::chrono::seconds(30));
  http::async_read(*stream, *buffer, *req, [this, stream, buffer, req](beast::error_code ec, std::size_t) {
    if (ec) return;
    if (websocket::is_upgrade(*req)) {
      const std::string protocols(req->base()[http::field::sec_websocket_protocol]);
      if (protocols.find(kSubprotocol) != std::string::npos) {
        stream->expires_never();
        ++clients;
        auto session = std::make_shared<WsSession>(stream->release_socket(), *this);
        sessions.push_back(session);
        session->Start(std::move(*req));
        return;
      }
    }
    auto res = std::make_shared<http::response<http::string_body>>();
    res->version(req->version());
    res->set(http::field::server, "uavsim-monitor");
    res->set(http::field::cache_control, "no-store");
    res->keep_alive(req->keep_alive());
    std::string type;
    if (websocket::is_upgrade(*req)) {
      res->result(http::status::bad_request);
      res->set(http::field::content_type, "text/plain");
      res->body() = std::string("this server speaks the ") + kSubprotocol + " WebSocket subprotocol only\n";
    } else if (req->method() != http::verb::get && req->method() != http::verb::head) {
      res->result(http::status::method_not_allowed);
      res->set(http::field::content_type, "text/plain");
      res->body() = "GET only\n";
    } else if (auto body = ReadPageFile(std::string(req->target()), type)) {
      res->result(http::status::ok);
      res->set(http::field::content_type, type);
      if (req->method() == http::verb::get) res->body() = std::move(*body);
    } else {
      res->result(http::status::not_found);
      res->set(http::field::content_type, "text/plain");
      res->body() = "not found (the page's three.js comes from web/node_modules: run scripts/install-deps.sh)\n";
    }
    res->prepare_payload();
    http::async_write(*stream, *res, [this, stream, res](beast::error_code wec, std::size_t) {
      if (wec || !res->keep_alive()) {
        beast::error_code ignored;
        stream->socket().shutdown(tcp::socket::shutdown_send, ignored);
        return;
      }
      ServeHttp(stream);
    });
  });
}

void LiveServer::Impl::ApplyRun(NewRun run) {
  scene = std::make_unique<record::FoxgloveScene>(std::move(run.scenario), run.label);
  std::vector<Channel> next;
  for (const record::SceneChannel& spec : scene->Channels()) {
    auto it = topic_ids.find(spec.topic);
    if (it == topic_ids.end()) it = topic_ids.emplace(spec.topic, next_channel_id++).first;
    next.push_back({it->second, spec, nullptr, 0});
  }
  std::vector<std::uint32_t> gone;
  std::vector<Channel> added;
  for (const Channel& c : channels) {
    if (std::none_of(next.begin(), next.end(), [&](const Channel& n) { return n.id == c.id; })) gone.push_back(c.id);
  }
  for (const Channel& n : next) {
    if (std::none_of(channels.begin(), channels.end(), [&](const Channel& c) { return c.id == n.id; })) {
      added.push_back(n);
    }
  }
  channels = std::move(next);
  std::string unadvertise = "{\"op\":\"unadvertise\",\"channelIds\":[";
  for (std::size_t i = 0; i < gone.size(); ++i) unadvertise += (i ? "," : "") + std::to_string(gone[i]);
  unadvertise += "]}";
  for (const auto& w : sessions) {
    if (auto s = w.lock()) {
      if (!gone.empty()) {
        s->Unadvertised(gone);
        s->Send(unadvertise, false, false);
      }
      if (!added.empty()) s->Send(Advertise(added), false, false);
    }
  }
}

void LiveServer::Impl::Publish(const record::SceneStep& step) {
  if (!scene) return;
  std::vector<record::SceneMessage> messages;
  try {
    messages = scene->Step(step);
  } catch (const std::invalid_argument&) {
    return;  // a step that does not fit the run's scenario: not shown
  }
  ++steps_published;
  sessions.erase(std::remove_if(sessions.begin(), sessions.end(),
                                [](const std::weak_ptr<WsSession>& w) {
                                  auto s = w.lock();
                                  return !s || s->closed();
                                }),
                 sessions.end());
  std::uint64_t now_ns = 0;
  for (const record::SceneMessage& m : messages) {
    Channel& c = channels.at(m.channel);
    c.last = std::make_shared<const std::string>(m.json);
    c.last_ns = m.log_time_ns;
    now_ns = std::max(now_ns, m.log_time_ns);
    for (const auto& w : sessions) {
      if (auto s = w.lock()) s->SendMessage(c.id, m.log_time_ns, c.last);
    }
  }
  for (const auto& w : sessions) {
    if (auto s = w.lock()) s->SendTime(now_ns);
  }
}

void LiveServer::Impl::Tick() {
  std::optional<NewRun> run;
  std::optional<record::SceneStep> step;
  {
    std::lock_guard<std::mutex> lock(mu);
    run.swap(new_run);
    step.swap(pending);
  }
  if (run) ApplyRun(std::move(*run));
  if (step) Publish(*step);
  const auto period = std::chrono::duration<double>(1.0 / opt.max_rate_hz);
  timer.expires_after(std::chrono::duration_cast<net::steady_timer::duration>(period));
  timer.async_wait([this](beast::error_code ec) {
    if (!ec) Tick();
  });
}

LiveServer::LiveServer(LiveServerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {
  Impl& s = *impl_;
  if (!(s.opt.max_rate_hz > 0.0)) throw std::invalid_argument("live view: max_rate_hz must be positive");
  beast::error_code ec;
  const auto address = net::ip::make_address(s.opt.address, ec);
  if (ec) throw std::runtime_error("live view: bad listen address '" + s.opt.address + "': " + ec.message());
  const tcp::endpoint endpoint(address, s.opt.port);
  const auto fail = [&](const char* what) {
    throw std::runtime_error("live view: cannot " + std::string(what) + " " + s.opt.address + ":" +
                             std::to_string(s.opt.port) + ": " + ec.message());
  };
  s.acceptor.open(endpoint.protocol(), ec);
  if (ec) fail("open");
  s.acceptor.set_option(net::socket_base::reuse_address(true), ec);
  s.acceptor.bind(endpoint, ec);
  if (ec) fail("listen on");
  s.acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) fail("listen on");
  s.port = s.acceptor.local_endpoint().port();
  s.Accept();
  s.Tick();
  s.thread = std::thread([&s] { s.ioc.run(); });
}

LiveServer::~LiveServer() {
  impl_->ioc.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

std::uint16_t LiveServer::port() const { return impl_->port; }

void LiveServer::BeginRun(const core::Scenario& scenario, const std::string& label) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->new_run = Impl::NewRun{scenario, label};
  impl_->pending.reset();  // steps of the previous run are not shown any more
}

void LiveServer::PublishStep(record::SceneStep step) {
  ++impl_->steps_in;
  std::lock_guard<std::mutex> lock(impl_->mu);
  if (impl_->pending) {
    // The newest step wins; the events of the one it replaces are kept.
    std::vector<core::Event> events = std::move(impl_->pending->events);
    events.insert(events.end(), step.events.begin(), step.events.end());
    step.events = std::move(events);
  }
  impl_->pending = std::move(step);
}

LiveStats LiveServer::stats() const {
  return {impl_->steps_in.load(), impl_->steps_published.load(), impl_->frames_dropped.load(), impl_->clients.load()};
}

}  // namespace uavsim::monitor

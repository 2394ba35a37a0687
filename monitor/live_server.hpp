// LiveServer: the monitor's live view on one TCP port. WebSocket clients that
// ask for the `foxglove.websocket.v1` subprotocol (Foxglove, Lichtblick, the
// page below) get serverInfo, the channels of record/foxglove_scene.hpp
// (advertise), and the messages of the channels they subscribe to as binary
// message-data frames (subscription id, simulated time in ns, JSON). A plain
// HTTP GET serves the self-contained 3-D page (web/index.html and its
// scripts, three.js from the project's web/node_modules) from the web
// directory; nothing else is served.
//
// Threads: the caller (the monitor's DDS loop) only hands steps over
// (PublishStep: a mutex and a move, the newest step wins, events are kept);
// one server thread of its own builds the messages at most `max_rate_hz`
// times a second (fast runs are decimated, real-time runs keep every step)
// and writes to each client through a bounded queue that drops that
// client's frames when it falls behind. A slow or vanished client costs
// nothing but its own frames; the lockstep never waits for the server.
//
// Bad input: a port that cannot be listened on throws std::runtime_error
// naming the address and port; a client's malformed request gets a status
// message (WebSocket) or a 4xx answer (HTTP) and never stops the server.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "core/scenario.hpp"
#include "record/foxglove_scene.hpp"

namespace uavsim::monitor {

struct LiveServerOptions {
  std::string address = "127.0.0.1";      // listen address
  std::uint16_t port = 0;                 // 0: any free port (see LiveServer::port())
  std::string web_dir;                    // index.html, app.js, node_modules/three/build/
  double max_rate_hz = 25.0;              // most scene updates a second
  std::size_t client_queue_frames = 256;  // per client, then its data frames are dropped
};

struct LiveStats {
  std::uint64_t steps_in = 0;         // steps handed over
  std::uint64_t steps_published = 0;  // steps turned into messages
  std::uint64_t frames_dropped = 0;   // data frames dropped for slow clients
  std::uint64_t clients = 0;          // WebSocket clients served so far
};

class LiveServer {
 public:
  explicit LiveServer(LiveServerOptions options);
  ~LiveServer();  // stops the server thread; open connections are closed
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;

  std::uint16_t port() const;
  // A new run: its channels replace the previous run's (re-advertised).
  void BeginRun(const core::Scenario& scenario, const std::string& label);
  // One assembled step of the current run (states of every agent, id order).
  void PublishStep(record::SceneStep step);
  LiveStats stats() const;

  struct Impl;  // live_server.cpp only

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavsim::monitor

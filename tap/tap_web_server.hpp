#pragma once
// helio-tap's web server: cpp-httplib serving tap_routes.hpp's answers on its own threads,
// from a TapFeed that the tap's reading loop fills. Constructing it binds and starts it;
// destroying it stops it and joins every thread (event streams end within half a second).
#include <memory>
#include <string>

#include "tap/http_bind.hpp"
#include "tap/tap_feed.hpp"
#include "tap/tap_routes.hpp"

namespace helio {

struct WebServerOptions {
  HttpBind bind;
  int max_streams = 8;  // open event streams (browser tabs); more get 503
};

class TapWebServer {
 public:
  // Throws std::runtime_error naming the address when it cannot listen there.
  TapWebServer(const TapFeed& feed, const PageAssets& page, const WebServerOptions& options);
  ~TapWebServer();
  TapWebServer(const TapWebServer&) = delete;
  TapWebServer& operator=(const TapWebServer&) = delete;

  int port() const;         // the one bound (useful with port 0)
  std::string url() const;  // http://HOST:PORT/

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace helio

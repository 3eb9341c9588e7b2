#include "tap/tap_options.hpp"

#include <charconv>

namespace helio {
namespace {

template <class T>
bool positive(const std::string& v, T& out) {
  const char* end = v.data() + v.size();
  const auto r = std::from_chars(v.data(), end, out);
  return !v.empty() && r.ec == std::errc() && r.ptr == end && out > 0;
}

// "" or what is wrong with a ZeroMQ endpoint: it needs a transport ("tcp://host:port").
std::string endpoint_error(const std::string& e) {
  const std::size_t sep = e.find("://");
  if (sep == std::string::npos) {
    const bool host_port = e.find(':') != std::string::npos;
    return "endpoint \"" + e + "\" names no transport: " +
           (host_port ? "write tcp://" + e : std::string("write it as tcp://HOST:PORT (see the compositor's contact file)"));
  }
  const std::string scheme = e.substr(0, sep);
  for (const char* known : {"tcp", "ipc", "inproc"})
    if (scheme == known) return e.size() > sep + 3 ? "" : "endpoint \"" + e + "\" has no address after " + scheme + "://";
  return "endpoint \"" + e + "\": unknown transport \"" + scheme + "\" (tcp://HOST:PORT, ipc://PATH or inproc://NAME)";
}

}  // namespace

const char* tap_usage() {
  return "usage: helio-tap ENDPOINT [--scene PREFIX] [--save DIR] [--count N] [--timeout S] [--status-every S]\n"
         "                [--http HOST:PORT [--allow-remote] [--keep N] [--keep-mib M] [--quiet-after S]]\n"
         "  ENDPOINT        the compositor's tap, e.g. tcp://127.0.0.1:5701 (see its contact file)\n"
         "  --scene PREFIX  only frames of the scene with this file prefix\n"
         "  --save DIR      keep the latest PNG of each scene as DIR/<prefix>latest.png\n"
         "  --count N       exit after N frames\n"
         "  --timeout S     give up after S seconds without a frame\n"
         "  --status-every S  while no frame arrives, say so every S seconds (default 10; 0: never)\n"
         "  --http HOST:PORT  serve a live page of the latest frames, e.g. 127.0.0.1:8080 (port 0: any)\n"
         "  --allow-remote  let --http bind an address other than loopback (the page has no login)\n"
         "  --keep N        frames kept in memory per scene for the page (default 16)\n"
         "  --keep-mib M    PNG memory for kept frames in all, MiB (default 256)\n"
         "  --quiet-after S the page says the compositor is quiet after S s without a frame (default 30)\n";
}

TapOptions parse_tap_options(const std::vector<std::string>& args) {
  TapOptions o;
  std::string http;
  bool allow_remote = false, page_option = false;
  for (std::size_t i = 0; i < args.size() && o.error.empty(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) {
        o.error = a + " needs a value";
        return "";
      }
      return args[++i];
    };
    auto number = [&](auto& out) {
      const std::string v = value();
      if (o.error.empty() && !positive(v, out)) o.error = a + ": expected a positive number, got \"" + v + "\"";
    };
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--scene") {
      o.scene = value();
    } else if (a == "--save") {
      o.save = value();
    } else if (a == "--count") {
      number(o.count);
    } else if (a == "--timeout") {
      number(o.timeout);
    } else if (a == "--http") {
      http = value();
    } else if (a == "--allow-remote") {
      allow_remote = page_option = true;
    } else if (a == "--keep") {
      number(o.keep.frames_per_scene);
      page_option = true;
    } else if (a == "--keep-mib") {
      std::size_t mib = 0;
      number(mib);
      if (o.error.empty() && mib > (std::size_t{1} << 20)) o.error = "--keep-mib: at most 1048576 (1 TiB)";
      o.keep.max_bytes = mib << 20;
      page_option = true;
    } else if (a == "--status-every") {
      const std::string v = value();
      if (o.error.empty() && v == "0") {
        o.status_every_s = 0;
      } else if (o.error.empty() && !positive(v, o.status_every_s)) {
        o.error = "--status-every: a number of seconds >= 0, got \"" + v + "\"";
      }
    } else if (a == "--quiet-after") {
      number(o.quiet_after_s);
      page_option = true;
    } else if (!a.empty() && a[0] == '-') {
      o.error = "unknown option " + a;
    } else if (o.endpoint.empty()) {
      o.endpoint = a;
    } else {
      o.error = "more than one endpoint (\"" + o.endpoint + "\", \"" + a + "\")";
    }
  }
  if (!o.error.empty() || o.help) return o;
  if (o.endpoint.empty()) {
    o.error = "no endpoint given";
  } else if (http.empty() && page_option) {
    o.error = "--allow-remote, --keep, --keep-mib and --quiet-after are options of the page: give --http HOST:PORT";
  } else if (!http.empty()) {
    o.bind = parse_http_bind(http, allow_remote);
    o.error = o.bind.error;
    o.warning = o.bind.warning;
    if (o.error.empty()) o.error = check_history_limits(o.keep);
  }
  if (o.error.empty()) o.error = endpoint_error(o.endpoint);
  return o;
}

}  // namespace helio

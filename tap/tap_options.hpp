#pragma once
// helio-tap's command line: the endpoint, what to print and save, and the optional web page.
#include <string>
#include <vector>

#include "tap/frame_history.hpp"
#include "tap/http_bind.hpp"

namespace helio {

struct TapOptions {
  std::string endpoint, scene, save;
  long count = 0;       // exit after this many frames; 0 = no limit
  double timeout = 0;   // give up after this many seconds without a frame; 0 = never
  double status_every_s = 10;  // a "still waiting" line this often while no frame arrives; 0 = never
  // The web page (--http); bind.host is empty without it.
  HttpBind bind;
  HistoryLimits keep;   // --keep N frames per scene, --keep-mib M in all
  double quiet_after_s = 30;
  bool help = false;
  std::string error;    // what is wrong with the command line; empty when it is usable
  std::string warning;  // to print before starting (--allow-remote)
  bool ok() const { return error.empty(); }
};

const char* tap_usage();

TapOptions parse_tap_options(const std::vector<std::string>& args);  // args without the program name

}  // namespace helio

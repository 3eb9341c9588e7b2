#pragma once
// helio-tap's web page (tap_page.html, tap_page.js, tap_page.css beside this file), embedded
// in the program at build time so it needs no files at run time.
#include "tap/tap_routes.hpp"

namespace helio {

PageAssets tap_page_assets();

}  // namespace helio

#include "sim_side/overlay/tick_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace helio {
namespace {

std::string print(const char* fmt, int precision, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, precision, v);
  return buf;
}

// "2.500" -> "2.5", "3.000" -> "3", "1.50e+05" -> "1.5e+05", "-0" -> "0".
std::string trim(std::string s) {
  const auto e = s.find('e');
  std::string mantissa = s.substr(0, e), exponent = e == std::string::npos ? "" : s.substr(e);
  if (mantissa.find('.') != std::string::npos) {
    while (!mantissa.empty() && mantissa.back() == '0') mantissa.pop_back();
    if (!mantissa.empty() && mantissa.back() == '.') mantissa.pop_back();
  }
  if (mantissa == "-0") mantissa = "0";
  if (mantissa == "0") return "0";
  return mantissa + exponent;
}

// Smallest precision in [0, max_p] at which every value prints within `tol`; -1 if none.
int precision_for(const std::vector<double>& values, const char* fmt, int max_p, double tol) {
  for (int p = 0; p <= max_p; ++p) {
    bool good = true;
    for (double v : values) {
      if (std::fabs(std::strtod(print(fmt, p, v).c_str(), nullptr) - v) > tol) {
        good = false;
        break;
      }
    }
    if (good) return p;
  }
  return -1;
}

}  // namespace

std::vector<std::string> format_ticks(const std::vector<double>& values) {
  std::vector<std::string> out;
  if (values.empty()) return out;
  std::vector<double> sorted;
  for (double v : values)
    if (std::isfinite(v)) sorted.push_back(v);
  std::sort(sorted.begin(), sorted.end());
  double max_abs = 0, spacing = 0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    max_abs = std::max(max_abs, std::fabs(sorted[i]));
    if (i > 0 && sorted[i] > sorted[i - 1] && (spacing == 0 || sorted[i] - sorted[i - 1] < spacing))
      spacing = sorted[i] - sorted[i - 1];
  }
  if (spacing == 0) spacing = max_abs > 0 ? max_abs : 1;  // a single distinct value
  const double tol = 0.05 * spacing;

  // What tells neighbours apart, then exact where that costs at most two more digits: a tick
  // at 0.375 reads "0.375", not a "0.38" that no tick sits at, while thirds or the quarters of
  // an arbitrary range (0.250075) keep their short labels.
  bool fixed = max_abs == 0 || (max_abs >= 1e-3 && max_abs < 1e5);
  int p = fixed ? precision_for(sorted, "%.*f", 4, tol) : -1;
  if (p < 0) fixed = false;
  if (!fixed) {
    p = precision_for(sorted, "%.*e", 6, tol);
    if (p < 0) p = 6;
  }
  const int exact = precision_for(sorted, fixed ? "%.*f" : "%.*e", std::min(p + 2, 6), 1e-9 * spacing);
  if (exact >= 0) p = exact;
  for (double v : values) {
    if (!std::isfinite(v)) {
      out.push_back(std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf"));
    } else if (std::fabs(v) <= tol * 1e-3) {  // rounding noise around zero, e.g. -0.3 + 3 * 0.1
      out.push_back("0");
    } else {
      out.push_back(trim(print(fixed ? "%.*f" : "%.*e", p, v)));
    }
  }
  return out;
}

}  // namespace helio

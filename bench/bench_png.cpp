// bench-png: PNG encode speed and size over the zlib level x row filter x zlib strategy grid
// (one thread: libpng writes the rows as one stream) and over the strip thread count
// (compositor/png_strips.hpp), on a 1024^2 frame. Best of 3 per grid setting (5 for libpng's
// defaults, heliograph's and the thread sweep), encoded to memory.
//   bench-png [--input FRAME.png] [--size N] [--quick] [--dither] [--threads 1,2,4] [--csv PATH]
//     --input: a frame heliograph wrote (bench/suite_png.sh renders them with helio-demo),
//              cropped to its centre N x N; without it a made-up frame shaped like a render
//     --quick: a smaller grid (levels 1 and 6, four filters, two strategies); else levels
//              0, 1, 2, 4, 6, 9, every fixed filter and `all`, four strategies
//     --dither: add +-1 LSB of noise (to the made-up frame only)
//     --csv: also write every measurement there (image,setting,level,filter,strategy,threads,...)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

#include "compositor/image.hpp"
#include "compositor/png_reader.hpp"
#include "compositor/png_writer.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// A smooth made-up colour ramp (dark violet -> orange -> pale yellow), enough to give the
// three channels different but correlated gradients like a real colormap.
void ramp(double f, float* rgb) {
  f = std::clamp(f, 0.0, 1.0);
  rgb[0] = static_cast<float>(std::clamp(1.6 * f - 0.1, 0.0, 1.0));
  rgb[1] = static_cast<float>(std::pow(f, 1.8));
  rgb[2] = static_cast<float>(0.35 + 0.45 * std::sin(3.0 * f + 0.4) - 0.3 * f);
}

helio::RgbImage render_like(int n, bool dither) {
  unsigned seed = 12345;
  helio::RgbImage img(n, n);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const double u = 2.0 * (x + 0.5) / n - 1.0, v = 2.0 * (y + 0.5) / n - 1.0;
      const double r = std::hypot(u, v), phi = std::atan2(v, u);
      double f = 0.55 * std::exp(-3.0 * r * r) + 0.25 * (0.5 + 0.5 * std::sin(14.0 * r - 3.0 * phi));
      f += 0.35 * std::exp(-60.0 * ((u - 0.35) * (u - 0.35) + (v + 0.2) * (v + 0.2)));
      f += 0.3 * std::exp(-90.0 * ((u + 0.4) * (u + 0.4) + (v - 0.3) * (v - 0.3)));
      // Opacity falls off towards the edge so the corners are the black background.
      const double alpha = std::clamp(1.3 - 1.6 * r, 0.0, 1.0) * std::clamp(0.3 + f, 0.0, 1.0);
      float c[3];
      ramp(f, c);
      float* px = img.pixel(x, y);
      for (int k = 0; k < 3; ++k) {
        px[k] = static_cast<float>(c[k] * alpha);
        if (dither && alpha > 0) {
          seed = seed * 1664525u + 1013904223u;
          px[k] += static_cast<float>(static_cast<int>(seed >> 30) - 1) / 255.0f;  // -1, 0, +1, +2 LSB
        }
      }
    }
  }
  return img;
}

struct Figure {
  double seconds = 1e300;
  std::size_t bytes = 0;
};

Figure measure(const helio::Rgb8Image& img, const helio::PngOptions& opt, int reps = 3) {
  Figure best;
  for (int rep = 0; rep < reps; ++rep) {
    const auto t0 = Clock::now();
    const helio::PngEncodeResult r = helio::encode_png(img, {}, opt);
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (!r.ok()) {
      std::fprintf(stderr, "bench-png: %s\n", r.error.c_str());
      std::exit(1);
    }
    best.seconds = std::min(best.seconds, s);
    best.bytes = r.bytes.size();
  }
  return best;
}

struct Output {
  std::FILE* csv = nullptr;
  std::string image;  // the CSV's image column
  double mpx = 0, mb = 0;
};

void row(const Output& out, const char* name, const helio::PngOptions& o, const Figure& f) {
  std::printf("%-10s %5d %-14s %-14s %7d %9.1f %9.1f %10zu %7.2f\n", name, o.zlib_level, helio::to_string(o.filter),
              helio::to_string(o.strategy), o.threads, out.mpx / f.seconds, out.mb / f.seconds, f.bytes,
              1000.0 * f.seconds);
  if (out.csv)
    std::fprintf(out.csv, "%s,%s,%d,%s,%s,%d,%.3f,%.3f,%zu,%.4f\n", out.image.c_str(), name, o.zlib_level,
                 helio::to_string(o.filter), helio::to_string(o.strategy), o.threads, out.mpx / f.seconds,
                 out.mb / f.seconds, f.bytes, 1000.0 * f.seconds);
}

// The centre n x n of a decoded frame, as RGB8 (an alpha channel is dropped).
bool crop_input(const std::string& path, int n, helio::Rgb8Image& img) {
  const helio::PngReadResult r = helio::read_png(path);
  if (!r.ok()) {
    std::fprintf(stderr, "bench-png: %s: %s\n", path.c_str(), r.error.c_str());
    return false;
  }
  const helio::DecodedPng& d = r.image;
  if (d.width < n || d.height < n) {
    std::fprintf(stderr, "bench-png: %s is %dx%d, smaller than --size %d\n", path.c_str(), d.width, d.height, n);
    return false;
  }
  const int x0 = (d.width - n) / 2, y0 = (d.height - n) / 2;
  img = helio::Rgb8Image{n, n, std::vector<std::uint8_t>(3 * static_cast<std::size_t>(n) * n)};
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      for (int c = 0; c < 3; ++c) img.pixels[3 * (static_cast<std::size_t>(y) * n + x) + c] = d.pixel(x0 + x, y0 + y)[c];
  return true;
}

std::vector<int> parse_list(const char* s) {
  std::vector<int> out;
  for (const char* p = s; *p;) {
    char* end = nullptr;
    const long v = std::strtol(p, &end, 10);
    if (end == p || v < 1 || v > 256) return {};
    out.push_back(static_cast<int>(v));
    p = *end == ',' ? end + 1 : end;
    if (*end && *end != ',') return {};
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int n = 1024;
  bool quick = false, dither = false;
  std::string input, csv_path;
  std::vector<int> thread_counts{1, 2, 4, 8};
  for (int i = 1; i < argc; ++i) {
    const bool more = i + 1 < argc;
    if (!std::strcmp(argv[i], "--size") && more) {
      n = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--input") && more) {
      input = argv[++i];
    } else if (!std::strcmp(argv[i], "--csv") && more) {
      csv_path = argv[++i];
    } else if (!std::strcmp(argv[i], "--threads") && more) {
      thread_counts = parse_list(argv[++i]);
      if (thread_counts.empty()) {
        std::fprintf(stderr, "bench-png: --threads wants a list like 1,2,4 (each 1..256), got %s\n", argv[i]);
        return 2;
      }
    } else if (!std::strcmp(argv[i], "--quick")) {
      quick = true;
    } else if (!std::strcmp(argv[i], "--dither")) {
      dither = true;
    } else {
      std::fprintf(stderr,
                   "usage: bench-png [--input FRAME.png] [--size N] [--quick] [--dither] [--threads 1,2,4] [--csv PATH]\n");
      return 2;
    }
  }
  if (n < 16 || n > 8192) {
    std::fprintf(stderr, "bench-png: --size %d outside 16..8192\n", n);
    return 2;
  }
  helio::Rgb8Image img;
  Output out;
  if (!input.empty()) {
    if (!crop_input(input, n, img)) return 1;
    out.image = input.substr(input.find_last_of('/') + 1);
    std::printf("# %s, centre %dx%d\n", input.c_str(), n, n);
  } else {
    const helio::RgbImage frame = render_like(n, dither);
    double convert_s = 1e300;
    for (int rep = 0; rep < 3; ++rep) {
      const auto t0 = Clock::now();
      img = helio::to_rgb8(frame);
      convert_s = std::min(convert_s, std::chrono::duration<double>(Clock::now() - t0).count());
    }
    out.image = dither ? "made-up-dithered" : "made-up";
    std::printf("# made-up frame%s; float->RGB8 conversion %.2f ms\n", dither ? ", dithered" : "", 1000.0 * convert_s);
  }
  out.mpx = n * static_cast<double>(n) / 1e6;
  out.mb = 3.0 * out.mpx;
  if (!csv_path.empty()) {
    const bool fresh = ::access(csv_path.c_str(), F_OK) != 0;
    out.csv = std::fopen(csv_path.c_str(), "a");
    if (!out.csv) {
      std::fprintf(stderr, "bench-png: cannot write %s: %s\n", csv_path.c_str(), std::strerror(errno));
      return 1;
    }
    if (fresh) std::fprintf(out.csv, "image,setting,level,filter,strategy,threads,mpx_per_s,mb_per_s,bytes,ms\n");
  }
  std::printf("# %dx%d RGB8 (%.1f MB raw); best of 3 (5 for libpng, default, threads), in memory\n", n, n, out.mb);
  std::printf("%-10s %5s %-14s %-14s %7s %9s %9s %10s %7s\n", "setting", "level", "filter", "strategy", "threads",
              "Mpx/s", "MB/s", "bytes", "ms");

  // libpng's defaults, one stream: the baseline of the headline ratio.
  const helio::PngOptions libpng{-1, helio::PngFilter::library_default, helio::PngStrategy::library_default, 1};
  // The rows the headline ratios come from get more repetitions: the machine is shared.
  constexpr int kHeadlineReps = 5;
  row(out, "libpng", libpng, measure(img, libpng, kHeadlineReps));
  const helio::PngOptions ours{};
  row(out, "default", ours, measure(img, ours, kHeadlineReps));

  // The knobs on one thread (libpng writes the rows).
  using F = helio::PngFilter;
  using S = helio::PngStrategy;
  std::vector<F> filters{F::none, F::sub, F::up, F::avg, F::paeth, F::all};
  std::vector<S> strategies{S::default_strategy, S::filtered, S::rle, S::huffman_only};
  std::vector<int> levels;
  if (quick) {
    levels = {1, 6};
    filters = {F::none, F::up, F::paeth, F::all};
    strategies = {S::default_strategy, S::rle};
  } else {
    levels = {0, 1, 2, 4, 6, 9};  // the steps that matter; 3, 5, 7 and 8 sit between their neighbours
  }
  for (int level : levels)
    for (F f : filters)
      for (S s : strategies) {
        if (level == 0 && s != S::default_strategy) continue;  // stored: no strategy
        const helio::PngOptions o{level, f, s, 1};
        row(out, "grid", o, measure(img, o));
      }

  // Strip threads for a few fixed-filter settings (the same bytes for every count >= 2).
  const helio::PngOptions swept[] = {{1, F::paeth, S::rle, 1}, {1, F::up, S::rle, 1},
                                     {1, F::up, S::default_strategy, 1}, {6, F::up, S::filtered, 1}};
  for (const helio::PngOptions& base : swept) {
    for (int t : thread_counts) {
      helio::PngOptions o = base;
      o.threads = t;
      row(out, "threads", o, measure(img, o, kHeadlineReps));
    }
  }

  // The whole atomic file write (temporary, fsync, rename) with the default settings.
  char dir[] = "/tmp/bench-png-XXXXXX";
  if (::mkdtemp(dir)) {
    const std::string path = std::string(dir) + "/frame.png";
    double best = 1e300;
    for (int rep = 0; rep < 3; ++rep) {
      const auto t = Clock::now();
      const helio::PngWriteResult w = helio::write_png(path, img, {}, ours);
      best = std::min(best, std::chrono::duration<double>(Clock::now() - t).count());
      if (!w.ok()) std::fprintf(stderr, "bench-png: %s\n", w.error.c_str());
    }
    std::printf("# atomic write_png to %s with the default: %.2f ms (incl. fsync)\n", dir, 1000.0 * best);
    ::unlink(path.c_str());
    ::rmdir(dir);
  }
  if (out.csv) std::fclose(out.csv);
  return 0;
}

// bench-png: PNG encode speed and size over the zlib level x row filter x zlib strategy grid,
// on a 1024^2 frame that looks like a render (a smooth colormapped field fading into a black
// background, with filaments and a few blobs). Best of 3 per setting, encoded to memory.
//   bench-png [--size N] [--quick] [--dither]
//     --quick: only levels 1, 6 and 9; --dither: add +-1 LSB of noise inside the field, like
//     the rounding noise of a frame composited from many 8-bit tiles
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

#include "compositor/image.hpp"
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

Figure measure(const helio::Rgb8Image& img, const helio::PngOptions& opt) {
  Figure best;
  for (int rep = 0; rep < 3; ++rep) {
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

void row(const char* name, const helio::PngOptions& o, const Figure& f, double mpx, double mb) {
  std::printf("%-10s %5d %-14s %-14s %9.1f %9.1f %10zu %6.2f\n", name, o.zlib_level,
              helio::to_string(o.filter), helio::to_string(o.strategy), mpx / f.seconds,
              mb / f.seconds, f.bytes, 1000.0 * f.seconds);
}

}  // namespace

int main(int argc, char** argv) {
  int n = 1024;
  bool quick = false, dither = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc) {
      n = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--quick")) {
      quick = true;
    } else if (!std::strcmp(argv[i], "--dither")) {
      dither = true;
    } else {
      std::fprintf(stderr, "usage: bench-png [--size N] [--quick] [--dither]\n");
      return 2;
    }
  }
  if (n < 16 || n > 8192) {
    std::fprintf(stderr, "bench-png: --size %d outside 16..8192\n", n);
    return 2;
  }
  const helio::RgbImage frame = render_like(n, dither);
  helio::Rgb8Image img;
  double convert_s = 1e300;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = Clock::now();
    img = helio::to_rgb8(frame);
    convert_s = std::min(convert_s, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  const double mpx = n * static_cast<double>(n) / 1e6, mb = 3.0 * mpx;
  std::printf("# %dx%d RGB8 (%.1f MB raw)%s; float->RGB8 conversion %.2f ms; best of 3, in memory\n",
              n, n, mb, dither ? ", dithered" : "", 1000.0 * convert_s);
  std::printf("%-10s %5s %-14s %-14s %9s %9s %10s %6s\n", "setting", "level", "filter", "strategy",
              "Mpx/s", "MB/s", "bytes", "ms");

  helio::PngOptions libpng{-1, helio::PngFilter::library_default, helio::PngStrategy::library_default};
  row("libpng", libpng, measure(img, libpng), mpx, mb);
  const helio::PngOptions ours{};
  row("default", ours, measure(img, ours), mpx, mb);

  const helio::PngFilter filters[] = {helio::PngFilter::none, helio::PngFilter::sub, helio::PngFilter::up,
                                      helio::PngFilter::avg, helio::PngFilter::paeth, helio::PngFilter::all};
  const helio::PngStrategy strategies[] = {helio::PngStrategy::default_strategy, helio::PngStrategy::filtered,
                                           helio::PngStrategy::rle, helio::PngStrategy::huffman_only};
  std::vector<int> levels;
  if (quick) {
    levels = {1, 6, 9};
  } else {
    for (int l = 0; l <= 9; ++l) levels.push_back(l);
  }
  for (int level : levels) {
    for (auto f : filters) {
      for (auto s : strategies) {
        if (level == 0 && s != helio::PngStrategy::default_strategy) continue;  // stored: no strategy
        const helio::PngOptions o{level, f, s};
        row("grid", o, measure(img, o), mpx, mb);
      }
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
  return 0;
}

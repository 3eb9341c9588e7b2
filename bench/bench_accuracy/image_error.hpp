#pragma once
// Error of an 8-bit frame against a reference image, in 8-bit steps (LSB) per channel.
#include <cstdint>

#include "bench/bench_accuracy/accuracy_scene.hpp"

namespace helio::bench {

struct ImageError {
  double rmse_lsb = 0;            // over all channels of the compared pixels
  int max_lsb = 0;                // largest channel difference
  std::int64_t px_over_1 = 0;     // pixels with a channel off by 2 or more
  std::int64_t px_compared = 0;
  std::int64_t px_flagged = 0;    // left out: the reference marks them as float-vs-double ties
};

// `frame` against the reference's 8-bit image on the reference's pixel subset. With
// `same_lattice` (the frame sampled the reference's own lattice), pixels the reference flags
// as ties a float renderer may break the other way (a sample within rounding of a boundary)
// are left out, as the accuracy tests do, and counted; its early-termination flag is ignored
// (the reference stops with under 1e-6 of the light left, far below one LSB). Against a
// reference on another lattice the flags mean nothing and every pixel counts.
ImageError image_error(const Rgb8Image& frame, const ReferenceCache::Entry& ref, bool same_lattice);

// Two frames of the same size against each other (every pixel).
ImageError image_difference(const Rgb8Image& a, const Rgb8Image& b);

}  // namespace helio::bench

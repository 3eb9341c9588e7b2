#pragma once
// The rows the accuracy sweeps print: one per (knob value, reference), the same columns for
// every sweep so that one chart script reads them all.
#include <cstdio>
#include <string>

#include "bench/bench_accuracy/accuracy_scene.hpp"
#include "bench/bench_accuracy/image_error.hpp"

namespace helio::bench {

struct SweepRow {
  std::string sweep;   // samples, n_lut, early_term, wire
  std::string series;  // what the chart draws as one line
  double value = 0;    // the knob's value
  std::string ref;     // dense (4000+ samples), lattice (the point's own lattice), emulation_check
  int ref_samples = 0;
  int ref_stride = 1;
  int subdomains = 1;  // slabs along each ray
  bool emulated = false;
  KernelResult kernel;
  ImageError error;
};

// Writes the header on open; every row is flushed, so a cut run keeps what it measured.
class SweepCsv {
 public:
  explicit SweepCsv(const std::string& path);
  ~SweepCsv();
  SweepCsv(const SweepCsv&) = delete;
  SweepCsv& operator=(const SweepCsv&) = delete;
  void write(const AccuracyScene& scene, const SweepRow& row);

 private:
  std::FILE* f_ = nullptr;
};

}  // namespace helio::bench

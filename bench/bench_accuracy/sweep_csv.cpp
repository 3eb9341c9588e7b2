#include "bench/bench_accuracy/sweep_csv.hpp"

#include <stdexcept>

namespace helio::bench {

SweepCsv::SweepCsv(const std::string& path) : f_(std::fopen(path.c_str(), "w")) {
  if (!f_) throw std::runtime_error("cannot write " + path);
  std::fprintf(f_,
               "sweep,series,value,image,field,tf,colormap,samples,step_size,n_lut,early_term,wire,skip_empty,"
               "subdomains,emulated,ms,composite_ms,wire_bytes,mean_alpha,ref,ref_samples,ref_stride,rmse_lsb,"
               "max_lsb,px_over_1,px_compared,px_flagged\n");
}

SweepCsv::~SweepCsv() {
  if (f_) std::fclose(f_);
}

void SweepCsv::write(const AccuracyScene& sc, const SweepRow& r) {
  std::fprintf(f_, "%s,%s,%.6g,%d,%s,%s,%s,%d,%.6g,%d,%.6g,%s,%d,%d,%d,%.3f,%.3f,%zu,%.5f,%s,%d,%d,%.4f,%d,%lld,%lld,%lld\n",
               r.sweep.c_str(), r.series.c_str(), r.value, sc.size, sc.field->name.c_str(), sc.tf.name.c_str(),
               sc.tf.colormap.c_str(), sc.samples, sc.step_size, sc.n_lut, sc.early_term_alpha,
               sc.wire == WireFormat::rgba8 ? "rgba8" : "rgba16f", sc.skip_empty ? 1 : 0, r.subdomains,
               r.emulated ? 1 : 0, r.kernel.render_ms, r.kernel.composite_ms, r.kernel.wire_bytes,
               r.kernel.mean_alpha, r.ref.c_str(), r.ref_samples, r.ref_stride, r.error.rmse_lsb, r.error.max_lsb,
               static_cast<long long>(r.error.px_over_1), static_cast<long long>(r.error.px_compared),
               static_cast<long long>(r.error.px_flagged));
  std::fflush(f_);
}

}  // namespace helio::bench

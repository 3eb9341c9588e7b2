#include "sim_side/render/preintegration_cache.hpp"

#include <algorithm>
#include <string>

namespace helio {

void PreintegrationArgs::set_args(cl::Kernel& kernel, cl_uint first, const cl::Buffer& unused) const {
  kernel.setArg(first, table ? *table : unused);
  kernel.setArg(first + 1, lut ? *lut : unused);
  kernel.setArg(first + 2, interval_log ? *interval_log : unused);
}

PreintegrationArgs PreintegrationCache::bind(OpenClRuntime& rt, std::span<const Rgba> reference_lut, double ds,
                                             const Box& domain) {
  const double ds0 = reference_step(box_diagonal(domain));
  const double ds_over_ds0 = ds / ds0;
  const std::vector<Rgba> lut = preintegration_lut(reference_lut);
  auto hit = std::find_if(tables_.begin(), tables_.end(),
                          [&](const PreintegratedTf& t) { return t.ds_over_ds0 == ds_over_ds0 && t.lut == lut; });
  if (hit == tables_.end()) {
    constexpr std::size_t kKept = 8;
    on_device_ = nullptr;  // the vector moves its elements
    if (tables_.size() == kKept) tables_.erase(tables_.begin());
    tables_.push_back(build_preintegrated_tf(reference_lut, ds_over_ds0));
    hit = tables_.end() - 1;
  }
  if (on_device_ != &*hit) {
    upload(rt, table_, hit->table);
    upload(rt, lut_, hit->lut);
    upload(rt, interval_log_, hit->interval_log);
    on_device_ = &*hit;
  }
  return {&table_.buffer, &lut_.buffer, &interval_log_.buffer, static_cast<float>(1.0 / ds0)};
}

MarchBuilds::MarchBuilds(OpenClRuntime& rt, const char* program, const char* kernel)
    : rt_(&rt), program_(program), kernel_(kernel) {
  builds_[0] = cl::Kernel(rt.program(program, exact_division_options(rt.device)), kernel);
}

cl::Kernel& MarchBuilds::get(bool preintegrate, bool shade, bool walk) {
  shade = shade && !preintegrate;
  walk = walk && !preintegrate;  // pre-integrated builds always walk
  std::optional<cl::Kernel>& build = builds_[(preintegrate ? 1 : 0) | (shade ? 2 : 0) | (walk ? 4 : 0)];
  if (!build) {
    std::string options = exact_division_options(rt_->device);
    if (preintegrate) options += " -DHELIO_PREINTEGRATE=1";
    if (shade) options += " -DHELIO_SHADE=1";
    if (walk) options += " -DHELIO_BRICK_WALK=1";
    build = cl::Kernel(rt_->program(program_, options), kernel_);
  }
  return *build;
}

}  // namespace helio

#include "sim_side/fieldlines/frame_fieldlines.hpp"

#include <cstdio>


namespace helio {
namespace {

void note_lines(const FrameLines& l, const FieldLinesConfig& c, std::vector<std::string>& notes) {
  if (l.lattice.capped) {
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "render.fieldlines.seed_max: seed_px %g asks for %lld seeds, more than seed_max = %d; the seeds "
                  "are spaced wider, %lld of them",
                  c.seed_px, static_cast<long long>(l.lattice.requested_count), c.seed_max,
                  static_cast<long long>(l.lattice.count()));
    notes.push_back(buf);
  }
  if (l.set.point_budget_hit)
    notes.push_back("field lines: the point budget (" + std::to_string(kMaxLinePoints) + ") was reached; " +
                    std::to_string(l.set.lines.size()) + " lines traced, the remaining seeds are not");
}

}  // namespace

bool prepare_fieldline_inputs(const FieldLinesConfig& config, FieldSource& source, const HaloExchange& halo,
                              const MetricGeometry& grid, MPI_Comm comm, bool with_strength, FieldLineInputs& out,
                              std::string* error) {
  std::vector<CellBox> local;
  for (int idx : halo.local_indices()) local.push_back(halo.boxes()[static_cast<std::size_t>(idx)]);
  // One pass over the source for both: three component fetches per block, not six.
  out.strength.clear();
  const CoarseBuild cb =
      build_coarse_field(source, config.field, grid, config.bin, local, comm, with_strength ? &out.strength : nullptr);
  if (!cb.field) {
    if (error) *error = cb.error;
    return false;
  }
  out.coarse = cb.field;
  if (with_strength) halo.fill(out.strength);  // collective; every rank is here (the build agreed on success)
  return true;
}

FieldLineFrame build_volume_fieldlines(const CoarseField& coarse, const MetricGeometry& grid, const Box& region,
                                       double pixel_world, const FieldLinesConfig& config, int n_lut) {
  FieldLineFrame f;
  f.volume_lines = trace_volume_lines(coarse, grid, region, pixel_world, config);
  const auto range = line_color_range(config, f.volume_lines.set);
  f.color_min = range.first;
  f.color_max = range.second;
  if (!f.volume_lines.set.lines.empty()) {
    f.data_min = f.volume_lines.set.strength_min;
    f.data_max = f.volume_lines.set.strength_max;
  }
  f.style = make_line_style(config, f.color_min, f.color_max, n_lut, &f.error);
  note_lines(f.volume_lines, config, f.notes);
  return f;
}

FieldLineFrame build_slice_fieldlines(const CoarseField& coarse, const MetricGeometry& grid, const SliceView& view,
                                      const Box& region, const FieldLinesConfig& config, int n_lut) {
  FieldLineFrame f;
  f.slice = build_slice_lines(coarse, grid, view, region, config, n_lut);
  f.color_min = f.slice.color_min;
  f.color_max = f.slice.color_max;
  f.data_min = f.slice.data_min;
  f.data_max = f.slice.data_max;
  f.style = f.slice.overlay.style;
  f.error = f.slice.error;
  if (f.slice.overlay.kind == SliceLineKind::segments) note_lines(f.slice.lines, config, f.notes);
  return f;
}

void recolor_fieldlines(FieldLineFrame& f, const FieldLinesConfig& config, double color_min, double color_max,
                        int n_lut) {
  f.color_min = f.slice.color_min = color_min;
  f.color_max = f.slice.color_max = color_max;
  std::string error;
  f.style = make_line_style(config, color_min, color_max, n_lut, &error);
  f.slice.overlay.style = f.style;
  if (f.error.empty()) f.error = error;
}

std::optional<SceneConfig> fieldline_colorbar_scene(const SceneConfig& scene, const FieldLinesConfig& config,
                                                    double color_min, double color_max) {
  if (config.color) return std::nullopt;
  SceneConfig s = scene;
  s.colormap = config.colormap;
  s.min = color_min;
  s.max = color_max;
  s.log = config.log;
  return s;
}

}  // namespace helio

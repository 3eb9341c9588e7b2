#include "sim_side/fieldlines/slice_lines_frame.hpp"

#include <algorithm>
#include <cmath>

#include "sim_side/color/colormap.hpp"
#include "sim_side/render/transfer_function.hpp"

namespace helio {

SliceLinesFrame build_slice_lines(const CoarseField& field, const MetricGeometry& grid, const SliceView& view,
                                  const Box& region, const FieldLinesConfig& config, int n_lut) {
  SliceLinesFrame out;
  const bool meridional = view.kind == SliceKind::meridional || view.kind == SliceKind::meridional_dome;
  if (meridional) {
    out.lines = trace_meridional_lines(field, grid, view, region, config);
    out.overlay.kind = SliceLineKind::segments;
    out.overlay.segments = meridional_pixel_segments(out.lines.set.lines, view);
    const auto range = line_color_range(config, out.lines.set);
    out.color_min = range.first;
    out.color_max = range.second;
    if (!out.lines.set.lines.empty()) {
      out.data_min = out.lines.set.strength_min;
      out.data_max = out.lines.set.strength_max;
    }
  } else {
    auto flux = std::make_shared<FluxFunction>(flux_function(field, grid, config.levels));
    out.overlay.kind = SliceLineKind::contours;
    out.overlay.flux = flux.get();
    out.flux = std::move(flux);
    LineSet nodes;  // the coarse |B| range stands in for the lines' range
    bool any = false;
    for (std::int64_t c = 0; c < field.grid.cells(); ++c) {
      const float* v = field.values.data() + 3 * c;
      const float m = std::sqrt(v[0] * v[0] + v[1] * v[1]);
      if (!std::isfinite(m)) continue;
      nodes.strength_min = any ? std::min(nodes.strength_min, m) : m;
      nodes.strength_max = any ? std::max(nodes.strength_max, m) : m;
      any = true;
    }
    const auto range = line_color_range(config, nodes);
    out.color_min = range.first;
    out.color_max = range.second;
    if (any && out.flux->levels > 0) {
      out.data_min = nodes.strength_min;
      out.data_max = nodes.strength_max;
    }
  }
  out.overlay.style = make_line_style(config, out.color_min, out.color_max, n_lut, &out.error);
  return out;
}

}  // namespace helio

#pragma once
// Field lines in the Renderer's frame cycle, in two halves:
//  - on the time step (collective, once per due frame and only when some scene draws lines):
//    the coarse replicated field and, when a scene needs it, the fine strength |field|;
//  - on the background thread (local, once per cycle, shared by the frame's scenes): the
//    geometry for the frame's view (traced tubes, contours or streamlines), its colour range
//    and style, and the scene each colorbar describes.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim_side/field/block.hpp"
#include "sim_side/geometry/camera.hpp"
#include "sim_side/fieldlines/coarse_field.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/field/field_source.hpp"
#include "sim_side/fieldlines/fieldline_geometry.hpp"
#include "sim_side/field/halo_exchange.hpp"
#include "sim_side/fieldlines/line_style.hpp"
#include "sim_side/fieldlines/slice_lines_frame.hpp"

namespace helio {

struct FieldLineInputs {
  std::shared_ptr<const CoarseField> coarse;
  std::vector<ScalarBlock> strength;  // fine |field| per local block, ghosts filled (may be empty)
};

// Collective over comm (the halo's communicator): the coarse field of config.field and, when
// `with_strength`, the fine strength. False on every rank (with `error`) when a source cannot
// provide the components.
bool prepare_fieldline_inputs(const FieldLinesConfig& config, FieldSource& source, const HaloExchange& halo,
                              const MetricGeometry& grid, MPI_Comm comm, bool with_strength, FieldLineInputs& out,
                              std::string* error);

// What one frame draws, built from the inputs and the frame's view.
struct FieldLineFrame {
  FrameLines volume_lines;        // 3D: traced tubes (world)
  SliceLinesFrame slice;          // 2D: contours or streamlines, with style
  LineStyle style;                // 3D style (2D: slice.overlay.style)
  double color_min = 0.0, color_max = 1.0;
  // What the lines' strength spans (lo > hi: no lines, or none finite), before the stand-in
  // range a uniform or empty set gets: what an automatic range's policy may take as data.
  double data_min = 1.0, data_max = 0.0;
  std::vector<std::string> notes;  // one-time log lines (seed cap, point budget), may be empty
  std::string error;
};

// 3D: `pixel_world` as for trace_volume_lines (the orthographic, perspective or dome camera's).
FieldLineFrame build_volume_fieldlines(const CoarseField& coarse, const MetricGeometry& grid, const Box& region,
                                       double pixel_world, const FieldLinesConfig& config, int n_lut);
FieldLineFrame build_slice_fieldlines(const CoarseField& coarse, const MetricGeometry& grid, const SliceView& view,
                                      const Box& region, const FieldLinesConfig& config, int n_lut);

// The frame's lines coloured over [color_min, color_max] instead of the range they were built
// with (an automatic range's policy, frame/auto_range.hpp, may hold a wider or earlier one).
void recolor_fieldlines(FieldLineFrame& frame, const FieldLinesConfig& config, double color_min, double color_max,
                        int n_lut);

// The scene a field = "fieldlines" frame's colorbar describes: |field| over the frame's colour
// range in the line colormap. None (no colorbar) for monochrome lines.
std::optional<SceneConfig> fieldline_colorbar_scene(const SceneConfig& scene, const FieldLinesConfig& config,
                                                    double color_min, double color_max);

}  // namespace helio

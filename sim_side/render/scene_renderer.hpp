#pragma once
// One interface for the three ways a scene becomes tiles: the volume ray-march (orthographic
// and perspective cameras), the 3D dome march (fragments merged by depth) and the 2D slice
// rasterizer. The Renderer picks one when the run starts, from the frame kind, and every scene
// of the run goes through it; it never asks which one it holds.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "proto/tile.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/field/block.hpp"
#include "sim_side/fieldlines/frame_fieldlines.hpp"
#include "sim_side/frame/frame_setup.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"
#include "sim_side/render/transfer_function.hpp"

namespace helio {

// One scene's frame on this rank.
struct SceneInput {
  const FrameSetup& frame;
  std::span<const ScalarBlock* const> blocks;  // the scene's scalar per local block (ghosts filled)
  std::span<const Rgba> lut;                   // the scene's LUT (3D: at the reference step)
  const ValueNormalization& norm;
  WireFormat wire = WireFormat::rgba8;
  std::span<const std::uint32_t> order;        // each block's place in the visibility order
  // Field lines, when the scene draws them: the frame's line geometry (build_lines) and the
  // fine |field| per block for lines coloured by it.
  const FieldLineFrame* lines = nullptr;
  std::span<const ScalarBlock* const> strength{};
  bool lines_only = false;  // the lines alone: the blocks' scalar is not drawn
  double tube_px = 1.0;     // 3D tube radius in pixels
};

struct SceneOutput {
  std::vector<proto::Tile> tiles;  // one per block, in the order of `blocks`
  std::uint64_t non_finite = 0;    // NaN / Inf values met (drawn transparent)
};

class SceneRenderer {
 public:
  virtual ~SceneRenderer() = default;
  // Whether this kind of frame draws field lines, and the frame's line geometry for it (built
  // once per frame and shared by its scenes).
  virtual bool draws_lines() const = 0;
  virtual FieldLineFrame build_lines(const FrameSetup& frame, const CoarseField& coarse,
                                     const FieldLinesConfig& config, int n_lut) const = 0;
  // Throws on bad input (naming the key where one is at fault) and on OpenCL failures.
  virtual SceneOutput render(const SceneInput& in) = 0;
  // Bytes of device memory kept between frames.
  virtual std::size_t device_bytes() const = 0;
};

// The renderer for frames of `kind` (a mode that renders); builds its kernels (cached by the
// runtime). Throws OpenClError.
std::unique_ptr<SceneRenderer> make_scene_renderer(const FrameKind& kind, OpenClRuntime& runtime);

}  // namespace helio

#pragma once
// The root's last steps on a reduced frame: the region over the background, the region placed
// at its offset in the (possibly larger) canvas, the overlay drawn in canvas pixels, and the
// PNG text chunks that describe the frame.
#include <cstdint>
#include <string>
#include <vector>

#include "compositor/float_tile.hpp"
#include "compositor/font.hpp"
#include "compositor/image.hpp"
#include "compositor/png_writer.hpp"
#include "proto/messages.hpp"

namespace helio {

// Canvas-sized frame: background everywhere, the composite over the background inside the
// region, then `overlay` (may be null). An invalid overlay draws nothing and its message is
// returned in `overlay_error`.
RgbImage compose_frame(const FloatTile& composite, const proto::SessionBegin& session,
                       const proto::DisplayList* overlay, Font& font, std::string* overlay_error);

// Text chunks: time, cycle, field, min, max, log, colormap (and label, simulation, software);
// for an incomplete frame also `incomplete = missing sim ranks: 3, 5`, with "; missing
// overlay" appended (or alone) when the overlay never came. min and max are `overlay`'s (the
// range the frame's colours map, automatic ranges included), the session's without one.
std::vector<PngText> frame_text(const proto::SessionBegin& session, std::uint32_t scene,
                                std::uint64_t cycle, double sim_time,
                                const std::vector<std::uint32_t>& missing_ranks, bool missing_overlay = false,
                                const proto::FrameOverlay* overlay = nullptr);

// The `incomplete` text ("" for a complete frame).
std::string incomplete_note(const std::vector<std::uint32_t>& missing_ranks, bool missing_overlay);

// Ascending ranks as a short list with runs joined: "3, 5-9, 12" ("" for none). Very long
// lists stop after 64 entries with "... (N ranks)", so a mass failure cannot bloat a PNG.
std::string rank_list(const std::vector<std::uint32_t>& ranks);

}  // namespace helio

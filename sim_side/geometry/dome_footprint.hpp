#pragma once
// Which pixels of a dome frame can see a box: a conservative pixel rectangle, so a rank only
// marches (and sends) the part of the disk its block can show.
//
// The box is enclosed in the cone of directions from the eye around the direction to its
// centre, whose half-angle alpha is the widest angle to a corner (for alpha < 90 degrees the
// cone is convex, so holding the corners it holds the whole box). A direction in that cone has
// a zenith angle within theta_c +- alpha and, when the cone holds neither the zenith nor the
// nadir, an azimuth within phi_c +- asin(sin alpha / sin theta_c). That annular sector of the
// disk (zenith angle q * fov / 2 at disk radius q) has an exact bounding rectangle, widened by
// a pixel for float rounding in the kernel.
// Special cases: the whole frame when the eye lies in the (closed) box or the cone is not
// narrower than a hemisphere; the centred square of the outer radius when the cone wraps
// around the zenith or the nadir; nothing when the box lies beyond the clip radius or wholly
// outside the field of view.
#include "proto/tile.hpp"
#include "sim_side/geometry/box.hpp"
#include "sim_side/geometry/dome_camera.hpp"

namespace helio {

proto::PixelBox dome_footprint(const DomeCamera& cam, const Box& box);

}  // namespace helio

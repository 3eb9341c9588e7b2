#pragma once
// The fine-grid strength field lines are coloured by: |field| over its first `dim`
// physical-basis components, i.e. all three in 3D and the in-plane part in 2D (|B_pol| =
// sqrt(B_r^2 + B_theta^2) on a meridional slice, sqrt(B_x^2 + B_y^2) = |grad psi| on a flat
// one), per local block with the ghost layer filled. Tracing uses the coarse field; this keeps
// the colour true to the field's real strength where each rank draws.
#include <string>
#include <vector>

#include "sim_side/field/field_source.hpp"
#include "sim_side/field/halo_exchange.hpp"

namespace helio {

// Collective over the halo's communicator, like prepare_scalar; false (on every rank) when
// some rank's source cannot provide the components.
bool prepare_line_strength(VectorField field, FieldSource& source, const HaloExchange& halo, int dim,
                           std::vector<ScalarBlock>& out, std::string* error);

}  // namespace helio

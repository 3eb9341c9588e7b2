#pragma once
// What a simulation implements so heliograph can ask it for fields. heliograph asks only for
// what a due scene needs, one scalar at a time, into its own staging buffer (the view's
// active cells; the ghost layer is heliograph's job). Components are physical-basis values.
// Every request's buffer starts at zero, so a source may sum into it (over species, say); a
// cell it leaves alone stays 0.
#include "sim_side/field/block.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/config/field_request.hpp"

namespace helio {

class FieldSource {
 public:
  virtual ~FieldSource() = default;

  // A particle moment on out.box: N, Nppc, Rho, Charge, one T component (request.index[0..1]),
  // or one V component (request.index[0]), summed over request.species (empty = all massive
  // species). Never asked for Vmag: heliograph builds it from V1..V3. Return false when the
  // source cannot provide it; the scene is then skipped with a warning.
  virtual bool moment(const FieldRequest& request, const BlockView& out) = 0;

  // Component 1..3 of a physical-basis vector field on out.box (GR: the E slot holds D).
  virtual bool vector_component(VectorField field, int component, const BlockView& out) = 0;
};

}  // namespace helio

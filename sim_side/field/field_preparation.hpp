#pragma once
// Turns a scene's FieldRequest into one scalar per local block, ghosts filled: asks the
// FieldSource for exactly what is needed and reduces vectors to a component or magnitude.
#include <string>
#include <vector>

#include "sim_side/field/field_source.hpp"
#include "sim_side/field/halo_exchange.hpp"

namespace helio {

// Fills `out` (resized to one block per local box of `halo`) with the scalar for `request`.
// Collective over the halo's communicator. Returns false with `error` set when the source
// cannot provide it; every rank must then skip the scene (the caller agrees on that over MPI).
// `spare` (optional): buffers of earlier frames to build the blocks on, taken from its back,
// so that a frame does not allocate its blocks anew (a large block's fresh pages cost a
// fault each). Each must be all zeros, as a new block is, so that a source sees the same
// buffer either way and the step does not pay for zeroing (the renderer zeroes them on its
// background thread). A magnitude's scratch buffer goes back onto it, all zeros again.
// `ghosts_later` (optional): only the halo's MPI half runs here, its values land there, and
// the caller fills the ghosts with halo.apply() before the blocks are read (the renderer
// does so on its background thread, so the step pays only for the exchange).
bool prepare_scalar(const FieldRequest& request, FieldSource& source, const HaloExchange& halo, int dim,
                    std::vector<ScalarBlock>& out, std::string* error,
                    std::vector<std::vector<float>>* spare = nullptr,
                    HaloExchange::Received* ghosts_later = nullptr);

}  // namespace helio

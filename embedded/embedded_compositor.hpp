#pragma once
// The embedded compositor: the same compositor loop as helio-compositor, run as a thread of
// simulation rank 0, so a small run is one command. Every simulation rank sends to it over
// ipc:// (the run must fit on one node); nothing is written to a contact file.
//
//   helio::RendererOptions opt = helio::with_embedded_compositor();
//   helio::Renderer r(config, boxes, comm, opt);
//
// With these options the Renderer starts it when [render.compositor] asks for the embedded
// mode, which is the default when no endpoint is configured anywhere.
#include <mpi.h>

#include <memory>

#include "sim_side/config/config.hpp"
#include "sim_side/renderer.hpp"

namespace helio {

// Collective over `comm`. Returns the sink every rank sends through, or null (with the reason
// in *error) when the embedded compositor cannot run (ranks on several nodes, a bad folder).
std::shared_ptr<MessageSink> start_embedded_compositor(const Config& config, MPI_Comm comm, std::string* error);

// RendererOptions whose embedded factory is start_embedded_compositor.
RendererOptions with_embedded_compositor(RendererOptions base = {});

}  // namespace helio

#pragma once
// heliograph in Entity's engine (integrations/entity/entity.patch includes this header into
// src/engines/engine.hpp): the renderer built after the initial conditions, asked at every
// step, finished after the loop. The [render] (or Entity's [output.render]) table is read
// from Entity's own input file. Rendering never stops the simulation: a configuration with
// errors is reported and leaves the run without rendering.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "embedded/embedded_compositor.hpp"
#include "entity_source.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/renderer.hpp"

namespace helio_entity {

  template <ntt::SimEngine::type S, class M>
  class EntityRenderer {
    std::unique_ptr<helio::Renderer>     m_renderer;
    std::unique_ptr<EntitySource<S, M>>  m_source;
    std::vector<helio::CellBox>          m_boxes;
    int                                  m_rank = 0;
    double                               m_render_ms = 0.0;  // wall time the step spent in render()

  public:
    // Collective. params: Entity's; the input file's path is "simulation.input_file".
    void init(const ntt::SimulationParams& params, ntt::Metadomain<S, M>& md) {
      MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
      const std::string input = params.template get<std::string>("simulation.input_file");
      helio::LoadResult cfg   = helio::load_config_file(input);
      if (m_rank == 0) {
        for (const auto& d : cfg.diagnostics) {
          std::fprintf(stderr, "%s\n", helio::format(d, input).c_str());
        }
      }
      if (not cfg.ok()) {
        if (m_rank == 0) {
          std::fprintf(stderr, "heliograph: %s has errors (above): the run goes on without rendering\n", input.c_str());
        }
        return;
      }
      if (not cfg.config.render.enable) {
        return;
      }
      // heliograph's [grid] is Entity's own table: the same cells.
      const auto  global = md.mesh().n_active();
      const auto& res    = cfg.config.simulation.grid.resolution;
      bool        same   = res.size() == global.size();
      for (std::size_t a = 0; same and a < global.size(); ++a) {
        same = static_cast<std::int64_t>(global[a]) == res[a];
      }
      if (not same) {
        if (m_rank == 0) {
          std::fprintf(stderr, "heliograph: [grid] resolution differs from Entity's mesh: no rendering\n");
        }
        return;
      }
      m_boxes    = local_boxes(md);
      m_renderer = std::make_unique<helio::Renderer>(cfg.config, m_boxes, MPI_COMM_WORLD,
                                                     helio::with_embedded_compositor());
      m_source   = std::make_unique<EntitySource<S, M>>(params, md);
    }

    // After `time += dt; ++step`: decided on the step just finished, labelled with `step`,
    // as Metadomain::Write labels its output. Collective.
    void step(ntt::Metadomain<S, M>& md, timestep_t step, simtime_t time, real_t dt) {
      if (not m_renderer) {
        return;
      }
      if (not m_renderer->due(step - 1, time - dt)) {
        return;
      }
      // Blocks that moved since the last frame (Entity 1.5's load balancing) are handed over
      // first; checked only on render steps, so other steps pay no reduction.
      auto boxes   = local_boxes(md);
      int  changed = boxes != m_boxes ? 1 : 0;
      MPI_Allreduce(MPI_IN_PLACE, &changed, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
      if (changed) {
        m_renderer->relayout(boxes);
        m_boxes = std::move(boxes);
      }
      const auto t0 = std::chrono::steady_clock::now();
      m_source->begin_frame();
      m_renderer->render(step, time, *m_source);
      m_render_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }

    // Collective: drains the background renderer and ends its session.
    void finish() {
      if (not m_renderer) {
        return;
      }
      m_renderer->finish();
      const helio::RendererStats s = m_renderer->stats();
      if (m_rank == 0) {
        auto median = [](std::vector<double> v) {
          if (v.empty()) {
            return 0.0;
          }
          std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
          return v[v.size() / 2];
        };
        std::fprintf(stderr,
                     "heliograph: frames=%llu dropped=%llu calls=%zu blocked_ms_median=%.2f source_ms_median=%.2f "
                     "render_ms_median=%.1f\n",
                     static_cast<unsigned long long>(s.frames_rendered),
                     static_cast<unsigned long long>(s.frames_dropped), s.blocked_ms.size(), median(s.blocked_ms),
                     median(s.source_ms), median(s.render_ms));
      }
    }
  };

} // namespace helio_entity

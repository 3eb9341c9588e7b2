#pragma once
// heliograph's FieldSource for Entity (entity-toolkit/entity 1.4.x): answers heliograph's
// requests with Entity's own kernels, as Metadomain::Write prepares its output fields.
// Header-only: it is compiled inside Entity's build (its Kokkos, real_t, N_GHOSTS), never in
// heliograph's.
//
// - Moments (N, Nppc, Rho, Charge, T^ij, V^i) are deposited by ParticleMoments_kernel into the
//   scratch `bckp` fields, synchronized over the domain's neighbours (SynchronizeFields), and
//   kept for the rest of the render call, so the scenes and components of one frame share
//   them (V1..V3 come from one computation).
// - E (GR: D), B and J are interpolated to cell centres and converted to the orthonormal
//   basis by FieldsToPhys_kernel with ConvertToHat, in SR and GR alike: in GR Entity's
//   transform<U, T> is the orthonormal triad heliograph asks for (Write's ConvertToPhysCntrv
//   only scales by dr and dtheta).
// - What Entity would abort on (a species id out of range, Rho, Charge or SR V of a massless
//   species) is refused before any kernel, from the configuration alone, so every rank
//   refuses alike and no rank leaves the others in a collective synchronization.
#include <Kokkos_Core.hpp>
#include <Kokkos_ScatterView.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include "framework/domain/metadomain.h"
#include "framework/parameters/parameters.h"
#include "kernels/fields_to_phys.hpp"
#include "kernels/particle_moments.hpp"
#include "sim_side/field/field_source.hpp"

namespace helio_entity {

  // Metadomain::Write's ComputeMoments (metadomain_io.cpp, compiled only with output=ON):
  // the species are given, already checked.
  template <ntt::SimEngine::type S, class M, ntt::FldsID::type F>
  void compute_moments(const ntt::SimulationParams&                              params,
                       const ntt::Mesh<M>&                                       mesh,
                       const std::vector<ntt::Particles<M::Dim, M::CoordType>>& prtls,
                       const std::vector<spidx_t>&                               specs,
                       const std::vector<uint8_t>&                               comps,
                       ndfield_t<M::Dim, 6>&                                     buffer,
                       idx_t                                                     slot) {
    auto       scatter       = Kokkos::Experimental::create_scatter_view(buffer);
    const auto use_weights   = params.template get<bool>("particles.use_weights");
    const auto inv_n0        = ONE / params.template get<real_t>("scales.n0");
    const auto smooth_order  = params.template get<unsigned short>("output.fields.smoothing.order");
    const auto smooth_method = ntt::OutputSmoothingType::from_string(
      params.template get<std::string>("output.fields.smoothing.method"));
    for (const auto sp : specs) {
      const auto& p = prtls[sp - 1];
      Kokkos::parallel_for("HelioMoments",
                           p.rangeActiveParticles(),
                           kernel::ParticleMoments_kernel<S, M, F, 6>(comps,
                                                                      scatter,
                                                                      slot,
                                                                      p,
                                                                      use_weights,
                                                                      mesh.metric,
                                                                      mesh.flds_bc(),
                                                                      mesh.n_active(in::x2),
                                                                      inv_n0,
                                                                      smooth_order,
                                                                      smooth_method));
    }
    Kokkos::Experimental::contribute(buffer, scatter);
  }

  // In place, at cell centres: contravariant components (c1, c2, c3) of a GR 4-velocity to
  // the orthonormal triad.
  template <class M, int N>
  struct CntrvToHatAtCentres {
    ndfield_t<M::Dim, N> F;
    uint8_t              c1, c2, c3;
    M                    metric;

    Inline void operator()(cellidx_t i1, cellidx_t i2) const {
      if constexpr (M::Dim == Dim::_2D) {
        const coord_t<Dim::_2D> x { COORD(i1) + HALF, COORD(i2) + HALF };
        vec_t<Dim::_3D>         u { ZERO };
        metric.template transform<Idx::U, Idx::T>(x, { F(i1, i2, c1), F(i1, i2, c2), F(i1, i2, c3) }, u);
        F(i1, i2, c1) = u[0];
        F(i1, i2, c2) = u[1];
        F(i1, i2, c3) = u[2];
      }
    }

    Inline void operator()(cellidx_t i1, cellidx_t i2, cellidx_t i3) const {
      if constexpr (M::Dim == Dim::_3D) {
        const coord_t<Dim::_3D> x { COORD(i1) + HALF, COORD(i2) + HALF, COORD(i3) + HALF };
        vec_t<Dim::_3D>         u { ZERO };
        metric.template transform<Idx::U, Idx::T>(x,
                                                  { F(i1, i2, i3, c1), F(i1, i2, i3, c2), F(i1, i2, i3, c3) },
                                                  u);
        F(i1, i2, i3, c1) = u[0];
        F(i1, i2, i3, c2) = u[1];
        F(i1, i2, i3, c3) = u[2];
      }
    }
  };

  // This rank's blocks in global cell indices (axes the grid lacks: lo 0, n 1).
  template <ntt::SimEngine::type S, class M>
  auto local_boxes(ntt::Metadomain<S, M>& md) -> std::vector<helio::CellBox> {
    std::vector<helio::CellBox> boxes;
    for (const auto idx : md.l_subdomain_indices()) {
      const auto&    dom = *md.subdomain_ptr(idx);
      const auto     off = dom.offset_ncells();
      const auto     n   = dom.mesh.n_active();
      helio::CellBox b;
      for (unsigned a = 0; a < static_cast<unsigned>(M::Dim); ++a) {
        b.lo[a] = static_cast<std::int64_t>(off[a]);
        b.n[a]  = static_cast<std::int64_t>(n[a]);
      }
      boxes.push_back(b);
    }
    return boxes;
  }

  template <ntt::SimEngine::type S, class M>
  class EntitySource final : public helio::FieldSource {
    static constexpr auto D = M::Dim;
    using Comps             = std::vector<std::vector<float>>;  // per component, active cells, x1 fastest

    struct Key {
      helio::Quantity    q;
      std::array<int, 2> idx;
      std::vector<int>   species;

      auto operator<(const Key& o) const -> bool {
        return std::tie(q, idx, species) < std::tie(o.q, o.idx, o.species);
      }
    };

    const ntt::SimulationParams& m_params;
    ntt::Metadomain<S, M>&       m_md;
    std::map<Key, Comps>         m_moments;
    std::map<int, Comps>         m_vectors;

    auto dom() -> ntt::Domain<S, M>& {
      return *m_md.subdomain_ptr(m_md.l_subdomain_indices()[0]);
    }

    // bckp(..., c0 .. c0 + nc - 1) over the active cells, to the host.
    auto pull(ntt::Domain<S, M>& d, uint8_t c0, uint8_t nc) -> Comps {
      Kokkos::fence();
      auto              h  = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace {}, d.fields.bckp);
      const auto        n  = d.mesh.n_active();
      const std::size_t n1 = n[0], n2 = (D > 1) ? n[1] : 1, n3 = (D > 2) ? n[2] : 1, G = N_GHOSTS;
      Comps             out(nc, std::vector<float>(n1 * n2 * n3));
      for (uint8_t c = 0; c < nc; ++c) {
        auto& o = out[c];
        for (std::size_t k = 0; k < n3; ++k)
          for (std::size_t j = 0; j < n2; ++j)
            for (std::size_t i = 0; i < n1; ++i) {
              real_t v;
              if constexpr (D == Dim::_1D) {
                v = h(i + G, c0 + c);
              } else if constexpr (D == Dim::_2D) {
                v = h(i + G, j + G, c0 + c);
              } else {
                v = h(i + G, j + G, k + G, c0 + c);
              }
              o[i + n1 * (j + n2 * k)] = static_cast<float>(v);
            }
      }
      return out;
    }

    // Values of the domain's active cells into heliograph's view of (a part of) them.
    auto scatter(const std::vector<float>& v, const helio::BlockView& out) -> bool {
      auto&                        d   = dom();
      const auto                   off = d.offset_ncells();
      const auto                   n   = d.mesh.n_active();
      std::array<std::int64_t, 3> lo { 0, 0, 0 }, nn { 1, 1, 1 };
      for (unsigned a = 0; a < static_cast<unsigned>(D); ++a) {
        lo[a] = out.box.lo[a] - static_cast<std::int64_t>(off[a]);
        nn[a] = static_cast<std::int64_t>(n[a]);
        if (lo[a] < 0 or lo[a] + out.box.n[a] > nn[a]) {
          return false;  // not this domain's block
        }
      }
      for (std::int64_t k = 0; k < out.box.n[2]; ++k)
        for (std::int64_t j = 0; j < out.box.n[1]; ++j)
          for (std::int64_t i = 0; i < out.box.n[0]; ++i)
            out.at(i, j, k) = v[static_cast<std::size_t>((lo[0] + i) + nn[0] * ((lo[1] + j) + nn[1] * (lo[2] + k)))];
      return true;
    }

    // The species a moment sums over, or false for what Entity would abort on (decided
    // from the configuration only: the same on every rank).
    auto species_for(const helio::FieldRequest& r, std::vector<spidx_t>& specs) -> bool {
      using Q        = helio::Quantity;
      const auto& sp = dom().species;
      if (r.species.empty()) {
        for (const auto& s : sp) {
          if (s.mass() > 0) {
            specs.push_back(s.index());
          }
        }
      }
      for (const int id : r.species) {
        if (id < 1 or id > static_cast<int>(sp.size())) {
          return false;
        }
        specs.push_back(static_cast<spidx_t>(id));
      }
      std::sort(specs.begin(), specs.end());
      specs.erase(std::unique(specs.begin(), specs.end()), specs.end());
      const bool needs_mass = r.quantity == Q::Rho or r.quantity == Q::Charge or
                              (r.quantity == Q::V and S == ntt::SimEngine::SRPIC);
      for (const auto s : specs) {
        if (needs_mass and sp[s - 1].mass() == 0.0f) {
          return false;
        }
      }
      return true;
    }

    template <ntt::FldsID::type F>
    void run(const std::vector<spidx_t>& specs, std::vector<uint8_t> comps, idx_t slot) {
      if (specs.empty()) {
        return;
      }
      auto& d = dom();
      compute_moments<S, M, F>(m_params, d.mesh, d.species, specs, comps, d.fields.bckp, slot);
    }

  public:
    EntitySource(const ntt::SimulationParams& p, ntt::Metadomain<S, M>& md) : m_params { p }, m_md { md } {}

    // Forgets what the previous render call computed.
    void begin_frame() {
      m_moments.clear();
      m_vectors.clear();
    }

    auto moment(const helio::FieldRequest& r, const helio::BlockView& out) -> bool override {
      using Q = helio::Quantity;
      std::vector<spidx_t> specs;
      if (r.quantity == Q::Vmag or not species_for(r, specs)) {
        return false;
      }
      Key key { r.quantity, { -1, -1 }, std::vector<int>(specs.begin(), specs.end()) };
      if (r.quantity == Q::T) {  // T^ij is symmetric
        key.idx = { std::min(r.index[0], r.index[1]), std::max(r.index[0], r.index[1]) };
      }
      auto it = m_moments.find(key);
      if (it == m_moments.end()) {
        auto& d = dom();
        auto& b = d.fields.bckp;
        Kokkos::deep_copy(b, ZERO);
        Comps c;
        switch (r.quantity) {
          case Q::N: run<ntt::FldsID::N>(specs, {}, 0); break;
          case Q::Nppc: run<ntt::FldsID::Nppc>(specs, {}, 0); break;
          case Q::Rho: run<ntt::FldsID::Rho>(specs, {}, 0); break;
          case Q::Charge: run<ntt::FldsID::Charge>(specs, {}, 0); break;
          case Q::T:
            run<ntt::FldsID::T>(specs, { static_cast<uint8_t>(key.idx[0]), static_cast<uint8_t>(key.idx[1]) }, 0);
            break;
          case Q::V:
            if constexpr (S == ntt::SimEngine::SRPIC) {
              for (uint8_t i = 1; i <= 3; ++i) {
                run<ntt::FldsID::V>(specs, { i }, static_cast<idx_t>(2 + i));
              }
              m_md.SynchronizeFields(d, Comm::Bckp, { 3, 6 });
              run<ntt::FldsID::Rho>(specs, {}, 0);
            } else {
              for (uint8_t i = 0; i <= 3; ++i) {
                run<ntt::FldsID::V>(specs, { i }, static_cast<idx_t>(i));
              }
            }
            break;
          default: return false;
        }
        if (r.quantity != Q::V) {
          m_md.SynchronizeFields(d, Comm::Bckp, { 0, 1 });
          c = pull(d, 0, 1);
        } else if constexpr (S == ntt::SimEngine::SRPIC) {
          m_md.SynchronizeFields(d, Comm::Bckp, { 0, 1 });
          Kokkos::parallel_for("HelioNormV",
                               d.mesh.rangeActiveCells(),
                               kernel::NormalizeVectorByRho_kernel<D, 6>(b, b, 0, 3, 4, 5));
          c = pull(d, 3, 3);  // V1..V3
        } else if constexpr (D != Dim::_1D) {
          m_md.SynchronizeFields(d, Comm::Bckp, { 0, 4 });
          Kokkos::parallel_for("HelioNorm4V",
                               d.mesh.rangeActiveCells(),
                               kernel::Normalize4VelocityByNorm_kernel<D, M, 6>(b, b, 0, 1, 2, 3, d.mesh.metric));
          Kokkos::parallel_for("HelioV2Hat",
                               d.mesh.rangeActiveCells(),
                               CntrvToHatAtCentres<M, 6> { b, 1, 2, 3, d.mesh.metric });
          c = pull(d, 0, 4);  // u^0, u^(1..3)
        }
        it = m_moments.emplace(std::move(key), std::move(c)).first;
      }
      const int comp = (r.quantity != Q::V) ? 0 : (S == ntt::SimEngine::SRPIC) ? r.index[0] - 1 : r.index[0];
      if (comp < 0 or comp >= static_cast<int>(it->second.size())) {
        return false;
      }
      return scatter(it->second[static_cast<std::size_t>(comp)], out);
    }

    auto vector_component(helio::VectorField f, int component, const helio::BlockView& out) -> bool override {
      if (component < 1 or component > 3) {
        return false;
      }
      auto it = m_vectors.find(static_cast<int>(f));
      if (it == m_vectors.end()) {
        auto& d = dom();
        // list_t is a C array: named arrays, as Write passes them.
        list_t<uint8_t, 3> from = { em::ex1, em::ex2, em::ex3 }, to = { 3, 4, 5 };
        PrepareOutputFlags flags = PrepareOutput::InterpToCellCenterFromEdges |
                                        PrepareOutput::ConvertToHat;
        if (f == helio::VectorField::B) {
          from[0] = em::bx1;
          from[1] = em::bx2;
          from[2] = em::bx3;
          flags   = PrepareOutput::InterpToCellCenterFromFaces | PrepareOutput::ConvertToHat;
        }
        if (f == helio::VectorField::J) {
          from[0] = cur::jx1;
          from[1] = cur::jx2;
          from[2] = cur::jx3;
          Kokkos::parallel_for(
            "HelioJ",
            d.mesh.rangeActiveCells(),
            kernel::FieldsToPhys_kernel<M, 3, 6>(d.fields.cur, d.fields.bckp, from, to, flags, d.mesh.metric));
        } else {  // the E slot: em(ex*) holds D in GR
          Kokkos::parallel_for(
            "HelioEB",
            d.mesh.rangeActiveCells(),
            kernel::FieldsToPhys_kernel<M, 6, 6>(d.fields.em, d.fields.bckp, from, to, flags, d.mesh.metric));
        }
        it = m_vectors.emplace(static_cast<int>(f), pull(d, 3, 3)).first;
      }
      return scatter(it->second[static_cast<std::size_t>(component - 1)], out);
    }
  };

} // namespace helio_entity

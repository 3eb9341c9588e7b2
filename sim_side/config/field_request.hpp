#pragma once
// The scene field grammar: a scene's `field` string parsed into a typed request that says
// which moment or vector quantity the FieldSource must provide, and how heliograph reduces
// it to one scalar (component or magnitude).
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace helio {

enum class Engine { srpic, grpic };

enum class Quantity {
  N,          // number density
  Nppc,       // particles per cell
  Rho,        // mass density
  Charge,     // charge density
  T,          // one stress-energy component T^{ij}
  V,          // one bulk-velocity component
  Vmag,       // |V| over the spatial components
  E,          // electric field (GR: the displacement D)
  B,          // magnetic field
  J,          // current density
  FieldLines  // no scalar: the scene draws field lines only
};

struct FieldRequest {
  Quantity quantity = Quantity::N;
  // Component indices in 0..3 (t = 0, x = 1, y = 2, z = 3). T uses both; V, E, B, J use [0].
  // -1 where unused. E/B/J with magnitude = true use none.
  std::array<int, 2> index{-1, -1};
  bool magnitude = false;
  // Species ids from the `_<id>` suffixes (1-based, as the simulation numbers them);
  // empty = all massive species. Only moments take species.
  std::vector<int> species;

  bool is_moment() const;   // N, Nppc, Rho, Charge, T, V, Vmag
  bool is_vector() const;   // E, B, J
  bool operator==(const FieldRequest&) const = default;
};

struct FieldParse {
  std::optional<FieldRequest> request;  // set on success
  std::string error;                    // why the string was rejected, naming the bad part
};

// Parses `field` for the given engine (Vt / V0 exist only with grpic).
FieldParse parse_field(std::string_view field, Engine engine);

// Canonical text of a request ("Txy_1_2", "Bmag", ...), used for logs and PNG metadata.
std::string to_string(const FieldRequest& request);

}  // namespace helio

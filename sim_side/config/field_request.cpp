#include "sim_side/config/field_request.hpp"

#include <algorithm>
#include <charconv>

namespace helio {
namespace {

constexpr std::string_view kForms =
    "N, Nppc, Rho, Charge, T<i><j>, V<i>, Vmag, E/B/J<i>, Emag, Bmag, Jmag or fieldlines";

// Component letter or digit -> index 0..3 (t = 0). -1 when `c` names no component.
int component_index(char c) {
  switch (c) {
    case 't': case '0': return 0;
    case 'x': case '1': return 1;
    case 'y': case '2': return 2;
    case 'z': case '3': return 3;
    default: return -1;
  }
}

constexpr char kComponentLetter[4] = {'t', 'x', 'y', 'z'};

FieldParse fail(std::string message) { return FieldParse{std::nullopt, std::move(message)}; }

std::string quoted(std::string_view s) {
  std::string q(1, '"');
  q.append(s);
  q.push_back('"');
  return q;
}

// The base name (before any `_` suffix) -> request without species, or an error.
FieldParse parse_base(std::string_view base, Engine engine) {
  FieldRequest r;
  auto ok = [&] { return FieldParse{r, {}}; };
  if (base == "N") { r.quantity = Quantity::N; return ok(); }
  if (base == "Nppc") { r.quantity = Quantity::Nppc; return ok(); }
  if (base == "Rho") { r.quantity = Quantity::Rho; return ok(); }
  if (base == "Charge") { r.quantity = Quantity::Charge; return ok(); }
  if (base == "Vmag") { r.quantity = Quantity::Vmag; return ok(); }
  if (base == "fieldlines") { r.quantity = Quantity::FieldLines; return ok(); }

  const char head = base.empty() ? '\0' : base[0];
  const std::string_view rest = base.substr(base.empty() ? 0 : 1);
  if (head == 'T') {
    if (rest.size() != 2 || component_index(rest[0]) < 0 || component_index(rest[1]) < 0)
      return fail(quoted(base) + ": a stress-energy component needs two indices from t, x, y, z "
                  "or 0..3 (e.g. Txx, T0x)");
    r.quantity = Quantity::T;
    r.index = {component_index(rest[0]), component_index(rest[1])};
    return ok();
  }
  if (head == 'V') {
    if (rest.size() != 1 || component_index(rest[0]) < 0)
      return fail(quoted(base) + ": a bulk-velocity component is one of Vx, Vy, Vz (or V1, V2, "
                  "V3), or Vmag for the speed");
    const int i = component_index(rest[0]);
    if (i == 0 && engine != Engine::grpic)
      return fail(quoted(base) + ": the time component of V (u^0) exists only with the GR engine "
                  "(simulation.engine = \"grpic\")");
    r.quantity = Quantity::V;
    r.index = {i, -1};
    return ok();
  }
  if (head == 'E' || head == 'B' || head == 'J') {
    r.quantity = head == 'E' ? Quantity::E : head == 'B' ? Quantity::B : Quantity::J;
    const std::string v(1, head);
    if (rest.empty())
      return fail(quoted(base) + " is a vector, not a scalar: pick a component (" + v + "x, " + v +
                  "1, ...) or the magnitude (" + v + "mag)");
    if (rest == "mag") {
      r.magnitude = true;
      return ok();
    }
    const int i = rest.size() == 1 ? component_index(rest[0]) : -1;
    if (i < 1)
      return fail(quoted(base) + ": a field component is " + v + "x, " + v + "y, " + v +
                  "z (or 1, 2, 3), or " + v + "mag for the magnitude");
    r.index = {i, -1};
    return ok();
  }
  return fail("unknown field " + quoted(base) + "; valid forms: " + std::string(kForms));
}

}  // namespace

bool FieldRequest::is_moment() const {
  switch (quantity) {
    case Quantity::N: case Quantity::Nppc: case Quantity::Rho: case Quantity::Charge:
    case Quantity::T: case Quantity::V: case Quantity::Vmag:
      return true;
    default:
      return false;
  }
}

bool FieldRequest::is_vector() const {
  return quantity == Quantity::E || quantity == Quantity::B || quantity == Quantity::J;
}

FieldParse parse_field(std::string_view field, Engine engine) {
  if (field.empty()) return fail("the field is empty; valid forms: " + std::string(kForms));
  const std::size_t cut = field.find('_');
  FieldParse base = parse_base(field.substr(0, cut), engine);
  if (!base.request || cut == std::string_view::npos) return base;

  FieldRequest r = *base.request;
  if (!r.is_moment())
    return fail(quoted(field) + ": only particle moments (N, Nppc, Rho, Charge, T, V, Vmag) take a "
                "species suffix, not " + quoted(field.substr(0, cut)));
  std::string_view rest = field.substr(cut + 1);
  while (true) {
    const std::size_t next = rest.find('_');
    const std::string_view id = rest.substr(0, next);
    // Digits only: from_chars alone would accept a leading '-'.
    const bool digits = !id.empty() && std::all_of(id.begin(), id.end(), [](char c) {
      return c >= '0' && c <= '9';
    });
    int value = 0;
    const auto [end, ec] = std::from_chars(id.data(), id.data() + id.size(), value);
    if (!digits || ec != std::errc() || end != id.data() + id.size() || value < 1)
      return fail(quoted(field) + ": species id " + quoted(id) +
                  " is not a positive integer (suffixes are _<id>, e.g. N_1 or Txy_1_2)");
    if (std::find(r.species.begin(), r.species.end(), value) != r.species.end())
      return fail(quoted(field) + ": species " + std::to_string(value) + " is listed twice");
    r.species.push_back(value);
    if (next == std::string_view::npos) break;
    rest = rest.substr(next + 1);
  }
  // Canonical order, so that N_2_1 and N_1_2 are the same request.
  std::sort(r.species.begin(), r.species.end());
  return FieldParse{r, {}};
}

std::string to_string(const FieldRequest& r) {
  std::string_view name;
  switch (r.quantity) {
    case Quantity::N: name = "N"; break;
    case Quantity::Nppc: name = "Nppc"; break;
    case Quantity::Rho: name = "Rho"; break;
    case Quantity::Charge: name = "Charge"; break;
    case Quantity::Vmag: name = "Vmag"; break;
    case Quantity::FieldLines: name = "fieldlines"; break;
    case Quantity::T: name = "T"; break;
    case Quantity::V: name = "V"; break;
    case Quantity::E: name = r.magnitude ? "Emag" : "E"; break;
    case Quantity::B: name = r.magnitude ? "Bmag" : "B"; break;
    case Quantity::J: name = r.magnitude ? "Jmag" : "J"; break;
  }
  std::string s(name);
  const int components = r.quantity == Quantity::T ? 2
                         : (r.quantity == Quantity::V || r.is_vector()) && !r.magnitude ? 1
                                                                                        : 0;
  for (int c = 0; c < components; ++c)
    if (r.index[c] >= 0 && r.index[c] <= 3) s.push_back(kComponentLetter[r.index[c]]);
  for (int id : r.species) {
    s.push_back('_');
    s.append(std::to_string(id));
  }
  return s;
}

}  // namespace helio

#include "sim_side/config/toml_value.hpp"

namespace helio {

std::string toml_type_name(const toml::value& v) {
  switch (v.type()) {
    case toml::value_t::boolean: return "bool";
    case toml::value_t::integer: return "integer";
    case toml::value_t::floating: return "float";
    case toml::value_t::string: return "string";
    case toml::value_t::array: return "array";
    case toml::value_t::table: return "table";
    case toml::value_t::offset_datetime:
    case toml::value_t::local_datetime:
    case toml::value_t::local_date:
    case toml::value_t::local_time: return "date/time";
    default: return "nothing";
  }
}

int toml_line(const toml::value& v) { return static_cast<int>(v.location().line()); }

}  // namespace helio

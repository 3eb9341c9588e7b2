#pragma once
// A value read with toml11, described for a message that names what is wrong and where: the
// [render] reader and helio-demo's [demo] reader word their errors alike.
#include <string>
#include <toml.hpp>

namespace helio {

// "bool", "integer", "float", "string", "array", "table", "date/time", or "nothing".
std::string toml_type_name(const toml::value& v);
// The value's line in its file (1-based; 0 when it has none).
int toml_line(const toml::value& v);

}  // namespace helio

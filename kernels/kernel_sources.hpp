#pragma once
#include <string_view>

namespace helio {
// The embedded source of kernels/<name>.cl, or of the shared header kernels/<name> when the
// name ends in ".h"; an empty view when there is none.
std::string_view kernel_source(std::string_view name);
}  // namespace helio

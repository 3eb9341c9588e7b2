#pragma once
// Short tick labels for a set of values that share one precision, trailing zeros dropped:
// enough decimals to tell neighbours apart (each label within 5% of the smallest spacing),
// and up to two more where that makes every label its tick's exact value: {0, 0.375, 0.75,
// 1.125, 1.5} -> "0", "0.375", "0.75", "1.125", "1.5", but thirds -> "0.33", "0.67", and the
// quarters of [1e-4, 1] -> "0", "0.25", "0.5", "0.75", "1".
// Magnitudes from 1e-3 to below 1e5 print as plain decimals where 4 decimals tell the ticks
// apart (so {1e-5, ..., 1} does not), others in exponent form with a
// shared mantissa precision: {0, 5e4, 1e5, 1.5e5} -> "0", "5e+04", "1e+05", "1.5e+05".
#include <string>
#include <vector>

namespace helio {

std::vector<std::string> format_ticks(const std::vector<double>& values);

}  // namespace helio

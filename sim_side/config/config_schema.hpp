#pragma once
// The one table of configuration keys. Each key names its TOML table, where its value lives in
// Config, its type (from that storage), range or choices and meaning. The loader, the unknown-key
// check, to_toml and key_reference all walk this table, so they cannot drift apart.
// Internal to sim_side; free of toml11 so that including it stays cheap.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "sim_side/config/config.hpp"

namespace helio::schema {

// Where a value lives: the configuration being filled, and the scene being read (scene keys).
struct Target {
  Config* config = nullptr;
  SceneConfig* scene = nullptr;
};

template <class T>
using Ref = T& (*)(const Target&);

using Float2 = std::array<double, 2>;
using Float3 = std::array<double, 3>;

// Every storage type a key may have; the alternative decides how the value is read and written.
using AnyRef = std::variant<Ref<bool>, Ref<int>, Ref<std::uint64_t>, Ref<double>, Ref<std::string>,
                            Ref<std::optional<double>>, Ref<Float3>, Ref<std::optional<Float2>>,
                            Ref<std::optional<Float3>>, Ref<std::array<std::string, 3>>,
                            Ref<std::vector<double>>, Ref<std::vector<AlphaPoint>>,
                            Ref<std::vector<std::int64_t>>, Ref<std::vector<Float2>>, Ref<std::vector<AlphaPeak>>,
                            Ref<Engine>, Ref<Metric>, Ref<CameraMode>, Ref<DomeProjection>,
                            Ref<CompositorMode>, Ref<WireFormat>, Ref<VectorField>, Ref<RangePolicy>>;

// Allowed numeric values; applies to a number and to every number inside an array value.
struct Range {
  std::optional<double> lo, hi;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const;
  std::string text() const;  // "> 0", "[1, 16]", "(0, 360]"; empty when unbounded
};

// Validates (and may canonicalize) a string value; returns the error text, empty when valid.
using StringCheck = std::string (*)(std::string& value);

struct Key {
  std::string_view table;  // "render", "render.scene", "grid.metric"
  std::string_view name;
  AnyRef ref;
  std::string_view meaning;
  Range range{};
  std::vector<std::string_view> choices{};  // enum names in enumerator order, or string choices
  std::vector<int> sizes{};                 // allowed array lengths; empty = any
  StringCheck check = nullptr;
  std::string_view default_text{};  // shown instead of the stored default (unset optionals, ...)
  std::string_view range_text{};    // shown instead of the computed range
  bool increasing = false;          // [lo, hi] pairs must have lo < hi
  bool required = false;
  bool (*omit)(const Target&) = nullptr;  // true: to_toml leaves the key out (absence matters)
};

struct Table {
  std::string_view path;  // "render.camera"
  bool array = false;     // [[...]]
  bool checked = false;   // unknown keys in it are reported (the [render] tables)
  std::string_view meaning;
};

// Tables in reference and to_toml order (parents before children).
const std::vector<Table>& tables();
const std::vector<Key>& keys();
std::vector<const Key*> keys_of(std::string_view table);
const Table* find_table(std::string_view path);

// A scene with every default in place; the field-dependent prefix and label stay empty.
SceneConfig default_scene();

// The value as TOML text; nullopt when it is unset (optional keys, empty grid arrays, omit()).
std::optional<std::string> value_text(const Key& key, const Target& target);
std::string type_text(const Key& key);
std::string default_text(const Key& key);
std::string range_text(const Key& key);

// TOML text of a string and of a float (shortest form that reads back to the same double).
std::string toml_string(std::string_view s);
std::string toml_float(double v);

}  // namespace helio::schema

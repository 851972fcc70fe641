// SPDX-License-Identifier: MIT
// The scene-file schema: one declarative line per key (name, type, unit, allowed range or choices,
// required or default, documentation, and the binding into the Scene structs).
//
// Everything the parser checks, every default it fills in, the resolved TOML it writes and the key
// table in docs/scenes.md are generated from this list. To add a key:
//   1. add the field (with its default value) to the struct in scene/scene.hpp (for [fluid] and
//      [solid]: FluidParams / SolidParams, with its range in fluid_ranges / solid_ranges, which
//      validate() checks too);
//   2. add one line to the table's key list in scene/scene_schema.cpp, e.g. (keys:: builders)
//        number<FluidSpec>("density_kg_m3", &FluidSpec::density_kg_m3, "kg/m^3",
//                          fluid_ranges::density_kg_m3, "Reference density rho0 of the fluid.")
//   3. regenerate the table in docs/scenes.md (MPSFSI_UPDATE_DOCS=1 ./unit_scene, see docs/scenes.md).
// Defaults are never written twice: a key that is not `required` takes its default from the
// default-constructed struct. Ranges are never written twice: the [fluid], [solid], [mps] radius
// and [material.NAME] keys take theirs from the parameter headers (fluid_ranges, solid_ranges,
// material_ranges); the other tables' keys have no validate() and keep theirs here.
//
// This header does not include toml++; only scene_parser.cpp does.
#pragma once

#include "core/number_range.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace mpsfsi {

/// The TOML shape a key accepts.
enum class ValueType {
  Boolean,    ///< true / false
  Integer,    ///< TOML integer (no fraction)
  Number,     ///< TOML float or integer, finite
  String,     ///< non-empty string
  Choice,     ///< one string out of a fixed list
  Vector,     ///< array of numbers: `components` of them, or the scene dimension when 0
  PointList,  ///< array of points, each an array of `components` (0: dimension) numbers
  ChoiceList, ///< array of distinct strings, each one of a fixed list (may be empty)
};

// NumberRange and the bounds:: constructors: core/number_range.hpp.

/// A key's value in neutral form (no TOML types). Choices are held as their string.
using KeyValue = std::variant<bool, std::int64_t, Real, std::string, std::vector<Real>, std::vector<std::vector<Real>>,
                              std::vector<std::string>>;

/// "This key applies only when key `key` of the same table has one of `values`" (e.g. min_m only
/// for shape = box or tank). Outside that condition the key is an error if given and is not written.
struct KeyCondition {
  std::string key;
  std::vector<std::string> values;
};

/// One key of a table bound to struct S.
template <class S>
struct KeySpec {
  std::string name;  ///< relative to its table; a dotted name ("ppe.tolerance") lives in a sub-table
  ValueType type = ValueType::Number;
  std::string unit;  ///< SI unit as written in docs and messages ("kg/m^3"); empty if none
  std::string doc;   ///< one sentence for docs/scenes.md
  bool required = false;
  NumberRange range;                 ///< Integer and Number keys
  std::vector<std::string> choices;  ///< Choice keys (and Integer keys restricted to a list)
  int components = 0;                ///< Vector / PointList: numbers per point; 0 = scene dimension
  int min_points = 0;                ///< PointList: fewest points
  std::optional<KeyCondition> when;  ///< applies only under this condition
  int only_dimension = 0;            ///< 2 or 3: the key applies only to scenes of that dimension
  bool omit_default = false;         ///< the resolved TOML leaves the key out while it has its default
  std::function<void(S&, const KeyValue&)> set;
  std::function<KeyValue(const S&, int dimension)> get;

  /// The key must be given (when it applies).
  [[nodiscard]] KeySpec require() const {
    KeySpec k = *this;
    k.required = true;
    return k;
  }
  /// The key applies only when `key` has one of `values`.
  [[nodiscard]] KeySpec only_when(std::string key, std::vector<std::string> values) const {
    KeySpec k = *this;
    k.when = KeyCondition{std::move(key), std::move(values)};
    return k;
  }
  /// The resolved TOML writes the key only when its value differs from the default (a key added
  /// later, so that the resolved text of the scenes written before stays the same).
  [[nodiscard]] KeySpec omit_when_default() const {
    KeySpec k = *this;
    k.omit_default = true;
    return k;
  }
  /// The key applies only to scenes with simulation.dimension = `dimension`.
  [[nodiscard]] KeySpec only_in_dimension(int dimension) const {
    KeySpec k = *this;
    k.only_dimension = dimension;
    return k;
  }
};

template <class S>
struct TableSchema {
  std::string name;  ///< "simulation", "body", "material.<name>"
  std::string doc;   ///< one sentence on the table
  std::vector<KeySpec<S>> keys;

  [[nodiscard]] const KeySpec<S>* find(std::string_view key) const {
    for (const auto& k : keys)
      if (k.name == key) return &k;
    return nullptr;
  }
};

/// Every table of a scene file.
struct SceneSchema {
  TableSchema<Scene> simulation;
  TableSchema<Scene> domain;
  TableSchema<TimeStepSpec> time_step;
  TableSchema<MpsSpec> mps;
  TableSchema<FluidSpec> fluid;
  TableSchema<SolidSpec> solid;
  TableSchema<MaterialSpec> material;  ///< each [material.NAME] table
  TableSchema<BodySpec> body;          ///< each [[body]]
  TableSchema<ProbeSpec> probe;        ///< each [[probe]]
  TableSchema<ConstraintSpec> constraint;  ///< each [[constraint]]
  TableSchema<LoadSpec> load;          ///< each [[load]]
  TableSchema<TetherSpec> tether;      ///< each [[tether]]
  TableSchema<OutputSpec> output;
  TableSchema<CouplingSpec> coupling;
  TableSchema<ContactSpec> contact;
  TableSchema<HealthSpec> health;
};

/// Builds the schema (cheap; the parser builds one per parse, so there is no global state).
[[nodiscard]] SceneSchema make_scene_schema();

/// Built-in solid material presets: aluminium, mild_steel, tin, rubber.
[[nodiscard]] std::vector<MaterialSpec> material_presets();

/// The key table of docs/scenes.md (Markdown), generated from the schema.
[[nodiscard]] std::string scene_schema_markdown();

/// Describes what a key accepts, e.g. "a number > 0 [kg/m^3]", "one of \"box\", \"tank\"",
/// "an array of 2 numbers [m]". `dimension` fills in Vector sizes (0: "2 or 3").
template <class S>
[[nodiscard]] std::string describe_expected(const KeySpec<S>& key, int dimension);

/// TOML text of a value: `true`, `3`, `0.004`, `1e-06`, `"box"`, `[0.0, -9.81]`, `[[0.0, 0.0], [1.0, 0.0]]`.
/// Reals always carry a '.' or an exponent (so they read back as TOML floats) and use the shortest
/// form that reads back to the same double.
[[nodiscard]] std::string format_toml_value(const KeyValue& value);

/// Same, from the parts (the template above forwards here).
[[nodiscard]] std::string describe_expected(ValueType type, const std::string& unit, const NumberRange& range,
                                            const std::vector<std::string>& choices, int components,
                                            int min_points, int dimension);

template <class S>
std::string describe_expected(const KeySpec<S>& key, int dimension) {
  return describe_expected(key.type, key.unit, key.range, key.choices, key.components, key.min_points, dimension);
}

// ---- key builders: one call per key ----------------------------------------------------------------
// In namespace mpsfsi::keys (so that `vector`, `number`, `text` do not clash with other names).
// `ref` is a member pointer (&FluidSpec::density_kg_m3) or a generic lambda returning a reference
// ([](auto& b) -> auto& { return b.shape.min_m; }); it is applied with std::invoke.

namespace keys {

template <class S, class Ref>
using field_t = std::remove_cvref_t<std::invoke_result_t<Ref, S&>>;

/// A key with no binding yet: set `set`, `get` (and `components`, ...) yourself, for bindings the
/// builders below do not cover.
template <class S>
KeySpec<S> custom(std::string name, ValueType type, std::string unit, std::string doc) {
  KeySpec<S> k;
  k.name = std::move(name);
  k.type = type;
  k.unit = std::move(unit);
  k.doc = std::move(doc);
  return k;
}

/// A real number with a unit and an allowed range.
template <class S, class Ref>
KeySpec<S> number(std::string name, Ref ref, std::string unit, NumberRange range, std::string doc) {
  auto k = custom<S>(std::move(name), ValueType::Number, std::move(unit), std::move(doc));
  k.range = range;
  k.set = [ref](S& s, const KeyValue& v) { std::invoke(ref, s) = std::get<Real>(v); };
  k.get = [ref](const S& s, int) { return KeyValue{static_cast<Real>(std::invoke(ref, s))}; };
  return k;
}

/// An integer (bound to an int-like member); unbounded ends default to the member type's limits.
template <class S, class Ref>
KeySpec<S> integer(std::string name, Ref ref, NumberRange range, std::string doc) {
  using T = field_t<S, Ref>;
  auto k = custom<S>(std::move(name), ValueType::Integer, "", std::move(doc));
  if (!range.min) range.min = static_cast<Real>(std::numeric_limits<T>::min()), range.min_inclusive = true;
  if (!range.max) range.max = static_cast<Real>(std::numeric_limits<T>::max()), range.max_inclusive = true;
  k.range = range;
  k.set = [ref](S& s, const KeyValue& v) { std::invoke(ref, s) = static_cast<T>(std::get<std::int64_t>(v)); };
  k.get = [ref](const S& s, int) { return KeyValue{static_cast<std::int64_t>(std::invoke(ref, s))}; };
  return k;
}

/// An integer restricted to a list of values (e.g. dimension 2 or 3).
template <class S, class Ref>
KeySpec<S> integer_choice(std::string name, Ref ref, std::vector<int> values, std::string doc) {
  auto k = integer<S>(std::move(name), ref, bounds::any(), std::move(doc));
  for (int v : values) k.choices.push_back(std::to_string(v));
  return k;
}

template <class S, class Ref>
KeySpec<S> boolean(std::string name, Ref ref, std::string doc) {
  auto k = custom<S>(std::move(name), ValueType::Boolean, "", std::move(doc));
  k.set = [ref](S& s, const KeyValue& v) { std::invoke(ref, s) = std::get<bool>(v); };
  k.get = [ref](const S& s, int) { return KeyValue{static_cast<bool>(std::invoke(ref, s))}; };
  return k;
}

/// A non-empty string.
template <class S, class Ref>
KeySpec<S> text(std::string name, Ref ref, std::string doc) {
  auto k = custom<S>(std::move(name), ValueType::String, "", std::move(doc));
  k.set = [ref](S& s, const KeyValue& v) { std::invoke(ref, s) = std::get<std::string>(v); };
  k.get = [ref](const S& s, int) { return KeyValue{std::string(std::invoke(ref, s))}; };
  return k;
}

/// One of a fixed list of names, each mapped to a value of the member's type (an enum or a string).
template <class S, class Ref>
KeySpec<S> choice(std::string name, Ref ref, std::vector<std::pair<std::string, field_t<S, Ref>>> options,
                  std::string doc) {
  auto k = custom<S>(std::move(name), ValueType::Choice, "", std::move(doc));
  for (const auto& o : options) k.choices.push_back(o.first);
  k.set = [ref, options](S& s, const KeyValue& v) {
    for (const auto& o : options)
      if (o.first == std::get<std::string>(v)) std::invoke(ref, s) = o.second;
  };
  k.get = [ref, options](const S& s, int) {
    for (const auto& o : options)
      if (o.second == std::invoke(ref, s)) return KeyValue{o.first};
    return KeyValue{std::string("?")};
  };
  return k;
}

/// A list of distinct names out of `names`, bound to a std::vector<std::string> member.
template <class S, class Ref>
KeySpec<S> choice_list(std::string name, Ref ref, std::vector<std::string> names, std::string doc) {
  auto k = custom<S>(std::move(name), ValueType::ChoiceList, "", std::move(doc));
  k.choices = std::move(names);
  k.set = [ref](S& s, const KeyValue& v) { std::invoke(ref, s) = std::get<std::vector<std::string>>(v); };
  k.get = [ref](const S& s, int) { return KeyValue{std::invoke(ref, s)}; };
  return k;
}

/// A string member restricted to a list of names.
template <class S, class Ref>
KeySpec<S> text_choice(std::string name, Ref ref, std::vector<std::string> names, std::string doc) {
  std::vector<std::pair<std::string, std::string>> options;
  for (auto& n : names) options.emplace_back(n, n);
  return choice<S>(std::move(name), ref, std::move(options), std::move(doc));
}

/// A Point with as many components as the scene has dimensions (the rest stay 0).
template <class S, class Ref>
KeySpec<S> vector(std::string name, Ref ref, std::string unit, std::string doc) {
  auto k = custom<S>(std::move(name), ValueType::Vector, std::move(unit), std::move(doc));
  k.set = [ref](S& s, const KeyValue& v) {
    Point p{};
    const auto& c = std::get<std::vector<Real>>(v);
    for (std::size_t i = 0; i < c.size() && i < p.size(); ++i) p[i] = c[i];
    std::invoke(ref, s) = p;
  };
  k.get = [ref](const S& s, int dimension) {
    const Point& p = std::invoke(ref, s);
    return KeyValue{std::vector<Real>(p.begin(), p.begin() + dimension)};
  };
  return k;
}

/// A list of Points (at least `min_points`), each with `dimension` components unless `components` > 0.
template <class S, class Ref>
KeySpec<S> point_list(std::string name, Ref ref, std::string unit, int min_points, int components, std::string doc) {
  auto k = custom<S>(std::move(name), ValueType::PointList, std::move(unit), std::move(doc));
  k.min_points = min_points;
  k.components = components;
  k.set = [ref](S& s, const KeyValue& v) {
    std::vector<Point> pts;
    for (const auto& c : std::get<std::vector<std::vector<Real>>>(v)) {
      Point p{};
      for (std::size_t i = 0; i < c.size() && i < p.size(); ++i) p[i] = c[i];
      pts.push_back(p);
    }
    std::invoke(ref, s) = pts;
  };
  k.get = [ref, components](const S& s, int dimension) {
    const int n = components > 0 ? components : dimension;
    std::vector<std::vector<Real>> out;
    for (const Point& p : std::invoke(ref, s)) out.emplace_back(p.begin(), p.begin() + n);
    return KeyValue{out};
  };
  return k;
}

}  // namespace keys

}  // namespace mpsfsi

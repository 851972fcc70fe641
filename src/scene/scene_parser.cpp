// SPDX-License-Identifier: MIT
// TOML scene file -> validated Scene. The only file that includes toml++.
//
// Order of work: TOML syntax -> `--set` overrides -> top-level tables -> each table against its
// schema (unknown keys, types, ranges, required keys, defaults) -> whole-scene checks (geometry
// inside the domain, overlaps, materials, names) -> resolved TOML.
#include "scene/scene_parser.hpp"

#include "core/geometry.hpp"
#include "core/triangle_mesh.hpp"
#include "scene/scene_schema.hpp"
#include "scene/stl_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <utility>

namespace mpsfsi {

int edit_distance(std::string_view a, std::string_view b) {
  // Optimal string alignment distance (Damerau-Levenshtein without repeated edits of a substring).
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

const MaterialSpec* find_material(const Scene& scene, const std::string& name) {
  for (const auto& m : scene.materials)
    if (m.name == name) return &m;
  return nullptr;
}

namespace {

constexpr std::array<std::string_view, 16> kTables = {"simulation", "domain",   "time_step", "mps",      "fluid",
                                                      "solid",      "material", "body",      "probe",    "constraint",
                                                      "load",       "tether",   "output",    "coupling", "contact",
                                                      "health"};

// Axis-aligned box in `dimension` components (the rest unused).
struct Box {
  Point lo{};
  Point hi{};
};

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? sep : "") + items[i];
  return s;
}

std::string point_text(const Point& p, int dim) {
  return format_toml_value(KeyValue{std::vector<Real>(p.begin(), p.begin() + dim)});
}

std::string box_text(const Box& b, int dim) { return "[" + point_text(b.lo, dim) + ", " + point_text(b.hi, dim) + "]"; }

bool is_bare_key(const std::string& s) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

/// Short text of a TOML value for messages: -5, 0.5, "abc", [1, 2], a table.
std::string show(const toml::node& n) {
  if (const auto* v = n.as_integer()) return std::to_string(v->get());
  if (const auto* v = n.as_floating_point()) return format_toml_value(KeyValue{v->get()});
  if (const auto* v = n.as_boolean()) return v->get() ? "true" : "false";
  if (const auto* v = n.as_string()) {
    std::string s = v->get();
    if (s.size() > 60) s = s.substr(0, 57) + "...";
    return format_toml_value(KeyValue{s});
  }
  if (const auto* a = n.as_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < a->size(); ++i) {
      s += (i ? ", " : "") + show(*a->get(i));
      if (s.size() > 80) return s + ", ...]";
    }
    return s + "]";
  }
  if (n.is_table()) return "a table";
  std::ostringstream os;  // date / time
  n.visit([&](const auto& x) { os << x; });
  return os.str();
}

std::optional<Real> number_of(const toml::node& n) {
  if (const auto* v = n.as_floating_point()) return v->get();
  if (const auto* v = n.as_integer()) return static_cast<Real>(v->get());
  return std::nullopt;
}

class Parser {
 public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  void apply_overrides(toml::table& root, const std::vector<std::string>& overrides);
  Scene build(const toml::table& root);

  [[noreturn]] void fail_at(const SceneLocation& where, const std::string& path, const std::string& message,
                            const std::string& expected = {}) const {
    throw SceneError(where, path, message, expected);
  }

 private:
  std::string file_;
  SceneSchema schema_ = make_scene_schema();
  std::map<std::string, std::string> overrides_;  // key path set or created by an override -> override text
  int dim_ = 2;
  Real l0_ = 0;
  PeriodicAxes periodic_axes_;  ///< the scene's, once the domain is read
  std::vector<const toml::table*> body_tables_;
  std::vector<const toml::table*> probe_tables_;
  std::vector<const toml::table*> constraint_tables_;
  std::vector<const toml::table*> load_tables_;
  std::vector<const toml::table*> tether_tables_;

  // ---- locations ----
  [[nodiscard]] SceneLocation locate(const toml::source_region& src, const std::string& path,
                                     const std::string& table_path = {}) const {
    if (auto it = overrides_.find(path); it != overrides_.end()) return {file_, 0, 0, it->second};
    if (!table_path.empty())
      if (auto it = overrides_.find(table_path); it != overrides_.end()) return {file_, 0, 0, it->second};
    return {file_, static_cast<int>(src.begin.line), static_cast<int>(src.begin.column), {}};
  }
  [[nodiscard]] SceneLocation no_line() const { return {file_, 0, 0, {}}; }

  [[noreturn]] void fail(const toml::node& n, const std::string& path, const std::string& message,
                         const std::string& expected = {}) const {
    fail_at(locate(n.source(), path), path, message, expected);
  }
  [[noreturn]] void fail_value(const toml::node& n, const std::string& path, const std::string& expected) const {
    fail(n, path, path + " = " + show(n) + ": expected " + expected, expected);
  }

  // ---- schema-driven table reading ----
  static const toml::node* find_node(const toml::table& t, const std::string& dotted) {
    const toml::table* cur = &t;
    std::size_t start = 0;
    while (true) {
      const std::size_t dot = dotted.find('.', start);
      const toml::node* n = cur->get(dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
      if (dot == std::string::npos || !n) return n;
      cur = n->as_table();
      if (!cur) return nullptr;
      start = dot + 1;
    }
  }

  template <class S>
  std::string condition_value(const KeyCondition& c, const TableSchema<S>& schema, const S& s) const {
    const KeySpec<S>* k = schema.find(c.key);
    if (!k) return {};
    const KeyValue v = k->get(s, dim_);
    if (const auto* str = std::get_if<std::string>(&v)) return *str;
    return format_toml_value(v);
  }
  template <class S>
  bool applies(const KeySpec<S>& k, const TableSchema<S>& schema, const S& s) const {
    if (k.only_dimension != 0 && k.only_dimension != dim_) return false;
    if (!k.when) return true;
    const std::string v = condition_value(*k.when, schema, s);
    return std::find(k.when->values.begin(), k.when->values.end(), v) != k.when->values.end();
  }

  template <class S>
  std::string expected_of(const KeySpec<S>& k) const {
    std::string e = describe_expected(k, dim_);
    if ((k.type == ValueType::Vector || k.type == ValueType::PointList) && k.components == 0)
      e += " (one per dimension; the scene is " + std::to_string(dim_) + "D)";
    return e;
  }

  template <class S>
  KeyValue read_value(const KeySpec<S>& k, const toml::node& n, const std::string& path) const;

  template <class S>
  void check_unknown(const toml::table& t, const TableSchema<S>& schema, const std::string& prefix,
                     const std::string& rel_prefix) const;

  template <class S>
  void apply_table(const toml::table& t, const TableSchema<S>& schema, S& out, const std::string& prefix) const;

  std::string suggestion(const std::string& name, const std::vector<std::string>& candidates) const;

  // ---- whole-scene checks ----
  void check_scene(const Scene& scene, const toml::table& root);
  void check_material_laws(const Scene& scene, const toml::table& root) const;
  void check_solid_regions(const Scene& scene) const;
  Box occupied_box(const BodySpec& b) const;
  Box inner_box(const BodySpec& b) const;
  void check_polygon(const BodySpec& b, const toml::table& t, const std::string& path) const;
  void resolve_round(BodySpec& b, const toml::table& t, const std::string& path) const;
  void load_stl(BodySpec& b, const toml::table& t, const std::string& path) const;
  void resolve_motion_law(BodySpec& b, const toml::table& t, const std::string& path, const Point& gravity) const;
  const toml::node& node_or_table(const toml::table& t, const std::string& key) const {
    const toml::node* n = t.get(key);
    return n ? *n : static_cast<const toml::node&>(t);
  }
};

std::string Parser::suggestion(const std::string& name, const std::vector<std::string>& candidates) const {
  if (candidates.empty()) return {};
  std::string best;
  int best_d = std::numeric_limits<int>::max();
  for (const auto& c : candidates) {
    const int d = edit_distance(name, c);
    if (d < best_d) best_d = d, best = c;
  }
  const int close = std::max<int>(2, static_cast<int>(std::max(name.size(), best.size()) / 3));
  if (best_d <= close) return " (did you mean '" + best + "'?)";
  return " (valid keys here: " + join(candidates, ", ") + ")";
}

template <class S>
KeyValue Parser::read_value(const KeySpec<S>& k, const toml::node& n, const std::string& path) const {
  const std::string expected = expected_of(k);
  switch (k.type) {
    case ValueType::Boolean:
      if (const auto* b = n.as_boolean()) return b->get();
      fail_value(n, path, expected);
    case ValueType::Integer:
      if (const auto* i = n.as_integer()) {
        const std::int64_t v = i->get();
        const bool ok = k.choices.empty()
                            ? k.range.contains(static_cast<Real>(v))
                            : std::find(k.choices.begin(), k.choices.end(), std::to_string(v)) != k.choices.end();
        if (ok) return v;
      }
      fail_value(n, path, expected);
    case ValueType::Number: {
      const auto x = number_of(n);
      if (!x) fail_value(n, path, expected);
      if (!std::isfinite(*x)) fail_value(n, path, "a finite number" + expected.substr(std::string("a number").size()));
      if (!k.range.contains(*x)) fail_value(n, path, expected);
      return *x;
    }
    case ValueType::String:
      if (const auto* s = n.as_string(); s && !s->get().empty()) return s->get();
      fail_value(n, path, expected);
    case ValueType::Choice:
      if (const auto* s = n.as_string())
        if (std::find(k.choices.begin(), k.choices.end(), s->get()) != k.choices.end()) return s->get();
      fail_value(n, path, expected);
    case ValueType::ChoiceList: {
      const auto* a = n.as_array();
      if (!a) fail_value(n, path, expected);
      std::vector<std::string> names;
      for (std::size_t i = 0; i < a->size(); ++i) {
        const toml::node& e = *a->get(i);
        const auto* s = e.as_string();
        const std::string epath = path + "[" + std::to_string(i) + "]";
        if (!s || std::find(k.choices.begin(), k.choices.end(), s->get()) == k.choices.end())
          fail_at(locate(e.source(), path), path, epath + " = " + show(e) + ": expected " + expected, expected);
        if (std::find(names.begin(), names.end(), s->get()) != names.end())
          fail_at(locate(e.source(), path), path, epath + " = " + show(e) + ": listed twice; expected " + expected,
                  expected);
        names.push_back(s->get());
      }
      return names;
    }
    case ValueType::Vector:
    case ValueType::PointList: {
      const int comps = k.components > 0 ? k.components : dim_;
      const auto* a = n.as_array();
      if (!a) fail_value(n, path, expected);
      auto read_point = [&](const toml::node& pn, const std::string& ppath) {
        const auto* pa = pn.as_array();
        if (!pa || pa->size() != static_cast<std::size_t>(comps)) fail_value(pn, ppath, expected);
        std::vector<Real> v;
        for (std::size_t i = 0; i < pa->size(); ++i) {
          const toml::node& e = *pa->get(i);
          const auto x = number_of(e);
          const std::string epath = ppath + "[" + std::to_string(i) + "]";
          if (!x || !std::isfinite(*x)) {
            const std::string u = k.unit.empty() ? "" : " [" + k.unit + "]";
            fail_at(locate(e.source(), path), path, epath + " = " + show(e) + ": expected a finite number" + u,
                    "a finite number" + u);
          }
          v.push_back(*x);
        }
        return v;
      };
      if (k.type == ValueType::Vector) return read_point(n, path);
      if (a->size() < static_cast<std::size_t>(k.min_points)) fail_value(n, path, expected);
      std::vector<std::vector<Real>> pts;
      for (std::size_t i = 0; i < a->size(); ++i) {
        const toml::node& pn = *a->get(i);
        if (!pn.is_array()) fail_value(n, path, expected);
        pts.push_back(read_point(pn, path + "[" + std::to_string(i) + "]"));
      }
      return pts;
    }
  }
  fail_value(n, path, expected);
}

template <class S>
void Parser::check_unknown(const toml::table& t, const TableSchema<S>& schema, const std::string& prefix,
                           const std::string& rel_prefix) const {
  for (auto&& [key, node] : t) {
    const std::string rel = rel_prefix + std::string(key.str());
    if (schema.find(rel)) continue;
    const bool is_group = std::any_of(schema.keys.begin(), schema.keys.end(),
                                      [&](const auto& k) { return k.name.rfind(rel + ".", 0) == 0; });
    if (is_group && node.is_table()) {
      check_unknown(*node.as_table(), schema, prefix, rel + ".");
      continue;
    }
    const std::string path = prefix + rel;
    if (is_group) fail_value(node, path, "a table of keys " + rel + ".*");
    // Candidates: the names at this level (a dotted key contributes its first part here).
    std::vector<std::string> names;
    for (const auto& k : schema.keys) {
      if (k.name.rfind(rel_prefix, 0) != 0) continue;
      const std::string rest = k.name.substr(rel_prefix.size());
      const std::string first = rest.substr(0, rest.find('.'));
      if (std::find(names.begin(), names.end(), first) == names.end()) names.push_back(first);
    }
    fail_at(locate(key.source(), path), path,
            "unknown " + std::string(node.is_table() ? "table" : "key") + " '" + path + "'" +
                suggestion(std::string(key.str()), names));
  }
}

template <class S>
void Parser::apply_table(const toml::table& t, const TableSchema<S>& schema, S& out, const std::string& prefix) const {
  const std::string table_path = prefix.empty() ? prefix : prefix.substr(0, prefix.size() - 1);
  check_unknown(t, schema, prefix, "");
  // Keys without a condition first: conditions refer to them (shape, kind).
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& k : schema.keys) {
      const bool conditional = k.when.has_value() || k.only_dimension != 0;
      if (conditional != (pass == 1)) continue;
      const std::string path = prefix + k.name;
      const toml::node* n = find_node(t, k.name);
      if (!applies(k, schema, out)) {
        if (!n) continue;
        std::string why;
        if (k.only_dimension != 0 && k.only_dimension != dim_) {
          why = "applies only to " + std::to_string(k.only_dimension) + "D scenes (this one is " + std::to_string(dim_) +
                "D)";
        } else {
          std::vector<std::string> quoted;
          for (const auto& v : k.when->values) quoted.push_back("\"" + v + "\"");
          why = "applies only when " + k.when->key + " = " + join(quoted, " or ") + " (here " + k.when->key + " = \"" +
                condition_value(*k.when, schema, out) + "\")";
        }
        fail(*n, path, "key '" + path + "' " + why);
      }
      if (!n) {
        if (k.required) {
          const std::string expected = expected_of(k);
          fail_at(locate(t.source(), path, table_path), path,
                  "missing required key '" + path + "' (" + expected + ": " + k.doc + ")", expected);
        }
        continue;
      }
      k.set(out, read_value(k, *n, path));
    }
  }
}

// ---- overrides -------------------------------------------------------------------------------------

void Parser::apply_overrides(toml::table& root, const std::vector<std::string>& overrides) {
  for (const std::string& text : overrides) {
    const SceneLocation where{file_, 0, 0, text};
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos) fail_at(where, "", "expected key=value, e.g. simulation.end_time_s=1.5", "key=value");
    auto trim = [](std::string s) {
      const auto b = s.find_first_not_of(" \t");
      const auto e = s.find_last_not_of(" \t");
      return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
    };
    const std::string path = trim(text.substr(0, eq));
    const std::string value_text = trim(text.substr(eq + 1));
    std::vector<std::string> segs;
    for (std::size_t start = 0;;) {
      const std::size_t dot = path.find('.', start);
      segs.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    for (const auto& s : segs)
      if (s.empty()) fail_at(where, path, "key path '" + path + "' has an empty part", "a dotted key path");

    // The value: TOML if it parses, else (unless it clearly meant to be TOML) a bare string.
    toml::table value_doc;
    try {
      const std::string doc = "v = " + value_text;
      value_doc = toml::parse(std::string_view(doc), std::string_view("--set"));
    } catch (const toml::parse_error& e) {
      const bool looks_toml = !value_text.empty() && std::string("[{\"'").find(value_text.front()) != std::string::npos;
      if (looks_toml || value_text.empty())
        fail_at(where, path, "the value is not valid TOML: " + std::string(e.description()), "a TOML value");
      value_doc.insert_or_assign("v", value_text);
    }
    toml::node* value = value_doc.get("v");

    toml::table* cur = &root;
    std::string canon;
    for (std::size_t i = 0; i + 1 < segs.size(); ++i) {
      canon += (canon.empty() ? "" : ".") + segs[i];
      toml::node* n = cur->get(segs[i]);
      if (!n) {
        cur->insert(segs[i], toml::table{});
        n = cur->get(segs[i]);
        overrides_.emplace(canon, text);
      }
      if (auto* t = n->as_table()) {
        cur = t;
      } else if (auto* a = n->as_array()) {
        const std::string& idx = segs[++i];
        if (i + 1 >= segs.size())
          fail_at(where, canon, "cannot replace an element of '" + canon + "'; set a key inside it, e.g. " + canon +
                                    ".0.name=...");
        const bool digits = std::all_of(idx.begin(), idx.end(), [](char c) { return c >= '0' && c <= '9'; });
        const std::size_t k = digits && idx.size() < 9 ? std::stoul(idx) : std::numeric_limits<std::size_t>::max();
        toml::table* element = k < a->size() ? a->get_as<toml::table>(k) : nullptr;
        if (!element)
          fail_at(where, canon + "." + idx,
                  "there is no " + canon + "." + idx + " (the scene has " + std::to_string(a->size()) + " [[" + canon +
                      "]] tables, numbered from 0)");
        canon += "." + idx;
        cur = element;
      } else {
        fail_at(where, canon, "'" + canon + "' is a value, not a table, so it has no key '" + segs[i + 1] + "'");
      }
    }
    canon += (canon.empty() ? "" : ".") + segs.back();
    value->visit([&](auto&& v) { cur->insert_or_assign(segs.back(), v); });
    overrides_[canon] = text;
  }
}

// ---- the scene ----------------------------------------------------------------------------------------

Scene Parser::build(const toml::table& root) {
  Scene scene;
  scene.file = file_;

  // Top-level tables: names and kinds.
  for (auto&& [key, node] : root) {
    const std::string name(key.str());
    if (std::find(kTables.begin(), kTables.end(), name) == kTables.end()) {
      std::vector<std::string> names(kTables.begin(), kTables.end());
      fail_at(locate(key.source(), name), name,
              "unknown " + std::string(node.is_table() ? "table" : "key") + " '" + name + "'" + suggestion(name, names));
    }
    if (name == "body" || name == "probe" || name == "constraint" || name == "load" || name == "tether") {
      const auto* a = node.as_array();
      const bool ok = a && std::all_of(a->begin(), a->end(), [](const toml::node& e) { return e.is_table(); });
      if (!ok) fail_value(node, name, "an array of tables: write each as [[" + name + "]]");
    } else if (!node.is_table()) {
      fail_value(node, name, "a table: write [" + name + "]");
    }
  }

  const toml::table* sim = root.get_as<toml::table>("simulation");
  if (!sim) fail_at(no_line(), "simulation", "missing required table [simulation]", "a [simulation] table");
  const toml::table* domain = root.get_as<toml::table>("domain");

  // The dimension comes first: it fixes the length of every vector.
  {
    const KeySpec<Scene>* dk = schema_.simulation.find("dimension");
    const toml::node* n = sim->get("dimension");
    if (!n) {
      const std::string e = describe_expected(*dk, 0);
      fail_at(locate(sim->source(), "simulation.dimension", "simulation"), "simulation.dimension",
              "missing required key 'simulation.dimension' (" + e + ": " + dk->doc + ")", e);
    }
    dim_ = static_cast<int>(std::get<std::int64_t>(read_value(*dk, *n, "simulation.dimension")));
  }
  apply_table(*sim, schema_.simulation, scene, "simulation.");
  l0_ = scene.particle_spacing_m;
  if (!domain) fail_at(no_line(), "domain", "missing required table [domain]", "a [domain] table");
  apply_table(*domain, schema_.domain, scene, "domain.");
  if (const auto* t = root.get_as<toml::table>("time_step")) apply_table(*t, schema_.time_step, scene.time_step, "time_step.");
  if (const auto* t = root.get_as<toml::table>("mps")) apply_table(*t, schema_.mps, scene.mps, "mps.");
  if (const auto* t = root.get_as<toml::table>("fluid")) {
    scene.fluid.emplace();
    apply_table(*t, schema_.fluid, *scene.fluid, "fluid.");
    // The weakly compressible model takes the projection model's default gradient, gc: with the
    // free-surface Dirichlet p = 0 (fluid.free_surface_dirichlet) it holds the still tank to the
    // projection model's bands; without it gc blows up (docs/fluid.md §15).
    if (scene.fluid->pressure_model == PressureModel::WeaklyCompressible && !(scene.fluid->sound_speed_m_s > 0)) {
      const toml::node* c = t->get("sound_speed_m_s");
      const toml::node* m = t->get("pressure_model");
      const std::string e = "a number > 0 [m/s], about 10 x the largest flow speed";
      fail_at(locate(c ? c->source() : (m ? m->source() : t->source()), "fluid.sound_speed_m_s", "fluid"),
              "fluid.sound_speed_m_s",
              "fluid.pressure_model = \"weakly_compressible\" needs fluid.sound_speed_m_s: expected " + e, e);
    }
  }
  if (const auto* t = root.get_as<toml::table>("solid")) apply_table(*t, schema_.solid, scene.solid, "solid.");
  if (const auto* t = root.get_as<toml::table>("coupling")) {
    apply_table(*t, schema_.coupling, scene.coupling, "coupling.");
    if (scene.coupling.step_residual_target >= scene.coupling.rejection_residual) {
      const std::string e = "a number in [0, coupling.rejection_residual = " + std::to_string(scene.coupling.rejection_residual) +
                            ") (0: off)";
      const auto* n = t->get("step_residual_target");
      fail_at(locate(n ? n->source() : t->source(), "coupling.step_residual_target", "coupling"),
              "coupling.step_residual_target",
              "the coupling's step limit must act before a step is rejected: expected " + e, e);
    }
  }
  if (const auto* t = root.get_as<toml::table>("output")) apply_table(*t, schema_.output, scene.output, "output.");
  if (const auto* t = root.get_as<toml::table>("health")) apply_table(*t, schema_.health, scene.health, "health.");

  if (const auto* mats = root.get_as<toml::table>("material")) {
    for (auto&& [key, node] : *mats) {
      const std::string name(key.str());
      const std::string path = "material." + name;
      const auto* t = node.as_table();
      if (!t) fail_value(node, path, "a table: write [material." + name + "] with youngs_modulus_pa, poisson_ratio, density_kg_m3");
      MaterialSpec m;
      m.name = name;
      apply_table(*t, schema_.material, m, path + ".");
      scene.materials.push_back(m);
    }
  }

  if (const auto* bodies = root.get_as<toml::array>("body")) {
    for (std::size_t i = 0; i < bodies->size(); ++i) {
      const toml::table& t = *bodies->get(i)->as_table();
      BodySpec b;
      apply_table(t, schema_.body, b, "body." + std::to_string(i) + ".");
      b.source_line = static_cast<int>(t.source().begin.line);
      if (b.shape.type == ShapeSpec::Type::Polygon) {
        // The x-y bounding box of the outline (z keeps the extrusion range in 3D).
        for (int a = 0; a < 2; ++a) {
          b.shape.min_m[a] = std::numeric_limits<Real>::infinity();
          b.shape.max_m[a] = -std::numeric_limits<Real>::infinity();
          for (const Point& v : b.shape.vertices_m) {
            b.shape.min_m[a] = std::min(b.shape.min_m[a], v[a]);
            b.shape.max_m[a] = std::max(b.shape.max_m[a], v[a]);
          }
        }
      }
      if (b.shape.type == ShapeSpec::Type::Wedge) {
        // Bounding box of the two panels: chines at keel_x -+ half_span, top at the chine's top.
        const ShapeSpec& w = b.shape;
        const Real beta = w.deadrise_deg * std::numbers::pi / 180;
        b.shape.min_m[0] = b.panels == "right" ? w.keel_m[0] : w.keel_m[0] - w.half_span_m;
        b.shape.max_m[0] = w.keel_m[0] + w.half_span_m;
        b.shape.min_m[1] = w.keel_m[1];
        b.shape.max_m[1] = w.keel_m[1] + w.half_span_m * std::tan(beta) + w.thickness_m / std::cos(beta);
      }
      if (b.shape.type == ShapeSpec::Type::Cylinder || b.shape.type == ShapeSpec::Type::Sphere)
        resolve_round(b, t, "body." + std::to_string(i));
      if (b.shape.type == ShapeSpec::Type::Stl) load_stl(b, t, "body." + std::to_string(i));
      if (b.motion_law.law != "constant") resolve_motion_law(b, t, "body." + std::to_string(i), scene.gravity_m_s2);
      scene.bodies.push_back(b);
      body_tables_.push_back(&t);
    }
  }
  if (const auto* probes = root.get_as<toml::array>("probe")) {
    for (std::size_t i = 0; i < probes->size(); ++i) {
      const toml::table& t = *probes->get(i)->as_table();
      ProbeSpec p;
      apply_table(t, schema_.probe, p, "probe." + std::to_string(i) + ".");
      p.source_line = static_cast<int>(t.source().begin.line);
      scene.probes.push_back(p);
      probe_tables_.push_back(&t);
    }
  }

  if (const auto* cs = root.get_as<toml::array>("constraint")) {
    for (std::size_t i = 0; i < cs->size(); ++i) {
      const toml::table& t = *cs->get(i)->as_table();
      ConstraintSpec c;
      apply_table(t, schema_.constraint, c, "constraint." + std::to_string(i) + ".");
      c.source_line = static_cast<int>(t.source().begin.line);
      scene.constraints.push_back(c);
      constraint_tables_.push_back(&t);
    }
  }
  if (const auto* ls = root.get_as<toml::array>("load")) {
    for (std::size_t i = 0; i < ls->size(); ++i) {
      const toml::table& t = *ls->get(i)->as_table();
      LoadSpec l;
      apply_table(t, schema_.load, l, "load." + std::to_string(i) + ".");
      l.source_line = static_cast<int>(t.source().begin.line);
      scene.loads.push_back(l);
      load_tables_.push_back(&t);
    }
  }
  if (const auto* ts = root.get_as<toml::array>("tether")) {
    for (std::size_t i = 0; i < ts->size(); ++i) {
      const toml::table& t = *ts->get(i)->as_table();
      TetherSpec th;
      apply_table(t, schema_.tether, th, "tether." + std::to_string(i) + ".");
      th.source_line = static_cast<int>(t.source().begin.line);
      scene.tethers.push_back(th);
      tether_tables_.push_back(&t);
    }
  }

  // Contact between the bodies with contact = true ([contact] sets the pair properties).
  const toml::table* contact_table = root.get_as<toml::table>("contact");
  if (contact_table) apply_table(*contact_table, schema_.contact, scene.contact, "contact.");
  scene.contact.enabled = std::any_of(scene.bodies.begin(), scene.bodies.end(), [](const BodySpec& b) { return b.contact; });
  if (contact_table || scene.contact.enabled) {
    std::size_t parts = 0, moving = 0;
    for (const BodySpec& b : scene.bodies) {
      if (!b.contact) continue;
      ++parts;
      if (b.kind == BodyKind::Solid && (b.motion == BodyMotion::Free || b.motion == BodyMotion::Rigid)) ++moving;
    }
    if (parts < 2 || moving == 0) {
      const std::string e = "contact = true on at least two bodies, one of them a free rigid or elastic solid body";
      const std::string why = parts == 0 ? "no body has contact = true"
                              : parts == 1 ? "only one body has contact = true"
                                           : "every body with contact = true is a wall, fixed or prescribed";
      if (contact_table)
        fail_at(locate(contact_table->source(), "contact", "contact"), "contact", "[contact]: " + why + "; expected " + e, e);
      for (std::size_t i = 0; i < scene.bodies.size(); ++i)
        if (scene.bodies[i].contact)
          fail(node_or_table(*body_tables_[i], "contact"), "body." + std::to_string(i) + ".contact",
               "body." + std::to_string(i) + ".contact: " + why + "; expected " + e, e);
    }
  }

  // Solid bodies take their material from a [material.NAME] table or a preset.
  const auto presets = material_presets();
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const BodySpec& b = scene.bodies[i];
    if (b.kind != BodyKind::Solid || find_material(scene, b.material)) continue;
    const auto preset = std::find_if(presets.begin(), presets.end(), [&](const auto& m) { return m.name == b.material; });
    if (preset != presets.end()) {
      scene.materials.push_back(*preset);
      continue;
    }
    std::vector<std::string> names;
    for (const auto& m : presets) names.push_back(m.name);
    for (const auto& m : scene.materials) names.push_back(m.name);
    const std::string path = "body." + std::to_string(i) + ".material";
    const std::string expected = "a preset (" + join(names, ", ") + ") or the NAME of a [material.NAME] table";
    std::string hint = suggestion(b.material, names);
    if (hint.find("did you mean") == std::string::npos) hint.clear();
    fail(node_or_table(*body_tables_[i], "material"), path,
         path + " = \"" + b.material + "\": unknown material" + hint + "; expected " + expected, expected);
  }
  // The wall bodies' contact material: a [material.NAME] table or a preset.
  if (scene.contact.enabled && std::any_of(scene.bodies.begin(), scene.bodies.end(), [](const BodySpec& b) {
        return b.contact && b.kind == BodyKind::Wall;
      }) && !find_material(scene, scene.contact.wall_material)) {
    const auto preset = std::find_if(presets.begin(), presets.end(),
                                     [&](const auto& m) { return m.name == scene.contact.wall_material; });
    if (preset != presets.end()) {
      scene.materials.push_back(*preset);
    } else {
      std::vector<std::string> names;
      for (const auto& m : presets) names.push_back(m.name);
      for (const auto& m : scene.materials)  // the [material.NAME] tables (presets in use are listed above)
        if (std::find(names.begin(), names.end(), m.name) == names.end()) names.push_back(m.name);
      const std::string expected = "a preset (" + join(names, ", ") + ") or the NAME of a [material.NAME] table";
      std::size_t wall = 0;
      while (!(scene.bodies[wall].contact && scene.bodies[wall].kind == BodyKind::Wall)) ++wall;
      fail(contact_table ? node_or_table(*contact_table, "wall_material") : node_or_table(*body_tables_[wall], "contact"),
           "contact.wall_material",
           "contact.wall_material = \"" + scene.contact.wall_material + "\": unknown material; expected " + expected,
           expected);
    }
  }
  std::sort(scene.materials.begin(), scene.materials.end(),
            [](const MaterialSpec& a, const MaterialSpec& b) { return a.name < b.name; });
  check_material_laws(scene, root);

  // Derived parameters: the models take gravity and the kernel from [simulation] and [mps], filled
  // in here once (the run driver takes FluidSpec and SolidSpec as they are).
  if (scene.fluid) {
    scene.fluid->gravity_m_s2 = scene.gravity_m_s2;
    scene.fluid->weight = scene.mps.weight;
    scene.fluid->re_number_density_l0 = scene.mps.re_number_density_l0;
    scene.fluid->re_gradient_l0 = scene.mps.re_gradient_l0;
    scene.fluid->re_laplacian_l0 = scene.mps.re_laplacian_l0;
  }
  scene.solid.gravity_m_s2 = scene.gravity_m_s2;
  scene.solid.weight = scene.mps.weight;

  check_scene(scene, root);
  check_solid_regions(scene);
  scene.resolved_toml = resolved_scene_toml(scene);
  return scene;
}

Box Parser::inner_box(const BodySpec& b) const {
  Box box{b.shape.min_m, b.shape.max_m};
  return box;
}

void Parser::resolve_round(BodySpec& b, const toml::table& t, const std::string& path) const {
  if (b.shape.type == ShapeSpec::Type::Sphere && dim_ != 3)
    fail(node_or_table(t, "shape"), path + ".shape",
         path + ".shape = \"sphere\" needs a 3D scene; expected shape = \"cylinder\" for a disk in 2D",
         "\"cylinder\" in 2D");
  // The bounding box, for the domain and overlap checks.
  for (int a = 0; a < 3; ++a) {
    const bool along = b.shape.type == ShapeSpec::Type::Cylinder && a == b.shape.axis;
    const Real half = a >= dim_ ? 0 : along && dim_ == 3 ? b.shape.length_m / 2 : b.shape.radius_m;
    b.shape.min_m[a] = b.shape.center_m[a] - half;
    b.shape.max_m[a] = b.shape.center_m[a] + half;
  }
}

void Parser::load_stl(BodySpec& b, const toml::table& t, const std::string& path) const {
  if (dim_ != 3)
    fail(node_or_table(t, "shape"), path + ".shape",
         path + ".shape = \"stl\" needs a 3D scene (an STL file is a surface in 3D); expected a 3D scene",
         "simulation.dimension = 3");
  ShapeSpec& s = b.shape;
  // Relative to the scene file's folder; kept absolute, so that the resolved scene (and a restart
  // from its checkpoint) names the very file that was read.
  std::filesystem::path file(s.file);
  if (file.is_relative()) file = std::filesystem::path(file_).parent_path() / file;
  s.file = std::filesystem::absolute(file).lexically_normal().string();
  const std::string expected = "a closed triangulated surface in a binary or ASCII STL file";
  std::vector<std::array<Point, 3>> raw;
  try {
    raw = read_stl(s.file);
  } catch (const std::runtime_error& e) {
    fail(node_or_table(t, "file"), path + ".file", path + ".file: " + e.what() + "; expected " + expected, expected);
  }
  TriangleMesh mesh;
  s.triangles_m.clear();
  Point lo{}, hi{};
  lo.fill(std::numeric_limits<Real>::infinity());
  hi.fill(-std::numeric_limits<Real>::infinity());
  for (const auto& tri : raw) {
    std::array<Point, 3> m{};
    std::array<Vec<3>, 3> v;
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t a = 0; a < 3; ++a) {
        if (!std::isfinite(tri[k][a]))
          fail(node_or_table(t, "file"), path + ".file",
               path + ".file: '" + s.file + "' has a vertex coordinate that is not a finite number; expected " + expected,
               expected);
        m[k][a] = s.scale * tri[k][a] + s.translate_m[a];
        v[k][static_cast<Eigen::Index>(a)] = m[k][a];
        lo[a] = std::min(lo[a], m[k][a]);
        hi[a] = std::max(hi[a], m[k][a]);
      }
    s.triangles_m.push_back(m);
    mesh.triangles.push_back(v);
  }
  if (const std::string problem = check_closed_surface(mesh); !problem.empty())
    fail(node_or_table(t, "file"), path + ".file",
         path + ".file: '" + s.file + "' (in metres, after translate_m): " + problem + "; expected " + expected, expected);
  s.min_m = lo;
  s.max_m = hi;
}

void Parser::resolve_motion_law(BodySpec& b, const toml::table& t, const std::string& path, const Point& gravity) const {
  MotionLawSpec& m = b.motion_law;
  // The axis is kept as written (the resolved TOML must read back to the same scene, bit for bit);
  // run/motion_laws normalises it where the body is set up.
  Real norm2 = 0;
  for (int a = 0; a < dim_; ++a) norm2 += m.axis[a] * m.axis[a];
  if (!(norm2 > 0) || !std::isfinite(norm2))
    fail(node_or_table(t, "motion_axis"), path + ".motion_axis",
         path + ".motion_axis: the direction of the motion has zero length; expected a non-zero vector", "a non-zero vector");
  if (m.law == "solitary_piston" || m.law == "regular_piston") {
    Real g2 = 0;
    for (const Real gc : gravity) g2 += gc * gc;
    if (!(g2 > 0))
      fail(node_or_table(t, "motion_law"), path + ".motion_law",
           path + ".motion_law = \"" + m.law + "\" needs gravity (the wave's celerity and dispersion depend on g); "
           "expected simulation.gravity_m_s2 with a non-zero component", "a scene with gravity");
  }
  if (m.law != "table") return;
  // The table: relative to the scene file's folder, kept absolute (as an STL file).
  std::filesystem::path file(m.file);
  if (file.is_relative()) file = std::filesystem::path(file_).parent_path() / file;
  m.file = std::filesystem::absolute(file).lexically_normal().string();
  const std::string expected =
      "a CSV file with a header line and rows time_s, displacement_m (times increasing, at least two rows)";
  const toml::node& where = node_or_table(t, "motion_file");
  auto bad = [&](const std::string& what) {
    fail(where, path + ".motion_file", path + ".motion_file: '" + m.file + "' " + what + "; expected " + expected, expected);
  };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(m.file, ec)) bad("is not a readable file");
  // Read at most 64 MiB, whatever size the file reports (files under /proc report 0 and never end).
  constexpr std::size_t max_bytes = std::size_t{64} << 20;
  std::ifstream in(m.file, std::ios::binary);
  if (!in) bad("cannot be opened");
  std::string text(max_bytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > max_bytes) bad("is larger than 64 MiB");
  std::istringstream lines(text);
  m.table.clear();
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(lines, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    if (!header) {  // the first non-comment line names the columns
      header = true;
      continue;
    }
    std::string cells_text = line;
    std::replace(cells_text.begin(), cells_text.end(), ',', ' ');
    std::istringstream cells(cells_text);
    Real tt = 0, ss = 0;
    std::string extra;
    if (!(cells >> tt >> ss) || (cells >> extra))
      bad("line " + std::to_string(number) + " is not two numbers (time_s, displacement_m): '" + line.substr(0, 80) + "'");
    if (!std::isfinite(tt) || !std::isfinite(ss)) bad("line " + std::to_string(number) + " holds a value that is not finite");
    if (!m.table.empty() && !(tt > m.table.back()[0]))
      bad("line " + std::to_string(number) + ": time " + std::to_string(tt) + " s does not increase");
    m.table.push_back({tt, ss});
  }
  if (m.table.size() < 2) bad("holds " + std::to_string(m.table.size()) + " data row(s)");
}

Box Parser::occupied_box(const BodySpec& b) const {
  Box box = inner_box(b);
  if (b.shape.type == ShapeSpec::Type::Tank) {
    // Wall and dummy layers lie outside the inner box, (wall_layers + dummy_layers) l0 thick; an
    // open top adds nothing above.
    const Real t = (b.shape.wall_layers + b.shape.dummy_layers) * l0_;
    for (int a = 0; a < dim_; ++a) {
      if (periodic_axes_.on(a)) continue;  // a periodic axis: the tank continues through it, no walls
      box.lo[a] -= t;
      if (!(b.shape.open_top && a == dim_ - 1)) box.hi[a] += t;
    }
  }
  return box;
}

namespace {
// Sign of the turn a -> b -> c in the x-y plane: > 0 counter-clockwise.
Real orient(const Point& a, const Point& b, const Point& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}
bool on_segment(const Point& a, const Point& b, const Point& p) {
  return std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) && std::min(a[1], b[1]) <= p[1] &&
         p[1] <= std::max(a[1], b[1]);
}
// Closed segments [p1, p2] and [q1, q2] share at least one point.
bool segments_intersect(const Point& p1, const Point& p2, const Point& q1, const Point& q2) {
  const Real d1 = orient(q1, q2, p1), d2 = orient(q1, q2, p2), d3 = orient(p1, p2, q1), d4 = orient(p1, p2, q2);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && on_segment(q1, q2, p1)) || (d2 == 0 && on_segment(q1, q2, p2)) ||
         (d3 == 0 && on_segment(p1, p2, q1)) || (d4 == 0 && on_segment(p1, p2, q2));
}
}  // namespace

void Parser::check_polygon(const BodySpec& b, const toml::table& t, const std::string& path) const {
  const auto& v = b.shape.vertices_m;
  const std::size_t n = v.size();
  const toml::node& where = node_or_table(t, "vertices_m");
  const std::string vpath = path + ".vertices_m";
  const std::string expected = "a simple polygon: distinct consecutive vertices, edges that do not cross";
  for (std::size_t i = 0; i < n; ++i) {
    const Point& p = v[i];
    const Point& q = v[(i + 1) % n];
    if (p[0] == q[0] && p[1] == q[1])
      fail(where, vpath,
           vpath + ": vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) + " coincide; expected " +
               expected,
           expected);
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const Point &a = v[i], &b1 = v[(i + 1) % n], &c = v[j], &d = v[(j + 1) % n];
      bool bad = false;
      if (j == i + 1 || (i == 0 && j == n - 1)) {
        // Adjacent edges share one vertex; they must not fold back onto each other.
        const Point& shared = j == i + 1 ? b1 : a;
        const Point& e1 = j == i + 1 ? a : b1;
        const Point& e2 = j == i + 1 ? d : c;
        const Real dot = (e1[0] - shared[0]) * (e2[0] - shared[0]) + (e1[1] - shared[1]) * (e2[1] - shared[1]);
        bad = orient(shared, e1, e2) == 0 && dot > 0;
      } else {
        bad = segments_intersect(a, b1, c, d);
      }
      if (bad)
        fail(where, vpath,
             vpath + ": the polygon is self-intersecting (edge " + std::to_string(i) + "-" +
                 std::to_string((i + 1) % n) + " meets edge " + std::to_string(j) + "-" + std::to_string((j + 1) % n) +
                 "); expected " + expected,
             expected);
    }
  }
  Real area2 = 0;  // shoelace formula, twice the signed area
  for (std::size_t i = 0; i < n; ++i) area2 += orient(Point{}, v[i], v[(i + 1) % n]);
  if (area2 == 0) fail(where, vpath, vpath + ": the polygon has zero area; expected " + expected, expected);
}

// The law of every solid body's material must support the scene's model (a law need not implement
// 2D plane stress): the law's own model() says so, for any law of the list.
void Parser::check_material_laws(const Scene& scene, const toml::table& root) const {
  const KeySpec<MaterialSpec>* law_key = schema_.material.find("law");
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const BodySpec& b = scene.bodies[i];
    if (b.kind != BodyKind::Solid) continue;
    const MaterialSpec* m = find_material(scene, b.material);
    if (!m) continue;
    try {
      (void)material_model(m->material, dim_, scene.solid.plane_model);
    } catch (const std::invalid_argument& e) {
      const std::string model = dim_ == 3 ? "3D"
                                : scene.solid.plane_model == PlaneModel::PlaneStress ? "2D plane stress"
                                                                                     : "2D plane strain";
      const std::string law = std::get<std::string>(law_key->get(*m, dim_));
      const std::string expected = "a material law that supports " + model;
      const toml::table* mats = root.get_as<toml::table>("material");
      const toml::table* t = mats ? mats->get_as<toml::table>(m->name) : nullptr;
      const std::string path = t ? "material." + m->name + ".law" : "body." + std::to_string(i) + ".material";
      const toml::node& where = t ? node_or_table(*t, "law") : node_or_table(*body_tables_[i], "material");
      fail(where, path,
           path + (t ? " = \"" + law + "\"" : " = \"" + b.material + "\"") + " (used by body '" + b.name +
               "'): " + e.what() + "; expected " + expected,
           expected);
    }
  }
}

void Parser::check_scene(const Scene& scene, const toml::table& root) {
  periodic_axes_ = periodic_axes(scene);
  const int dim = dim_;
  const Real eps = 1e-9 * l0_;
  const auto& dom_t = *root.get_as<toml::table>("domain");
  for (int a = 0; a < dim; ++a) {
    if (!(scene.domain_min_m[a] < scene.domain_max_m[a])) {
      const std::string e = "every component > domain.min_m = " + point_text(scene.domain_min_m, dim);
      fail(node_or_table(dom_t, "max_m"), "domain.max_m",
           "domain.max_m = " + point_text(scene.domain_max_m, dim) + ": expected " + e, e);
    }
  }
  // Periodic axes: an axis of the scene, the period a whole number of l0 (so that the lattice
  // continues across the face) holding twice the largest influence radius plus a skin of one l0.
  for (const std::string& name : scene.domain_periodic) {
    const int a = name == "x" ? 0 : name == "y" ? 1 : 2;
    const Real period = scene.domain_max_m[a] - scene.domain_min_m[a];
    const Real re_l0 = std::max({scene.mps.re_number_density_l0, scene.mps.re_gradient_l0, scene.mps.re_laplacian_l0,
                                 scene.solid.influence_radius_l0});
    std::string problem;
    if (a >= dim) {
      problem = "the scene is " + std::to_string(dim) + "D: it has no axis \"" + name + "\"";
    } else if (std::abs(period / l0_ - std::round(period / l0_)) > 1e-6 * period / l0_) {
      problem = "the period along " + name + ", domain.max_m - domain.min_m = " + format_toml_value(KeyValue{period}) +
                " m, is not a whole number of particle spacings (l0 = " + format_toml_value(KeyValue{l0_}) + " m)";
    } else if (scene.gravity_m_s2[static_cast<std::size_t>(a)] != 0) {
      problem = "gravity has a component along " + name +
                " (a particle wrapping round would jump in potential energy); expected gravity across the periodic axes";
    } else if (period < 2 * (re_l0 + 1) * l0_ - eps) {
      problem = "the period along " + name + ", " + format_toml_value(KeyValue{period}) +
                " m, is shorter than 2 (re + 1) l0 = " + [](Real v) {
                  std::ostringstream o;
                  o.precision(6);
                  o << v;
                  return o.str();
                }(2 * (re_l0 + 1) * l0_) +
                " m (re = " + format_toml_value(KeyValue{re_l0}) +
                " l0, the largest influence radius): a particle would meet two images of a neighbour";
    }
    if (!problem.empty()) {
      const std::string e = "periodic axes of the scene whose period is a whole number of l0, >= 2 (re + 1) l0";
      fail(node_or_table(dom_t, "periodic"), "domain.periodic",
           "domain.periodic = " + format_toml_value(KeyValue{scene.domain_periodic}) + ": " + problem + "; expected " + e,
           e);
    }
  }
  const Box domain{scene.domain_min_m, scene.domain_max_m};
  auto inside = [&](const Box& b) {
    for (int a = 0; a < dim; ++a)
      if (b.lo[a] < domain.lo[a] - eps || b.hi[a] > domain.hi[a] + eps) return false;
    return true;
  };
  auto volume_overlap = [&](const Box& x, const Box& y) {
    for (int a = 0; a < dim; ++a)
      if (std::min(x.hi[a], y.hi[a]) - std::max(x.lo[a], y.lo[a]) <= eps) return false;
    return true;
  };

  if (scene.bodies.empty())
    fail_at(no_line(), "body", "the scene has no bodies: expected at least one [[body]] table",
            "at least one [[body]] table");

  Real particles = 0;  // estimated particle count, for a sanity check on l0
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const BodySpec& b = scene.bodies[i];
    const toml::table& t = *body_tables_[i];
    const std::string path = "body." + std::to_string(i);
    const std::string who = "body '" + b.name + "' (" + path + ")";

    for (std::size_t j = 0; j < i; ++j) {
      if (scene.bodies[j].name == b.name)
        fail(node_or_table(t, "name"), path + ".name",
             path + ".name = \"" + b.name + "\": duplicate body name (body." + std::to_string(j) +
                 " has it too); expected a unique name",
             "a unique name");
    }
    if (b.shape.type == ShapeSpec::Type::Tank && b.kind != BodyKind::Wall)
      fail(node_or_table(t, "kind"), path + ".kind",
           path + ".kind = \"" + (b.kind == BodyKind::Fluid ? "fluid" : "solid") +
               "\": expected \"wall\" for shape = \"tank\" (a tank is made of wall and dummy particles)",
           "\"wall\"");
    if (b.kind == BodyKind::Solid && b.motion == BodyMotion::Rigid && !scene.domain_periodic.empty()) {
      const std::string e = "a domain without periodic axes (a free rigid body that crosses a periodic face is not "
                            "supported yet: its centre is not wrapped)";
      fail(node_or_table(t, "motion"), path + ".motion",
           path + ".motion = \"rigid\": the domain is periodic along " + format_toml_value(KeyValue{scene.domain_periodic}) +
               "; expected " + e,
           e);
    }
    for (const std::string& axis : b.rigid_locked)
      if (axis == "z" && dim == 2) {
        const std::string e = "\"x\", \"y\" or \"rotation\" in a 2D scene";
        fail(node_or_table(t, "rigid_locked"), path + ".rigid_locked",
             path + ".rigid_locked = " + format_toml_value(KeyValue{b.rigid_locked}) +
                 ": the scene is 2D: it has no axis \"z\"; expected " + e,
             e);
      }
    if (b.kind == BodyKind::Solid && b.motion == BodyMotion::Rigid && b.joint != "none") {
      if (!b.rigid_locked.empty()) {
        const std::string e = "rigid_locked = [] with a joint (the joint decides the degrees of freedom)";
        fail(node_or_table(t, "rigid_locked"), path + ".rigid_locked",
             path + ".rigid_locked = " + format_toml_value(KeyValue{b.rigid_locked}) + ": the body has joint = \"" +
                 b.joint + "\"; expected " + e,
             e);
      }
      const int n = b.joint == "hinge" && dim == 2 ? 0 : (b.joint == "hinge" ? 3 : dim);  // the components that count
      Real n2 = 0;
      for (int a = 0; a < n; ++a) n2 += b.joint_axis[static_cast<std::size_t>(a)] * b.joint_axis[static_cast<std::size_t>(a)];
      if (n > 0 && (!(n2 > 0) || !std::isfinite(n2))) {
        const std::string e = "a non-zero direction for the " + b.joint + "'s axis";
        fail(node_or_table(t, "joint_axis"), path + ".joint_axis",
             path + ".joint_axis = " + point_text(b.joint_axis, dim) + ": expected " + e, e);
      }
    }
    if (b.spring_stiffness_n_m > 0 || b.spring_damping_n_s_m > 0) {
      Real n2 = 0;
      for (int a = 0; a < dim; ++a) n2 += b.spring_axis[static_cast<std::size_t>(a)] * b.spring_axis[static_cast<std::size_t>(a)];
      if (!(n2 > 0) || !std::isfinite(n2)) {
        const std::string e = "a non-zero direction for the spring-damper";
        fail(node_or_table(t, "spring_axis"), path + ".spring_axis",
             path + ".spring_axis = " + point_text(b.spring_axis, dim) + ": expected " + e, e);
      }
    }
    if (b.kind == BodyKind::Fluid && !scene.fluid)
      fail(node_or_table(t, "kind"), path + ".kind",
           who + " has kind = \"fluid\" but the scene has no [fluid] table; expected a [fluid] table (it switches "
                 "the fluid model on)",
           "a [fluid] table");

    if (b.shape.type == ShapeSpec::Type::Wedge && b.kind == BodyKind::Wall)
      fail(node_or_table(t, "kind"), path + ".kind",
           path + ".kind = \"wall\": expected \"solid\" or \"fluid\" for shape = \"wedge\" (a rigid wedge is a solid "
                  "body with motion = \"prescribed\")",
           "\"solid\" or \"fluid\"");
    if (b.shape.type == ShapeSpec::Type::Wedge) {
      const Real columns = b.shape.half_span_m / (l0_ * std::cos(b.shape.deadrise_deg * std::numbers::pi / 180));
      if (std::lround(columns) < 1) {
        const std::string e = "at least one particle column (>= l0 cos(deadrise) = " +
                              format_toml_value(KeyValue{l0_ * std::cos(b.shape.deadrise_deg * std::numbers::pi / 180)}) + " m)";
        fail(node_or_table(t, "half_span_m"), path + ".half_span_m",
             path + ".half_span_m = " + format_toml_value(KeyValue{b.shape.half_span_m}) + ": expected " + e, e);
      }
      const Real rows = b.shape.thickness_m / l0_;
      if (std::abs(rows - std::round(rows)) > 1e-6 * rows || std::round(rows) < 1) {
        const std::string e = "a whole number (>= 1) of particle spacings (l0 = " + format_toml_value(KeyValue{l0_}) + " m)";
        fail(node_or_table(t, "thickness_m"), path + ".thickness_m",
             path + ".thickness_m = " + format_toml_value(KeyValue{b.shape.thickness_m}) + ": expected " + e, e);
      }
    }
    if (b.shape.type == ShapeSpec::Type::Polygon || b.shape.type == ShapeSpec::Type::Wedge) {
      if (b.shape.type == ShapeSpec::Type::Polygon) check_polygon(b, t, path);
      if (dim == 3 && !(b.shape.min_m[2] < b.shape.max_m[2])) {
        const std::string e = "z0 < z1";
        fail(node_or_table(t, "z_range_m"), path + ".z_range_m",
             path + ".z_range_m = [" + format_toml_value(KeyValue{b.shape.min_m[2]}) + ", " +
                 format_toml_value(KeyValue{b.shape.max_m[2]}) + "]: expected " + e,
             e);
      }
    } else if (b.shape.type == ShapeSpec::Type::Box || b.shape.type == ShapeSpec::Type::Tank) {
      for (int a = 0; a < dim; ++a) {
        if (!(b.shape.min_m[a] < b.shape.max_m[a])) {
          const std::string e = "every component > " + path + ".min_m = " + point_text(b.shape.min_m, dim);
          fail(node_or_table(t, "max_m"), path + ".max_m",
               path + ".max_m = " + point_text(b.shape.max_m, dim) + ": expected " + e + " (min_m must be < max_m)", e);
        }
      }
    }

    const Box box = occupied_box(b);
    if (!inside(box)) {
      const ShapeSpec::Type type = b.shape.type;
      const std::string key = type == ShapeSpec::Type::Polygon                                       ? "vertices_m"
                              : type == ShapeSpec::Type::Wedge                                       ? "keel_m"
                              : type == ShapeSpec::Type::Cylinder || type == ShapeSpec::Type::Sphere ? "center_m"
                              : type == ShapeSpec::Type::Stl                                         ? "file"
                                                                                                     : "max_m";
      std::string what = box_text(box, dim);
      if (type == ShapeSpec::Type::Tank)
        what += " (inner box grown by (wall_layers + dummy_layers) l0 for the walls)";
      if (type == ShapeSpec::Type::Stl) {
        // A surface in millimetres read as metres is 1000x too large: say so.
        Real size = 0, room = 0;
        for (int a = 0; a < dim; ++a)
          size = std::max(size, box.hi[a] - box.lo[a]), room = std::max(room, domain.hi[a] - domain.lo[a]);
        what += size > 10 * room ? " — the surface is " + format_toml_value(KeyValue{size}) +
                                        " m across, over 10x the domain: is the file in millimetres (units = \"mm\")?"
                                  : " (the STL's vertices in metres, plus translate_m)";
      }
      const std::string e = "a body inside the domain " + box_text(domain, dim);
      fail(node_or_table(t, key), path + "." + key, who + " lies outside the domain: its box " + what + "; expected " + e,
           e);
    }
    Real cells = 1;
    for (int a = 0; a < dim; ++a) cells *= (box.hi[a] - box.lo[a]) / l0_ + 1;
    particles += cells;
  }

  // Overlaps: bounding boxes of bodies must not share volume; a tank's inner box may hold others.
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const BodySpec& bi = scene.bodies[i];
      const BodySpec& bj = scene.bodies[j];
      // a fluid that fills around the other bodies may overlap solid and wall bodies
      auto around = [](const BodySpec& f, const BodySpec& o) { return f.kind == BodyKind::Fluid && f.fill_around && o.kind != BodyKind::Fluid; };
      if (around(bi, bj) || around(bj, bi)) continue;
      const bool ti = bi.shape.type == ShapeSpec::Type::Tank, tj = bj.shape.type == ShapeSpec::Type::Tank;
      const Box oi = occupied_box(bi), oj = occupied_box(bj);
      bool overlap = false;
      std::string detail = "their bounding boxes intersect";
      if (ti != tj) {
        // Non-tank X against tank T: the part of X inside T's outer box must lie in T's inner box.
        const BodySpec& tank = ti ? bi : bj;
        const Box x = ti ? oj : oi;
        const Box outer = occupied_box(tank), inner = inner_box(tank);
        Box cut = x;
        for (int a = 0; a < dim; ++a) cut.lo[a] = std::max(x.lo[a], outer.lo[a]), cut.hi[a] = std::min(x.hi[a], outer.hi[a]);
        if (volume_overlap(x, outer)) {
          for (int a = 0; a < dim; ++a)
            if (cut.lo[a] < inner.lo[a] - eps || cut.hi[a] > inner.hi[a] + eps) overlap = true;
        }
        detail = "it reaches into the wall layers of tank '" + tank.name + "' (whose inner box is " +
                 box_text(inner, dim) + ")";
      } else {
        overlap = volume_overlap(oi, oj);
      }
      if (overlap) {
        const std::string e = "bodies that do not overlap";
        fail_at(locate(body_tables_[i]->source(), "body." + std::to_string(i)), "body." + std::to_string(i),
                "body '" + bi.name + "' (body." + std::to_string(i) + ") overlaps body '" + bj.name + "' (body." +
                    std::to_string(j) + "): " + detail + "; expected " + e,
                e);
      }
    }
  }

  constexpr Real max_particles = static_cast<Real>(std::numeric_limits<Index>::max());
  if (particles > max_particles) {
    const auto* sim = root.get_as<toml::table>("simulation");
    std::ostringstream msg;
    msg.precision(3);
    msg << "simulation.particle_spacing_m = " << format_toml_value(KeyValue{l0_}) << ": the bodies would hold about "
        << particles << " particles, more than the " << max_particles
        << " a 32-bit particle index can number; expected a larger spacing (is it in metres?)";
    fail(node_or_table(*sim, "particle_spacing_m"), "simulation.particle_spacing_m", msg.str(), "a larger spacing");
  }

  for (std::size_t i = 0; i < scene.probes.size(); ++i) {
    const ProbeSpec& p = scene.probes[i];
    const toml::table& t = *probe_tables_[i];
    const std::string path = "probe." + std::to_string(i);
    for (std::size_t j = 0; j < i; ++j) {
      if (scene.probes[j].name == p.name)
        fail(node_or_table(t, "name"), path + ".name",
             path + ".name = \"" + p.name + "\": duplicate probe name (probe." + std::to_string(j) +
                 " has it too); expected a unique name",
             "a unique name");
    }
    const bool needs_body = p.quantity == "force" || p.quantity == "impulse" || p.quantity == "max_pressure" ||
                            p.quantity == "rigid_body";
    if (needs_body && p.body.empty()) {
      const std::string e = p.quantity == "rigid_body" ? "the name of the solid body whose motion it records"
                                                       : "the name of the body the fluid pushes on";
      fail(node_or_table(t, "body"), path + ".body", "missing required key '" + path + ".body' (" + e + ")", e);
    }
    if (!p.body.empty()) {
      // force, impulse: a wall or solid body; max_pressure and an attached pressure probe: a solid body.
      const bool solid_only = !(p.quantity == "force" || p.quantity == "impulse");
      const auto b = std::find_if(scene.bodies.begin(), scene.bodies.end(), [&](const BodySpec& s) { return s.name == p.body; });
      const bool ok = b != scene.bodies.end() && b->kind != BodyKind::Fluid && !(solid_only && b->kind != BodyKind::Solid);
      if (!ok) {
        std::string names;
        for (const auto& s : scene.bodies)
          if (s.kind == BodyKind::Solid || (!solid_only && s.kind == BodyKind::Wall))
            names += (names.empty() ? "\"" : ", \"") + s.name + "\"";
        const std::string e = std::string(solid_only ? "the name of a solid body" : "the name of a wall or solid body") +
                              (names.empty() ? std::string() : " (" + names + ")");
        const std::string why = b == scene.bodies.end() ? "no such body" : b->kind == BodyKind::Fluid ? "a fluid body" : "a wall body";
        fail(node_or_table(t, "body"), path + ".body", path + ".body = \"" + p.body + "\": " + why + "; expected " + e, e);
      }
    }
    if (p.quantity == "deflection" || p.quantity == "strain") {
      Real n2 = 0;
      for (int a = 0; a < dim; ++a) n2 += p.direction[static_cast<std::size_t>(a)] * p.direction[static_cast<std::size_t>(a)];
      if (!(n2 > 0) || !std::isfinite(n2)) {
        const std::string e = "a non-zero vector";
        fail(node_or_table(t, "direction"), path + ".direction",
             path + ".direction = " + point_text(p.direction, dim) + ": expected " + e, e);
      }
    }
    if (!inside(Box{p.position_m, p.position_m})) {
      const std::string e = "a point inside the domain " + box_text(domain, dim);
      fail(node_or_table(t, "position_m"), path + ".position_m",
           path + ".position_m = " + point_text(p.position_m, dim) + ": expected " + e, e);
    }
  }
}

void Parser::check_solid_regions(const Scene& scene) const {
  // [[constraint]] and [[load]]: the body exists and is solid, the region is a proper box.
  const int dim = dim_;
  auto check = [&](const std::string& table, std::size_t i, const toml::table& t, const std::string& body,
                   const Point& lo, const Point& hi) {
    const std::string path = table + "." + std::to_string(i);
    const auto it = std::find_if(scene.bodies.begin(), scene.bodies.end(), [&](const BodySpec& b) { return b.name == body; });
    std::vector<std::string> solids;
    for (const auto& b : scene.bodies)
      if (b.kind == BodyKind::Solid) solids.push_back("\"" + b.name + "\"");
    const std::string e = solids.empty() ? "the name of a solid body (the scene has none)"
                                         : "the name of a solid body (" + join(solids, ", ") + ")";
    if (it == scene.bodies.end() || it->kind != BodyKind::Solid)
      fail(node_or_table(t, "body"), path + ".body",
           path + ".body = \"" + body + "\": " + (it == scene.bodies.end() ? "no such body" : "not a solid body") +
               "; expected " + e,
           e);
    if (it->motion != BodyMotion::Free) {
      const bool prescribed = it->motion == BodyMotion::Prescribed, rigid = it->motion == BodyMotion::Rigid;
      const std::string ex = std::string("a body with motion = \"free\" (every particle of a ") +
                             (prescribed ? "prescribed body already moves with its velocity_m_s)"
                              : rigid    ? "rigid body moves with the body as a whole)"
                                         : "fixed body is already held in place)");
      fail(node_or_table(t, "body"), path + ".body",
           path + ".body = \"" + body + "\": the body has motion = \"" +
               (prescribed ? "prescribed" : rigid ? "rigid" : "fixed") + "\"; expected " + ex,
           ex);
    }
    for (int a = 0; a < dim; ++a) {
      if (!(lo[a] <= hi[a])) {
        const std::string ex = "every component >= " + path + ".min_m = " + point_text(lo, dim);
        fail(node_or_table(t, "max_m"), path + ".max_m", path + ".max_m = " + point_text(hi, dim) + ": expected " + ex, ex);
      }
    }
  };
  for (std::size_t i = 0; i < scene.constraints.size(); ++i) {
    const ConstraintSpec& c = scene.constraints[i];
    check("constraint", i, *constraint_tables_[i], c.body, c.min_m, c.max_m);
  }
  // A tether holds a free rigid body (solid/rigid_body.hpp).
  for (std::size_t i = 0; i < scene.tethers.size(); ++i) {
    const TetherSpec& th = scene.tethers[i];
    const std::string path = "tether." + std::to_string(i);
    const auto it = std::find_if(scene.bodies.begin(), scene.bodies.end(), [&](const BodySpec& b) { return b.name == th.body; });
    if (it == scene.bodies.end() || it->kind != BodyKind::Solid || it->motion != BodyMotion::Rigid) {
      std::vector<std::string> rigid;
      for (const auto& b : scene.bodies)
        if (b.kind == BodyKind::Solid && b.motion == BodyMotion::Rigid) rigid.push_back("\"" + b.name + "\"");
      const std::string e = rigid.empty() ? "the name of a solid body with motion = \"rigid\" (the scene has none)"
                                          : "the name of a solid body with motion = \"rigid\" (" + join(rigid, ", ") + ")";
      const std::string why = it == scene.bodies.end()       ? "no such body"
                              : it->kind != BodyKind::Solid ? "not a solid body"
                                                            : "not a free rigid body";
      fail(node_or_table(*tether_tables_[i], "body"), path + ".body",
           path + ".body = \"" + th.body + "\": " + why + "; expected " + e, e);
    }
  }
  for (std::size_t i = 0; i < scene.loads.size(); ++i) {
    const LoadSpec& l = scene.loads[i];
    check("load", i, *load_tables_[i], l.body, l.min_m, l.max_m);
    if (l.ramp_time_s != scene.loads[0].ramp_time_s) {
      const std::string e = "the ramp time of load.0 (" + format_toml_value(KeyValue{scene.loads[0].ramp_time_s}) + ")";
      fail(node_or_table(*load_tables_[i], "ramp_time_s"), "load." + std::to_string(i) + ".ramp_time_s",
           "load." + std::to_string(i) + ".ramp_time_s = " + format_toml_value(KeyValue{l.ramp_time_s}) +
               ": every load shares one ramp; expected " + e,
           e);
    }
  }
}

// ---- resolved TOML ----------------------------------------------------------------------------------

template <class S>
void emit_keys(std::ostringstream& out, const TableSchema<S>& schema, const S& s, int dim) {
  for (const auto& k : schema.keys) {
    if (k.only_dimension != 0 && k.only_dimension != dim) continue;
    if (k.when) {
      const KeySpec<S>* c = schema.find(k.when->key);
      const KeyValue v = c ? c->get(s, dim) : KeyValue{};
      const auto* str = std::get_if<std::string>(&v);
      if (!str || std::find(k.when->values.begin(), k.when->values.end(), *str) == k.when->values.end()) continue;
    }
    const KeyValue v = k.get(s, dim);
    if (k.omit_default && v == k.get(S{}, dim)) continue;
    // An optional text key left empty (e.g. probe.body of a fixed pressure probe) is not written.
    if (const auto* text = std::get_if<std::string>(&v); text && text->empty() && !k.required) continue;
    out << k.name << " = " << format_toml_value(v) << "\n";
  }
}

// Every key of the table has its default value (members that are not keys, such as the gravity
// and kernel the parser fills into SolidSpec, do not count).
template <class S>
bool keys_at_default(const TableSchema<S>& schema, const S& s, int dim) {
  const S defaults{};
  return std::all_of(schema.keys.begin(), schema.keys.end(),
                     [&](const KeySpec<S>& k) { return k.get(s, dim) == k.get(defaults, dim); });
}

}  // namespace

std::string resolved_scene_toml(const Scene& scene) {
  const SceneSchema schema = make_scene_schema();
  const int dim = scene.dimension;
  std::ostringstream out;
  out << "# Scene with every default filled in (written by mpsfsi; see docs/scenes.md).\n";
  out << "\n[simulation]\n";
  emit_keys(out, schema.simulation, scene, dim);
  out << "\n[domain]\n";
  emit_keys(out, schema.domain, scene, dim);
  out << "\n[time_step]\n";
  emit_keys(out, schema.time_step, scene.time_step, dim);
  out << "\n[mps]\n";
  emit_keys(out, schema.mps, scene.mps, dim);
  if (scene.fluid) {
    out << "\n[fluid]\n";
    emit_keys(out, schema.fluid, *scene.fluid, dim);
  }
  // [solid] when a body is solid or the table changed a default (so the scene round-trips).
  if (std::any_of(scene.bodies.begin(), scene.bodies.end(), [](const BodySpec& b) { return b.kind == BodyKind::Solid; }) ||
      !keys_at_default(schema.solid, scene.solid, dim)) {
    out << "\n[solid]\n";
    emit_keys(out, schema.solid, scene.solid, dim);
  }
  // [coupling] when the scene is coupled (a fluid and a solid body) or the table changed a default.
  if ((scene.fluid && std::any_of(scene.bodies.begin(), scene.bodies.end(),
                                  [](const BodySpec& b) { return b.kind == BodyKind::Solid; })) ||
      !(scene.coupling == CouplingSpec{})) {
    out << "\n[coupling]\n";
    emit_keys(out, schema.coupling, scene.coupling, dim);
  }
  if (scene.contact.enabled) {
    out << "\n[contact]\n";
    emit_keys(out, schema.contact, scene.contact, dim);
  }
  for (const auto& m : scene.materials) {
    out << "\n[material." << (is_bare_key(m.name) ? m.name : format_toml_value(KeyValue{m.name})) << "]\n";
    emit_keys(out, schema.material, m, dim);
  }
  for (const auto& b : scene.bodies) {
    out << "\n[[body]]\n";
    emit_keys(out, schema.body, b, dim);
  }
  for (const auto& p : scene.probes) {
    out << "\n[[probe]]\n";
    emit_keys(out, schema.probe, p, dim);
  }
  for (const auto& c : scene.constraints) {
    out << "\n[[constraint]]\n";
    emit_keys(out, schema.constraint, c, dim);
  }
  for (const auto& l : scene.loads) {
    out << "\n[[load]]\n";
    emit_keys(out, schema.load, l, dim);
  }
  for (const auto& t : scene.tethers) {
    out << "\n[[tether]]\n";
    emit_keys(out, schema.tether, t, dim);
  }
  out << "\n[output]\n";
  emit_keys(out, schema.output, scene.output, dim);
  out << "\n[health]\n";
  emit_keys(out, schema.health, scene.health, dim);
  return out.str();
}

Scene parse_scene_string(std::string_view text, const std::string& file_label, const std::vector<std::string>& overrides) {
  Parser parser(file_label);
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(file_label));
  } catch (const toml::parse_error& e) {
    parser.fail_at({file_label, static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column), {}},
                   "", "TOML syntax error: " + std::string(e.description()), "valid TOML");
  }
  parser.apply_overrides(root, overrides);
  return parser.build(root);
}

Scene parse_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError({path, 0, 0, {}}, "", "cannot open the scene file", "a readable TOML file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene_string(text.str(), path, overrides);
}

}  // namespace mpsfsi

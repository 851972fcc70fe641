// SPDX-License-Identifier: MIT
// Reads a TOML scene file into a validated Scene (scene/scene.hpp). Every key, unit, default and
// range comes from the schema in scene/scene_schema.hpp; the format is described in docs/scenes.md.
//
// Every problem with the input (TOML syntax, unknown key, wrong type, value out of range, missing
// key, geometry that does not fit) is reported as a SceneError naming file, line, column and key;
// no input makes the parser crash.
#pragma once

#include "scene/scene.hpp"
#include "scene/scene_error.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace mpsfsi {

/// Parses and validates the scene file at `path`. Each override is `dotted.key=value`, the value
/// written as TOML (`simulation.particle_spacing_m=0.002`, `output.vtk=false`,
/// `simulation.gravity_m_s2=[0,-9.81]`, `body.0.velocity_m_s=[1,0]` for the first [[body]]); a value
/// that is not valid TOML is taken as a string (`simulation.name=dam`). Overrides are applied in
/// order, before validation. Throws SceneError.
[[nodiscard]] Scene parse_scene_file(const std::string& path, const std::vector<std::string>& overrides = {});

/// Same, from text in memory; `file_label` names it in messages and in Scene::file.
[[nodiscard]] Scene parse_scene_string(std::string_view text, const std::string& file_label,
                                       const std::vector<std::string>& overrides = {});

/// The scene as TOML with every default filled in (what Scene::resolved_toml holds). Parsing it
/// gives back the same Scene.
[[nodiscard]] std::string resolved_scene_toml(const Scene& scene);

/// The material a solid body refers to (a [material.NAME] table or a preset that a body uses);
/// nullptr if the scene has none of that name.
[[nodiscard]] const MaterialSpec* find_material(const Scene& scene, const std::string& name);

/// Optimal-string-alignment edit distance (insertions, deletions, substitutions, transpositions),
/// used for "did you mean" suggestions.
[[nodiscard]] int edit_distance(std::string_view a, std::string_view b);

}  // namespace mpsfsi

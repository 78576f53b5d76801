// language_vocabularies.hpp — the vocabularies the language tests parse against: real DEM, SPH
// and LabSphere data sets built by libcompute/simulators, and a hand-made one.
#pragma once

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/labsphere/labsphere_data.hpp"
#include "libcompute/simulators/sph/sph_data.hpp"
#include "libcompute/steering/language.hpp"

namespace viper::steering::vocabularies {

// The selection attribute the operations add to every selectable group (operations.hpp).
inline void add_selected(DataSet& set, const char* group) {
    auto& g = set.group(group);
    if (!g.has_attribute("selected"))
        g.add_attribute("selected", ElementType::UInt, 0u);
}

// Two DEM data sets, "pour" (active) and "drop", spheres selectable.
inline DataSets dem_sets() {
    DataSets sets;
    for (const char* name : {"pour", "drop"}) {
        auto& set = dem::make_dem_data_set(sets.add(name));
        dem::add_material(set, {});
        dem::add_sphere(set, {.position = {0, 1, 0}});
        dem::add_box_walls(set, {-1, -1, -1}, {1, 1, 1});
        add_selected(set, dem::kSpheres);
    }
    return sets;
}
inline Vocabulary dem_words() {
    return vocabulary_of(dem_sets());
}

// An SPH dam break: particles selectable and addable.
inline Vocabulary sph_words() {
    DataSets sets;
    auto& set = sets.add("dam break");
    sph::make_sph_data_set(set, sph::fluid_for_spacing(0.05, 20.0));
    sph::add_lattice_block(set, {0, 0, 0}, {0.2, 0.2, 0.2}, 0.05);
    add_selected(set, sph::kFluid);
    return vocabulary_of(sets);
}

// LabSphere: DEM with a double-sphere boundary, wedges and sinks, all selectable.
inline Vocabulary labsphere_words() {
    DataSets sets;
    auto& set = dem::make_dem_data_set(sets.add("labyrinth"));
    dem::add_material(set, {});
    dem::add_sphere(set, {.position = {0, 0.5, 0}, .radius = 0.05});
    labsphere::set_double_sphere_boundary(set, {.inner_radius = 0.2, .outer_radius = 1});
    labsphere::add_wedge(set, {.a = {0, 0, 0}, .b = {1, 0, 0}, .c = {0, 1, 0}});
    labsphere::add_sink(set,
                        {.position = {0, -0.5, 0}, .radius = 0.1, .strength = 1, .range = 0.3});
    for (const char* group : {dem::kSpheres, labsphere::kWedges, labsphere::kSinks})
        add_selected(set, group);
    return vocabulary_of(sets);
}

// A hand-made vocabulary: names the simulators do not use, spoken forms given explicitly.
inline Vocabulary hand_words() {
    Vocabulary words;
    words.types = {
        {"sphere",
         {{"radius", {}, ElementType::Float},
          {"velocity", {}, ElementType::Float3},
          {"colour_index", {"colour"}, ElementType::UInt},
          {"charge", {}, ElementType::Int},
          {"spin", {}, ElementType::Float2},
          {"selected", {}, ElementType::UInt}},
         true},
        {"box", {{"size", {}, ElementType::Float3}, {"selected", {}, ElementType::UInt}}, false},
        {"plane", {{"normal", {}, ElementType::Float3}}, false},
    };
    words.material_attributes = {{"density", {}, ElementType::Float},
                                 {"restitution", {"bounciness"}, ElementType::Float}};
    words.parameters = {{"dt", {"time step"}, ElementType::Float},
                        {"gravity", {}, ElementType::Float3},
                        {"colour_bins", {"number of colours"}, ElementType::UInt},
                        {"rotation", {}, ElementType::Quaternion}};
    words.data_sets = {"lab, wet", "lab 2", "Pour"};
    return words;
}

}  // namespace viper::steering::vocabularies

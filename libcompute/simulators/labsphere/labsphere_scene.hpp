// labsphere_scene.hpp — the LabSphere scene: a labyrinth of wedges between two spheres
// (thesis §7.1; docs/labsphere.md), and the "labsphere" section of scene files.
//
// The maze lives on a latitude/longitude grid of the shell between the boundary spheres:
// `bands` latitude bands between ±max_latitude, `sectors` longitude sectors. Cells are
// spherical quadrilaterals whose sides are great-circle arcs; each wall between two cells is one
// wedge, a triangle from the domain centre out to two corner rays, whose far edge lies outside
// the outer sphere (thesis fig. 27). A randomized depth-first search (seeded) opens passages
// along a spanning tree of the cells, so every cell — every sink — is reachable from the start
// cell, by exactly one path. The polar caps are closed off.
//
//   auto maze = labsphere::generate_maze({.seed = 7});
//   std::string json = labsphere::scene_json(maze);   // a normal scene file: viper run it
//
// Determinism: the same settings give the same maze and the same file on every platform (own
// integer draws from std::mt19937_64, no std::*_distribution).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/simulators/labsphere/labsphere_data.hpp"
#include "libcompute/simulators/scene/json_reader.hpp"

namespace viper::labsphere {

struct MazeSettings {
    std::uint64_t seed = 1;
    unsigned bands = 2;        // latitude bands
    unsigned sectors = 6;      // longitude sectors
    double max_latitude = 50;  // degrees; the caps beyond are walled off
    double inner_radius = 3;   // boundary spheres around the origin
    double outer_radius = 4;
    double sphere_radius = 0.25;  // the player spheres
    unsigned players = 3;
    unsigned sinks = 2;           // in the cells farthest (along the maze) from the start
    double sink_radius = 0.6;     // capture radius (>= 2 sphere radii: see docs/labsphere.md)
    double sink_strength = 0.05;  // N·m²
    double sink_range = 1.5;
    double gravity = 10;  // |g|; the scene starts with g towards the start cell
    double dt = 1e-3;     // t_c/25 of the sphere–sphere contacts below
    // One material for spheres, wedges and boundary: light (m = 65 g at R = 0.25) and soft,
    // so a game-sized time step resolves the contacts; ζ ≈ 0.2 for sphere–wall impacts.
    dem::Material material{.density = 1.f,
                           .stiffness = 500.f,
                           .normal_damping = 2.f,
                           .tangential_damping = 1.f,
                           .friction = 0.3f};
};

struct Maze {
    MazeSettings settings;
    // Cell (band, sector) has index band * sectors + sector; band 0 is the southernmost.
    std::size_t cell_count() const { return std::size_t{settings.bands} * settings.sectors; }
    // open[cell] lists the cells it has a passage to (ascending).
    std::vector<std::vector<std::size_t>> open;
    std::size_t start = 0;
    std::vector<std::size_t> sink_cells;
    std::vector<Wedge> walls;  // one wedge per closed side, caps included

    // Unit vector from the centre through the middle of a cell.
    std::array<double, 3> cell_direction(std::size_t cell) const;
    // The cell a point belongs to (clamped to the grid: caps map to the nearest band).
    std::size_t cell_of(const std::array<double, 3>& point) const;
    // The cells from `from` to `to` along the passages, both included.
    std::vector<std::size_t> path(std::size_t from, std::size_t to) const;
    // Cells reachable from `from` through passages (for the solvability check).
    std::size_t reachable_from(std::size_t from) const;
    // Where spheres rest in a cell: on the outer sphere, R_sphere inside it.
    std::array<double, 3> resting_point(std::size_t cell) const;
};

// Error when the settings cannot make a maze (too few cells, radii out of order, a shell gap
// narrower than a sphere, a sink radius below 2 sphere radii, ...), naming the setting.
Maze generate_maze(const MazeSettings& settings);

// Adds the boundary, the walls, the sinks and the players to a DEM data set made by
// dem::make_dem_data_set with one material (index 0).
void add_maze(DataSet& data_set, const Maze& maze);

// A complete scene file (docs/scene-format.md) with a "labsphere" section.
std::string scene_json(const Maze& maze, std::string_view name = "labsphere");

// Reads a data set's "labsphere" section (docs/scene-format.md) into `data_set`:
// {"boundary": {...}, "wedges": [...], "sinks": [...]}. `material(owner, key)` resolves an
// optional material name (the scene's default when absent). Errors name the JSON path.
void read_labsphere_section(
    const scene::JsonNode& node, DataSet& data_set,
    const std::function<std::uint32_t(const scene::JsonNode&, std::string_view)>& material);

}  // namespace viper::labsphere

#include "libcompute/simulators/labsphere/labsphere_scene.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <random>

#include <nlohmann/json.hpp>

#include "libcompute/runtime/error.hpp"

namespace viper::labsphere {

namespace {

using Vec = std::array<double, 3>;

double radians(double degrees) {
    return degrees * std::numbers::pi / 180.0;
}

// y is "up" (the default gravity is −y): latitude from the xz-plane towards +y.
Vec unit(double latitude, double longitude) {
    return {std::cos(latitude) * std::cos(longitude), std::sin(latitude),
            std::cos(latitude) * std::sin(longitude)};
}

Vec scaled(const Vec& v, double s) {
    return {v[0] * s, v[1] * s, v[2] * s};
}

Vec cross(const Vec& a, const Vec& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double dot(const Vec& a, const Vec& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

struct Grid {
    unsigned bands, sectors;
    double latitude_step, longitude_step, max_latitude;
    double latitude(unsigned k) const { return -max_latitude + k * latitude_step; }  // k = 0..bands
    double longitude(unsigned j) const { return (j % sectors) * longitude_step; }
};

Grid grid_of(const MazeSettings& s) {
    const double max_latitude = radians(s.max_latitude);
    return {s.bands, s.sectors, 2 * max_latitude / s.bands, 2 * std::numbers::pi / s.sectors,
            max_latitude};
}

// The wall through the rays of two grid corners: the triangle from the centre out to distance
// `reach` along both, so its far edge is outside the outer sphere (thesis fig. 27).
Wedge wall(const Vec& first, const Vec& second, double reach, std::uint32_t material) {
    return {{0, 0, 0}, scaled(first, reach), scaled(second, reach), material};
}

void validate(const MazeSettings& s) {
    const auto fail = [](const std::string& what) { throw Error("LabSphere maze: " + what); };
    if (s.bands < 1 || s.sectors < 3 || s.bands * s.sectors < 2)
        fail("needs bands >= 1 and sectors >= 3 (got " + std::to_string(s.bands) + " x " +
             std::to_string(s.sectors) + ")");
    if (!(s.max_latitude > 0 && s.max_latitude < 85))
        fail("max_latitude must be in (0, 85) degrees");
    if (!(s.sphere_radius > 0) || !(s.inner_radius > 0) ||
        !(s.outer_radius - s.inner_radius > 2.2 * s.sphere_radius))
        fail("the shell between inner_radius and outer_radius must be wider than 2.2 sphere radii");
    if (!(s.sink_radius >= 2 * s.sphere_radius))
        fail(
            "sink_radius must be >= 2 sphere radii, so a sphere is captured before it touches "
            "a captured one (docs/labsphere.md)");
    if (!(s.sink_range >= s.sink_radius))
        fail("sink_range must be >= sink_radius");
    if (s.sinks < 1 || s.sinks >= s.bands * s.sectors)
        fail("needs 1 <= sinks < cells");
    if (s.players < 1)
        fail("needs at least one player sphere");
}

}  // namespace

std::array<double, 3> Maze::cell_direction(std::size_t cell) const {
    const auto g = grid_of(settings);
    const auto band = static_cast<unsigned>(cell / settings.sectors);
    const auto sector = static_cast<unsigned>(cell % settings.sectors);
    return unit(g.latitude(band) + 0.5 * g.latitude_step,
                g.longitude(sector) + 0.5 * g.longitude_step);
}

std::array<double, 3> Maze::resting_point(std::size_t cell) const {
    return scaled(cell_direction(cell), settings.outer_radius - settings.sphere_radius);
}

std::size_t Maze::cell_of(const std::array<double, 3>& p) const {
    const auto g = grid_of(settings);
    // Meridian walls are exact half-planes: the sector follows from the longitude.
    double longitude = std::atan2(p[2], p[0]);
    if (longitude < 0)
        longitude += 2 * std::numbers::pi;
    const auto sector =
        std::min(static_cast<unsigned>(longitude / g.longitude_step), settings.sectors - 1);
    // Latitude walls are great-circle arcs between the corners: count the planes below p.
    unsigned band = 0;
    const Vec pole{0, 1, 0};
    for (unsigned k = 1; k < settings.bands; ++k) {
        const Vec n = cross(unit(g.latitude(k), g.longitude(sector)),
                            unit(g.latitude(k), g.longitude(sector + 1)));
        if (dot(p, n) * dot(pole, n) > 0)
            band = k;
    }
    return std::size_t{band} * settings.sectors + sector;
}

std::vector<std::size_t> Maze::path(std::size_t from, std::size_t to) const {
    std::vector<std::size_t> previous(cell_count(), cell_count());
    std::deque<std::size_t> queue{from};
    previous[from] = from;
    while (!queue.empty()) {
        const auto cell = queue.front();
        queue.pop_front();
        for (const auto next : open[cell]) {
            if (previous[next] == cell_count()) {
                previous[next] = cell;
                queue.push_back(next);
            }
        }
    }
    if (previous[to] == cell_count())
        return {};
    std::vector<std::size_t> cells{to};
    while (cells.back() != from)
        cells.push_back(previous[cells.back()]);
    std::reverse(cells.begin(), cells.end());
    return cells;
}

std::size_t Maze::reachable_from(std::size_t from) const {
    std::size_t count = 0;
    for (std::size_t cell = 0; cell < cell_count(); ++cell)
        count += !path(from, cell).empty();
    return count;
}

Maze generate_maze(const MazeSettings& s) {
    validate(s);
    Maze maze;
    maze.settings = s;
    const auto g = grid_of(s);
    const std::size_t cells = maze.cell_count();
    const auto index = [&](unsigned band, unsigned sector) {
        return std::size_t{band} * s.sectors + sector % s.sectors;
    };
    const auto neighbours = [&](std::size_t cell) {
        const auto band = static_cast<unsigned>(cell / s.sectors);
        const auto sector = static_cast<unsigned>(cell % s.sectors);
        std::vector<std::size_t> out{index(band, sector + s.sectors - 1), index(band, sector + 1)};
        if (band > 0)
            out.push_back(index(band - 1, sector));
        if (band + 1 < s.bands)
            out.push_back(index(band + 1, sector));
        return out;
    };

    // Randomized depth-first search: a spanning tree, so every cell is reachable (one path).
    maze.open.assign(cells, {});
    std::mt19937_64 random(s.seed);
    std::vector<bool> visited(cells, false);
    std::vector<std::size_t> stack{maze.start};
    visited[maze.start] = true;
    while (!stack.empty()) {
        const auto cell = stack.back();
        std::vector<std::size_t> fresh;
        for (const auto next : neighbours(cell))
            if (!visited[next] && std::find(fresh.begin(), fresh.end(), next) == fresh.end())
                fresh.push_back(next);
        if (fresh.empty()) {
            stack.pop_back();
            continue;
        }
        const auto next = fresh[random() % fresh.size()];
        visited[next] = true;
        maze.open[cell].push_back(next);
        maze.open[next].push_back(cell);
        stack.push_back(next);
    }
    for (auto& list : maze.open)
        std::sort(list.begin(), list.end());

    // Sinks in the cells deepest along the tree (ties: the lower index).
    std::vector<std::size_t> depth(cells);
    for (std::size_t cell = 0; cell < cells; ++cell)
        depth[cell] = maze.path(maze.start, cell).size();
    std::vector<std::size_t> order(cells);
    for (std::size_t cell = 0; cell < cells; ++cell)
        order[cell] = cell;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return depth[a] > depth[b]; });
    maze.sink_cells.assign(order.begin(), order.begin() + s.sinks);

    // Walls: every closed side between neighbours, then both caps.
    const double widest = std::max(g.latitude_step, g.longitude_step);
    const double reach = 1.25 * s.outer_radius / std::cos(0.5 * widest);
    const auto is_open = [&](std::size_t a, std::size_t b) {
        return std::binary_search(maze.open[a].begin(), maze.open[a].end(), b);
    };
    for (unsigned band = 0; band < s.bands; ++band) {
        for (unsigned sector = 0; sector < s.sectors; ++sector) {
            const auto cell = index(band, sector);
            // Side towards sector + 1: the meridian at longitude(sector + 1).
            if (!is_open(cell, index(band, sector + 1)))
                maze.walls.push_back(wall(unit(g.latitude(band), g.longitude(sector + 1)),
                                          unit(g.latitude(band + 1), g.longitude(sector + 1)),
                                          reach, 0));
            // Side towards band + 1 (or the northern cap): the arc at latitude(band + 1).
            if (band + 1 == s.bands || !is_open(cell, index(band + 1, sector)))
                maze.walls.push_back(wall(unit(g.latitude(band + 1), g.longitude(sector)),
                                          unit(g.latitude(band + 1), g.longitude(sector + 1)),
                                          reach, 0));
            if (band == 0)  // the southern cap
                maze.walls.push_back(wall(unit(g.latitude(0), g.longitude(sector)),
                                          unit(g.latitude(0), g.longitude(sector + 1)), reach, 0));
        }
    }
    return maze;
}

void add_maze(DataSet& data_set, const Maze& maze) {
    const auto& s = maze.settings;
    set_double_sphere_boundary(data_set, {{0, 0, 0}, s.inner_radius, s.outer_radius, 0});
    for (const Wedge& w : maze.walls)
        add_wedge(data_set, w);
    // Players in the start cell, in a row along the cell's longitude tangent, mid-shell.
    const auto g = grid_of(s);
    const auto direction = maze.cell_direction(maze.start);
    const double longitude =
        g.longitude(static_cast<unsigned>(maze.start % s.sectors)) + 0.5 * g.longitude_step;
    const Vec tangent{-std::sin(longitude), 0, std::cos(longitude)};
    const double mid = 0.5 * (s.inner_radius + s.outer_radius);
    for (unsigned p = 0; p < s.players; ++p) {
        const double offset = (double(p) - 0.5 * (s.players - 1)) * 2.5 * s.sphere_radius;
        dem::Sphere sphere;
        for (int c = 0; c < 3; ++c)
            sphere.position[c] = mid * direction[c] + offset * tangent[c];
        sphere.radius = s.sphere_radius;
        dem::add_sphere(data_set, sphere);
    }
    for (const auto cell : maze.sink_cells)
        add_sink(data_set,
                 {maze.resting_point(cell), s.sink_radius, s.sink_strength, s.sink_range});
}

std::string scene_json(const Maze& maze, std::string_view name) {
    using json = nlohmann::ordered_json;  // keys in the order written: version first
    const auto& s = maze.settings;
    const auto vec = [](const Vec& v) { return json::array({v[0], v[1], v[2]}); };
    json wedges = json::array();
    for (const Wedge& w : maze.walls)
        wedges.push_back({{"corners", json::array({vec(w.a), vec(w.b), vec(w.c)})}});
    json sinks = json::array();
    for (const auto cell : maze.sink_cells)
        sinks.push_back({{"position", vec(maze.resting_point(cell))},
                         {"radius", s.sink_radius},
                         {"strength", s.sink_strength},
                         {"range", s.sink_range}});
    // The players, as add_maze places them.
    DataSet players("players");
    dem::make_dem_data_set(players);
    dem::add_material(players, s.material);
    Maze copy = maze;
    add_maze(players, copy);
    json spheres = json::array();
    const auto& group = players.group(dem::kSpheres);
    for (std::size_t i = 0; i < group.size(); ++i)
        spheres.push_back({{"position", vec(dem::centre(group, i))}});
    const auto g_direction = maze.cell_direction(maze.start);
    const double extent = s.outer_radius + 1;
    const auto& m = s.material;
    json scene = {
        {"version", 1},
        {"name", std::string(name)},
        {"description", "LabSphere (thesis §7.1): seed " + std::to_string(s.seed) + ", " +
                            std::to_string(s.bands) + " x " + std::to_string(s.sectors) +
                            " cells, " + std::to_string(maze.walls.size()) + " wedges"},
        {"datasets",
         json::array(
             {{{"name", std::string(name)},
               {"parameters", {{"dt", s.dt}, {"gravity", vec(scaled(g_direction, s.gravity))}}},
               {"materials", json::array({{{"name", "labsphere"},
                                           {"density", m.density},
                                           {"stiffness", m.stiffness},
                                           {"normal_damping", m.normal_damping},
                                           {"tangential_damping", m.tangential_damping},
                                           {"friction", m.friction}}})},
               {"domain",
                {{"min", vec({-extent, -extent, -extent})},
                 {"max", vec({extent, extent, extent})},
                 {"walls", false}}},
               {"groups", json::array({{{"radius", s.sphere_radius},
                                        {"generator", {{"type", "list"}, {"spheres", spheres}}}}})},
               {"labsphere",
                {{"boundary",
                  {{"centre", vec({0, 0, 0})},
                   {"inner_radius", s.inner_radius},
                   {"outer_radius", s.outer_radius}}},
                 {"wedges", wedges},
                 {"sinks", sinks}}}}})},
        {"run", {{"steps", 5000}, {"program", "thesis"}}}};
    return scene.dump(1);
}

void read_labsphere_section(
    const scene::JsonNode& node, DataSet& data_set,
    const std::function<std::uint32_t(const scene::JsonNode&, std::string_view)>& material) {
    node.check_keys({"boundary", "wedges", "sinks"}, "the labsphere section");
    if (const auto boundary = node.find("boundary")) {
        boundary->check_keys({"centre", "inner_radius", "outer_radius", "material"},
                             "a double-sphere boundary");
        DoubleSphere b;
        b.centre = boundary->vec3("centre", {0, 0, 0});
        b.inner_radius = boundary->number("inner_radius", 0);
        b.outer_radius = boundary->at("outer_radius").number();
        b.material = material(*boundary, "material");
        scene::at_node(*boundary, [&] {
            set_double_sphere_boundary(data_set, b);
            return 0;
        });
    }
    if (const auto wedges = node.find("wedges")) {
        for (const scene::JsonNode& entry : wedges->elements()) {
            entry.check_keys({"corners", "material"}, "a wedge");
            const auto corners = entry.at("corners");
            if (corners.size() != 3)
                corners.fail("expected 3 corners [[x, y, z], [x, y, z], [x, y, z]], got " +
                             std::to_string(corners.size()));
            const Wedge w{corners.at(std::size_t{0}).vec3(), corners.at(std::size_t{1}).vec3(),
                          corners.at(std::size_t{2}).vec3(), material(entry, "material")};
            scene::at_node(entry, [&] { return add_wedge(data_set, w); });
        }
    }
    if (const auto sinks = node.find("sinks")) {
        for (const scene::JsonNode& entry : sinks->elements()) {
            entry.check_keys({"position", "radius", "strength", "range"}, "a sink");
            Sink k;
            k.position = entry.at("position").vec3();
            k.radius = entry.at("radius").number();
            k.strength = entry.number("strength", 0);
            k.range = entry.number("range", k.radius);
            scene::at_node(entry, [&] { return add_sink(data_set, k); });
        }
    }
}

}  // namespace viper::labsphere

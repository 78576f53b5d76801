// generators.cpp — see generators.hpp (thesis §6.6 for the random insertion).
#include "libcompute/simulators/scene/generators.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "libcompute/runtime/error.hpp"

namespace viper::scene {

namespace {

// SplitMix64 (Steele, Lea & Flood 2014): decorrelates seeds such as 1, 2, 3.
std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

std::string to_text(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", value);
    return buffer;
}

std::string to_text(const Double3& v) {
    return "[" + to_text(v[0]) + ", " + to_text(v[1]) + ", " + to_text(v[2]) + "]";
}

// Room for centres along each axis: [min + margin, max − margin]; negative when too small.
Double3 free_extent(const Region& region, double margin) {
    return {region.max[0] - region.min[0] - 2 * margin, region.max[1] - region.min[1] - 2 * margin,
            region.max[2] - region.min[2] - 2 * margin};
}

void require_room(const Region& region, double margin, const char* generator) {
    const Double3 room = free_extent(region, margin);
    if (room[0] < 0 || room[1] < 0 || room[2] < 0) {
        throw Error(std::string(generator) + ": the region " + to_text(region.min) + " – " +
                    to_text(region.max) + " is too small for a sphere of radius " +
                    to_text(margin));
    }
}

// Lattice points along one axis that fit into `room` at `spacing` (the first at 0), with a
// relative tolerance so that a region of exactly n spacings holds n + 1 points.
double points_along(double room, double spacing) {
    return std::floor(room / spacing * (1 + 1e-12) + 1e-12) + 1;
}

// A count for loops (the generators stop at max_count long before 1e18).
std::uint64_t loop_count(double points) {
    return static_cast<std::uint64_t>(std::min(points, 1e18));
}

void require_limit(double points, std::size_t max_count, const char* generator) {
    if (points > static_cast<double>(kMaxGeneratedSpheres) && max_count >= kMaxGeneratedSpheres) {
        throw Error(std::string(generator) + ": the region would hold about " + to_text(points) +
                    " spheres, more than the limit of " + std::to_string(kMaxGeneratedSpheres) +
                    " per generator (check the spacing and the region)");
    }
}

}  // namespace

// ---- Random ----

Random Random::stream(std::uint64_t seed, std::uint64_t purpose) {
    return Random(splitmix64(seed ^ splitmix64(purpose)));
}

double Random::uniform() {
    return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double Random::uniform(double a, double b) {
    return a == b ? a : a + (b - a) * uniform();
}

double RadiusRange::sample(Random& random) const {
    const double r = min == max ? min : random.uniform(min, max);
    return static_cast<double>(static_cast<float>(r));
}

// Rounding to nearest is monotone: every r <= max rounds to at most float(max).
double RadiusRange::largest() const {
    return std::max(max, static_cast<double>(static_cast<float>(max)));
}

// ---- lattices ----

std::vector<Double3> cubic_lattice(const Region& region, double spacing, double margin,
                                   std::size_t max_count) {
    if (!(spacing > 0)) {
        throw Error("cubic_lattice: spacing must be > 0");
    }
    require_room(region, margin, "cubic_lattice");
    const Double3 room = free_extent(region, margin);
    const double nx = points_along(room[0], spacing);
    const double ny = points_along(room[1], spacing);
    const double nz = points_along(room[2], spacing);
    require_limit(nx * ny * nz, max_count, "cubic_lattice");
    const double total = std::min(nx * ny * nz, static_cast<double>(max_count));
    std::vector<Double3> points;
    points.reserve(static_cast<std::size_t>(total));
    const Double3 start{region.min[0] + margin, region.min[1] + margin, region.min[2] + margin};
    for (std::uint64_t j = 0; j < loop_count(ny); ++j) {
        for (std::uint64_t k = 0; k < loop_count(nz); ++k) {
            for (std::uint64_t i = 0; i < loop_count(nx); ++i) {
                if (points.size() >= max_count) {
                    return points;
                }
                points.push_back({start[0] + static_cast<double>(i) * spacing,
                                  start[1] + static_cast<double>(j) * spacing,
                                  start[2] + static_cast<double>(k) * spacing});
            }
        }
    }
    return points;
}

std::vector<Double3> hexagonal_close_packing(const Region& region, double distance, double margin,
                                             std::size_t max_count) {
    if (!(distance > 0)) {
        throw Error("hexagonal_close_packing: distance must be > 0");
    }
    require_room(region, margin, "hexagonal_close_packing");
    const Double3 room = free_extent(region, margin);
    const double dx = distance;
    const double dz = distance * std::sqrt(3.0) / 2;               // between rows of a layer
    const double dy = distance * std::sqrt(2.0 / 3.0);             // between layers
    const double layer_shift_z = distance / (2 * std::sqrt(3.0));  // odd layers (B sites)
    const double nx = points_along(room[0], dx);
    const double ny = points_along(room[1], dy);
    const double nz = points_along(room[2], dz);
    require_limit(nx * ny * nz, max_count, "hexagonal_close_packing");
    const double tolerance = 1e-12 * distance;
    const Double3 start{region.min[0] + margin, region.min[1] + margin, region.min[2] + margin};
    std::vector<Double3> points;
    points.reserve(
        static_cast<std::size_t>(std::min(nx * ny * nz, static_cast<double>(max_count))));
    for (std::uint64_t k = 0; k < loop_count(ny); ++k) {
        const bool odd_layer = k % 2 == 1;
        const double y = static_cast<double>(k) * dy;
        for (std::uint64_t j = 0;; ++j) {
            const double z = static_cast<double>(j) * dz + (odd_layer ? layer_shift_z : 0);
            if (z > room[2] + tolerance) {
                break;
            }
            const bool shifted = odd_layer != (j % 2 == 1);
            for (std::uint64_t i = 0;; ++i) {
                const double x = static_cast<double>(i) * dx + (shifted ? dx / 2 : 0);
                if (x > room[0] + tolerance) {
                    break;
                }
                if (points.size() >= max_count) {
                    return points;
                }
                points.push_back({start[0] + x, start[1] + y, start[2] + z});
            }
        }
    }
    if (points.empty()) {
        throw Error("hexagonal_close_packing: the region " + to_text(region.min) + " – " +
                    to_text(region.max) + " holds no sphere");
    }
    return points;
}

double cubic_lattice_size(const Region& region, double spacing, double margin) {
    const Double3 room = free_extent(region, margin);
    if (!(spacing > 0) || room[0] < 0 || room[1] < 0 || room[2] < 0) {
        return 0;
    }
    return points_along(room[0], spacing) * points_along(room[1], spacing) *
           points_along(room[2], spacing);
}

double hexagonal_close_packing_size(const Region& region, double distance, double margin) {
    const Double3 room = free_extent(region, margin);
    if (!(distance > 0) || room[0] < 0 || room[1] < 0 || room[2] < 0) {
        return 0;
    }
    return points_along(room[0], distance) *
           points_along(room[1], distance * std::sqrt(2.0 / 3.0)) *
           points_along(room[2], distance * std::sqrt(3.0) / 2);
}

// ---- OverlapGrid ----

OverlapGrid::OverlapGrid(double max_radius) : cell_size_(std::max(2 * max_radius, 1e-300)) {}

std::array<std::int64_t, 3> OverlapGrid::cell(const Double3& centre) const {
    std::array<std::int64_t, 3> result{};
    for (int axis = 0; axis < 3; ++axis) {
        const double c = std::clamp(std::floor(centre[axis] / cell_size_), -4e18, 4e18);
        result[axis] = static_cast<std::int64_t>(c);
    }
    return result;
}

std::uint64_t OverlapGrid::cell_key(const std::array<std::int64_t, 3>& c) {
    // Collisions only add candidates (distances are checked), so any mixing will do.
    std::uint64_t h = splitmix64(static_cast<std::uint64_t>(c[0]));
    h = splitmix64(h ^ static_cast<std::uint64_t>(c[1]));
    return splitmix64(h ^ static_cast<std::uint64_t>(c[2]));
}

std::uint64_t OverlapGrid::key(const Double3& centre) const {
    return cell_key(cell(centre));
}

void OverlapGrid::insert(const Ball& ball) {
    if (ball.radius * 2 > cell_size_ * (1 + 1e-12)) {
        throw Error("OverlapGrid: radius " + to_text(ball.radius) + " larger than the grid's " +
                    to_text(cell_size_ / 2));
    }
    cells_[key(ball.centre)].push_back(static_cast<std::uint32_t>(balls_.size()));
    balls_.push_back(ball);
}

template <typename Visit>
void OverlapGrid::for_each_near(const Ball& ball, Visit&& visit) const {
    const auto centre_cell = cell(ball.centre);
    for (std::int64_t a = -1; a <= 1; ++a) {
        for (std::int64_t b = -1; b <= 1; ++b) {
            for (std::int64_t c = -1; c <= 1; ++c) {
                const auto found = cells_.find(
                    cell_key({centre_cell[0] + a, centre_cell[1] + b, centre_cell[2] + c}));
                if (found == cells_.end()) {
                    continue;
                }
                for (const std::uint32_t index : found->second) {
                    const Ball& other = balls_[index];
                    const double dx = ball.centre[0] - other.centre[0];
                    const double dy = ball.centre[1] - other.centre[1];
                    const double dz = ball.centre[2] - other.centre[2];
                    if (!visit(index, std::sqrt(dx * dx + dy * dy + dz * dz))) {
                        return;
                    }
                }
            }
        }
    }
}

double OverlapGrid::max_overlap(const Ball& ball, double stop_above) const {
    double worst = -std::numeric_limits<double>::infinity();
    for_each_near(ball, [&](std::uint32_t index, double distance) {
        worst = std::max(worst, ball.radius + balls_[index].radius - distance);
        return worst <= stop_above;
    });
    return worst;
}

OverlapGrid::Contact OverlapGrid::deepest(const Ball& ball) const {
    Contact contact;
    for_each_near(ball, [&](std::uint32_t index, double distance) {
        const Ball& other = balls_[index];
        const double smaller = std::min(ball.radius, other.radius);
        const double ratio = (ball.radius + other.radius - distance) / smaller;
        if (distance <= 1e-9 * smaller) {
            contact.coincident = true;
        }
        if (ratio > contact.ratio) {
            contact.ratio = ratio;
            contact.index = index;
        }
        return true;
    });
    return contact;
}

// ---- random fill ----

namespace {

bool within_limit(const OverlapGrid::Contact& contact, double max_ratio) {
    return !contact.coincident && contact.ratio <= max_ratio;
}

// After max_tries left `best` overlapping: if it is coincident or deeper than the limit, keep
// drawing (up to extra_tries) until a try is within it; else Error.
void place_within_limit(const OverlapGrid& grid, Ball& best, double& best_overlap,
                        std::size_t index, std::size_t count, const Region& region,
                        Random& position_random, const FillOptions& options, FillResult& result) {
    if (within_limit(grid.deepest(best), options.max_overlap_ratio)) {
        return;
    }
    for (std::size_t attempt = 0; attempt < options.extra_tries; ++attempt) {
        Ball candidate{{}, best.radius};
        for (int axis = 0; axis < 3; ++axis) {
            candidate.centre[axis] = position_random.uniform(region.min[axis] + best.radius,
                                                             region.max[axis] - best.radius);
        }
        ++result.tries;
        if (within_limit(grid.deepest(candidate), options.max_overlap_ratio)) {
            best = candidate;
            best_overlap = grid.max_overlap(candidate);
            return;
        }
    }
    throw Error("random_fill: sphere " + std::to_string(index + 1) + " of " +
                std::to_string(count) + " (radius " + to_text(best.radius) +
                ") found no position " +
                (std::isinf(options.max_overlap_ratio)
                     ? std::string("apart from the other centres")
                     : "overlapping less than " + to_text(options.max_overlap_ratio) +
                           " of the smaller radius") +
                " in " + std::to_string(options.extra_tries) +
                " more tries: the region is too crowded (enlarge it or lower count)");
}

}  // namespace

FillResult random_fill(const Region& region, std::size_t count, const RadiusRange& radii,
                       std::size_t max_tries, std::uint64_t seed, std::span<const Ball> existing,
                       const FillOptions& options) {
    if (!(radii.min > 0) || radii.max < radii.min) {
        throw Error("random_fill: radii must satisfy 0 < min <= max");
    }
    if (count > kMaxGeneratedSpheres) {
        throw Error("random_fill: count " + std::to_string(count) + " is above the limit of " +
                    std::to_string(kMaxGeneratedSpheres) + " per generator");
    }
    require_room(region, radii.max, "random_fill");
    max_tries = std::max<std::size_t>(max_tries, 1);

    double max_radius = radii.largest();  // the grid must hold the rounded radii
    for (const Ball& ball : existing) {
        max_radius = std::max(max_radius, ball.radius);
    }
    OverlapGrid grid(max_radius);
    for (const Ball& ball : existing) {
        grid.insert(ball);
    }

    Random radius_random = Random::stream(seed, 1);
    Random position_random = Random::stream(seed, 2);
    FillResult result;
    result.balls.reserve(count);
    for (std::size_t n = 0; n < count; ++n) {
        Ball best{{}, radii.sample(radius_random)};
        double best_overlap = std::numeric_limits<double>::infinity();
        for (std::size_t attempt = 0; attempt < max_tries; ++attempt) {
            Ball candidate{{}, best.radius};
            for (int axis = 0; axis < 3; ++axis) {
                candidate.centre[axis] = position_random.uniform(region.min[axis] + best.radius,
                                                                 region.max[axis] - best.radius);
            }
            ++result.tries;
            // Only a try better than the best so far matters: stop its query early otherwise.
            const double overlap = grid.max_overlap(candidate, std::max(best_overlap, 0.0));
            if (overlap < best_overlap) {
                best_overlap = overlap;
                best.centre = candidate.centre;
            }
            if (best_overlap <= 0) {
                break;
            }
        }
        if (best_overlap > 0) {
            place_within_limit(grid, best, best_overlap, n, count, region, position_random, options,
                               result);
        }
        if (best_overlap > 0) {
            ++result.placed_with_overlap;
            result.max_overlap = std::max(result.max_overlap, best_overlap);
        }
        grid.insert(best);
        result.balls.push_back(best);
        if (options.on_placed) {
            options.on_placed(result.balls.size());
        }
    }
    return result;
}

}  // namespace viper::scene

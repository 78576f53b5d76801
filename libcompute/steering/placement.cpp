// placement.cpp — add objects at random free positions (thesis §6.6).
//
// Per object: a random centre in the domain (the parameters domain_min/domain_max, inset by
// the object's radius), the largest intersection r + R − d of its bounding sphere with those of
// every existing object (the ones added before it included); zero: taken; else another try, and
// after max_tries the position of least intersection is taken, accepting the overlap (the
// simulations resolve small penetrations). Bounding spheres: a group with "position" and
// "radius" is spheres; a group with "corner_a/b/c" (LabSphere wedges) has the sphere around its
// corners' centroid; other groups (walls are planes, the domain's inset keeps objects inside
// the box) take no part. A uniform grid of cell size r_new + R_max finds the candidates in the
// 27 cells around a centre, so adding to a million spheres costs a sort, not N per try; objects
// much larger than the new ones (R > 4 r_new) are tested one by one.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <unordered_map>
#include <utility>

#include "libcompute/runtime/data/names.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/steering/detail/operations.hpp"

namespace viper::steering::detail {

namespace {

// The most objects one command adds (a mistyped count must not exhaust the memory).
constexpr std::uint64_t kMaxAdd = 10'000'000;
constexpr std::uint64_t kMaxTries = 1'000'000'000;
// A domain bound beyond this is "unbounded" (the DEM's default is ±1e30).
constexpr double kUnbounded = 1e29;

struct Ball {
    std::array<double, 3> centre;
    double radius;
};

Float3 to_float3(const std::array<double, 3>& v) {
    return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

bool float3_attribute(const ObjectGroup& g, const char* name) {
    return g.has_attribute(name) && g.attribute(name).type() == ElementType::Float3 &&
           !g.attribute(name).is_view();
}
bool float_attribute(const ObjectGroup& g, const char* name) {
    return g.has_attribute(name) && g.attribute(name).type() == ElementType::Float &&
           !g.attribute(name).is_view();
}

// Groups new objects can be added to: spheres and SPH particles with a position and a radius.
bool can_add(const ObjectGroup& g) {
    return (g.type() == ObjectType::Sphere || g.type() == ObjectType::SphParticle) &&
           float3_attribute(g, "position") && float_attribute(g, "radius");
}

// The bounding spheres of every object of the set (see the file comment).
std::vector<Ball> bounding_spheres(const DataSet& set) {
    std::vector<Ball> balls;
    for (const ObjectGroup& g : set.groups()) {
        if (float3_attribute(g, "position") && float_attribute(g, "radius")) {
            const auto x = g.attribute("position").values<Float3>();
            const auto r = g.attribute("radius").values<float>();
            for (std::size_t i = 0; i < g.size(); ++i)
                balls.push_back({{x[i].x, x[i].y, x[i].z}, r[i]});
        } else if (float3_attribute(g, "corner_a") && float3_attribute(g, "corner_b") &&
                   float3_attribute(g, "corner_c")) {
            const auto a = g.attribute("corner_a").values<Float3>();
            const auto b = g.attribute("corner_b").values<Float3>();
            const auto c = g.attribute("corner_c").values<Float3>();
            for (std::size_t i = 0; i < g.size(); ++i) {
                const Float3* corners[] = {&a[i], &b[i], &c[i]};
                Ball ball{
                    {(double(a[i].x) + b[i].x + c[i].x) / 3, (double(a[i].y) + b[i].y + c[i].y) / 3,
                     (double(a[i].z) + b[i].z + c[i].z) / 3},
                    0};
                for (const Float3* p : corners)
                    ball.radius = std::max(ball.radius,
                                           std::hypot(p->x - ball.centre[0], p->y - ball.centre[1],
                                                      p->z - ball.centre[2]));
                balls.push_back(ball);
            }
        }
    }
    return balls;
}

// The region the centres are drawn from, before the inset: the domain where it is bounded,
// else (per axis) the box around the existing objects.
struct Region {
    std::array<double, 3> min, max;
};
Region region(const DataSet& set, const std::vector<Ball>& balls) {
    Region r{};
    std::array<bool, 3> bounded{};
    const auto& p = set.parameters();
    const bool has_domain = p.has("domain_min") && p.has("domain_max") &&
                            p.get("domain_min").type() == ElementType::Float3 &&
                            p.get("domain_max").type() == ElementType::Float3;
    if (has_domain) {
        const Float3 lo = p.as<Float3>("domain_min"), hi = p.as<Float3>("domain_max");
        const float l[] = {lo.x, lo.y, lo.z}, h[] = {hi.x, hi.y, hi.z};
        for (int a = 0; a < 3; ++a) {
            bounded[a] = std::isfinite(l[a]) && std::isfinite(h[a]) &&
                         std::abs(l[a]) < kUnbounded && std::abs(h[a]) < kUnbounded && l[a] < h[a];
            r.min[a] = l[a], r.max[a] = h[a];
        }
    }
    if (bounded[0] && bounded[1] && bounded[2])
        return r;
    if (balls.empty())
        throw Error(
            "add: the data set has no bounded domain (parameters domain_min and "
            "domain_max) and no objects to place the new ones among");
    for (int a = 0; a < 3; ++a) {
        if (bounded[a])
            continue;
        r.min[a] = std::numeric_limits<double>::infinity();
        r.max[a] = -r.min[a];
        for (const Ball& b : balls) {
            r.min[a] = std::min(r.min[a], b.centre[a] - b.radius);
            r.max[a] = std::max(r.max[a], b.centre[a] + b.radius);
        }
    }
    return r;
}

// The uniform grid of the file comment: the existing small balls sorted by cell, the new ones
// (and nothing else) in a hash map, large balls in a list.
class Grid {
  public:
    Grid(std::vector<Ball> balls, double new_radius) : balls_(std::move(balls)) {
        double small_max = new_radius;
        for (const Ball& b : balls_)
            if (b.radius <= 4 * new_radius)
                small_max = std::max(small_max, b.radius);
        cell_ = new_radius + small_max;
        if (!(cell_ > 0))
            cell_ = 1;
        limit_ = small_max;
        for (std::uint32_t i = 0; i < balls_.size(); ++i) {
            if (balls_[i].radius <= limit_)
                sorted_.emplace_back(key(cell_of(balls_[i].centre)), i);
            else
                large_.push_back(i);
        }
        std::sort(sorted_.begin(), sorted_.end());
    }

    // The largest r + R − d over the balls near a ball at x of radius r (0: none intersects).
    double max_intersection(const std::array<double, 3>& x, double r) const {
        double worst = 0;
        const auto test = [&](std::uint32_t i) {
            const Ball& b = balls_[i];
            const double d = std::hypot(x[0] - b.centre[0], x[1] - b.centre[1], x[2] - b.centre[2]);
            worst = std::max(worst, r + b.radius - d);
        };
        const auto c = cell_of(x);
        for (std::int64_t dz = -1; dz <= 1; ++dz)
            for (std::int64_t dy = -1; dy <= 1; ++dy)
                for (std::int64_t dx = -1; dx <= 1; ++dx) {
                    const std::uint64_t k = key({c[0] + dx, c[1] + dy, c[2] + dz});
                    const auto range = std::equal_range(
                        sorted_.begin(), sorted_.end(), std::pair{k, std::uint32_t{0}},
                        [](const auto& a, const auto& b) { return a.first < b.first; });
                    for (auto it = range.first; it != range.second; ++it)
                        test(it->second);
                    if (const auto added = added_.find(k); added != added_.end())
                        for (std::uint32_t i : added->second)
                            test(i);
                }
        for (std::uint32_t i : large_)
            test(i);
        return worst;
    }

    void add(const Ball& ball) {
        balls_.push_back(ball);
        const auto i = static_cast<std::uint32_t>(balls_.size() - 1);
        if (ball.radius <= limit_)
            added_[key(cell_of(ball.centre))].push_back(i);
        else
            large_.push_back(i);
    }

  private:
    std::array<std::int64_t, 3> cell_of(const std::array<double, 3>& x) const {
        std::array<std::int64_t, 3> c{};
        for (int a = 0; a < 3; ++a)  // clamped: far cells share keys, which only adds candidates
            c[a] = static_cast<std::int64_t>(std::clamp(std::floor(x[a] / cell_), -1e15, 1e15));
        return c;
    }
    // A hash of the cell; collisions only add candidates (every candidate is tested exactly).
    static std::uint64_t key(const std::array<std::int64_t, 3>& c) {
        return static_cast<std::uint64_t>(c[0]) * 0x9E3779B97F4A7C15ull ^
               static_cast<std::uint64_t>(c[1]) * 0xC2B2AE3D27D4EB4Full ^
               static_cast<std::uint64_t>(c[2]) * 0x165667B19E3779F9ull;
    }

    std::vector<Ball> balls_;
    double cell_ = 1, limit_ = 0;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> sorted_;
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> added_;
    std::vector<std::uint32_t> large_;
};

// A uniform double in [0, 1) from 53 bits of the engine: the same on every platform.
double uniform01(std::mt19937_64& engine) {
    return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

struct Plan {
    ObjectGroup* group;
    std::uint64_t count;
    float radius;
    std::optional<float> mass;  // spheres: from the radius and the default material's density
    std::vector<Float3> positions;
    std::size_t overlapping = 0;
};

}  // namespace

Applied add_objects(DataSet& set, const AddObjects& add) {
    if (add.count == 0)
        throw Error("add: the number of objects must be at least 1");
    if (add.count > kMaxAdd)
        throw Error("add: at most " + std::to_string(kMaxAdd) + " objects at once (asked for " +
                    std::to_string(add.count) + ")");
    // A hostile count × max_tries must not keep the simulator thread busy for hours (each try
    // tests the ~27 cells around it): at most 1e9 tries per command.
    if (std::max<std::uint64_t>(add.max_tries, 1) > kMaxTries / add.count)
        throw Error("add: " + std::to_string(add.count) + " objects × " +
                    std::to_string(add.max_tries) + " tries are more than the " +
                    std::to_string(kMaxTries) + " tries one command may take");
    std::vector<ObjectGroup*> addable;
    for (ObjectGroup& g : set.groups())
        if (can_add(g) && std::none_of(addable.begin(), addable.end(),
                                       [&](const ObjectGroup* a) { return a->type() == g.type(); }))
            addable.push_back(&g);  // the first group of each type
    const auto types = resolve_type(addable, add.type, "add");
    const std::vector<std::uint64_t> counts =
        spread(add.count, std::vector<std::uint64_t>(types.size(), kMaxAdd));

    // Every plan checked before any object is added.
    std::vector<Plan> plans;
    for (std::size_t t = 0; t < types.size(); ++t) {
        if (counts[t] == 0)
            continue;
        ObjectGroup* g = types[t].groups.front();
        Plan plan{g, counts[t], std::get<float>(g->attribute("radius").default_value()), {}, {}};
        if (!(plan.radius > 0) || !std::isfinite(plan.radius))
            throw Error("add: the default radius of " + plural(g->type()) + " is " +
                        number(plan.radius) + "; it must be > 0");
        // dem::add_sphere's rule for a sphere without a given mass: m = 4/3 π R³ ρ.
        if (g->type() == ObjectType::Sphere && float_attribute(*g, "mass") &&
            g->has_attribute("material") && set.materials().has_attribute("density") &&
            set.materials().attribute("density").type() == ElementType::Float) {
            const auto material = g->attribute("material").default_value();
            const std::uint32_t id = std::holds_alternative<std::uint32_t>(material)
                                         ? std::get<std::uint32_t>(material)
                                         : 0u;
            if (id >= set.materials().size())
                throw Error("add: new " + plural(g->type()) + " get material " +
                            std::to_string(id) + " but there are " +
                            std::to_string(set.materials().size()) + " materials");
            const double r = plan.radius;
            const double density = set.materials().attribute("density").at<float>(id);
            plan.mass = static_cast<float>(4.0 / 3.0 * std::numbers::pi * r * r * r * density);
        }
        plans.push_back(std::move(plan));
    }

    std::vector<Ball> balls = bounding_spheres(set);
    const Region domain = region(set, balls);
    float largest = 0;
    for (const Plan& p : plans)
        largest = std::max(largest, p.radius);
    Grid grid(std::move(balls), largest);

    std::mt19937_64 engine(add.seed);
    const std::uint32_t tries = std::max<std::uint32_t>(add.max_tries, 1);
    for (Plan& plan : plans) {
        const double r = plan.radius;
        std::array<double, 3> lo{}, hi{};
        for (int a = 0; a < 3; ++a) {
            lo[a] = domain.min[a] + r, hi[a] = domain.max[a] - r;
            if (lo[a] > hi[a])  // a domain narrower than the object: its middle
                lo[a] = hi[a] = 0.5 * (domain.min[a] + domain.max[a]);
        }
        plan.positions.reserve(plan.count);
        for (std::uint64_t n = 0; n < plan.count; ++n) {
            std::array<double, 3> best{};
            double least = std::numeric_limits<double>::infinity();
            for (std::uint32_t t = 0; t < tries; ++t) {
                std::array<double, 3> x{};
                for (int a = 0; a < 3; ++a)  // the stored (float) position is the one tested
                    x[a] = static_cast<float>(lo[a] + uniform01(engine) * (hi[a] - lo[a]));
                const double overlap = grid.max_intersection(x, r);
                if (overlap < least) {
                    least = overlap;
                    best = x;
                }
                if (overlap <= 0)
                    break;
            }
            if (least > 0)
                ++plan.overlapping;
            grid.add({best, r});
            plan.positions.push_back(to_float3(best));
        }
    }

    Applied applied;
    std::vector<std::string> parts;
    std::size_t overlapping = 0;
    for (Plan& plan : plans) {
        ObjectGroup& g = *plan.group;
        const auto locks = lock_all(g);
        const std::size_t first = g.add_objects(static_cast<std::size_t>(plan.count));
        Attribute& position = g.attribute("position");
        for (std::size_t k = 0; k < plan.positions.size(); ++k)
            position.set(first + k, plan.positions[k]);
        // position_low (the compensated pair's low part) keeps its default 0: the float centre
        // is the exact one.
        if (plan.mass) {
            Attribute& mass = g.attribute("mass");
            mass.assign(first, static_cast<std::size_t>(plan.count), *plan.mass);
        }
        applied.resized_groups.push_back(g.name());
        parts.push_back(plural(g.type(), static_cast<std::size_t>(plan.count)));
        overlapping += plan.overlapping;
    }
    applied.reply = "added " + join_names(parts);
    if (overlapping > 0)
        applied.reply += " (" + std::to_string(overlapping) + " overlap others: no free place in " +
                         std::to_string(tries) + " tries)";
    return applied;
}

}  // namespace viper::steering::detail

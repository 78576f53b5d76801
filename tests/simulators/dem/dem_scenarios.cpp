#include "simulators/dem/dem_scenarios.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_analytic.hpp"

namespace viper::dem::scenarios {

namespace {

using Eigen::Vector3d;

Vector3d vec(const Double3& v) {
    return {v[0], v[1], v[2]};
}
Double3 arr(const Vector3d& v) {
    return {v.x(), v.y(), v.z()};
}
// The value a float attribute stores for x, back in double. The volatile keeps the rounding:
// GCC 12.2 at -O3 (SLP vectorizer) folds two adjacent double(float(x)) to x once this is inlined
// (reproduced: x − double(float(x)) for two lanes compiles to `subpd x, x`).
double stored(double x) {
    const volatile float rounded = static_cast<float>(x);
    return static_cast<double>(rounded);
}
Vector3d stored(const Vector3d& v) {
    return {stored(v.x()), stored(v.y()), stored(v.z())};
}
Vector3d stored(const Float3& v) {
    return {v.x, v.y, v.z};
}

// Deterministic random numbers: mt19937_64 is specified bit for bit by the standard, the
// mappings below are ours (the std distributions are implementation-defined).
class Random {
  public:
    explicit Random(std::uint64_t seed) : engine_(seed) {}
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1p-53; }  // [0, 1)
    double uniform(double a, double b) { return a + (b - a) * uniform(); }
    std::size_t index(std::size_t n) {
        return std::min(n - 1, static_cast<std::size_t>(uniform() * static_cast<double>(n)));
    }
    Vector3d in_ball(double radius) {
        for (;;) {
            const Vector3d v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
            if (v.squaredNorm() <= 1)
                return radius * v;
        }
    }
    Vector3d direction() {
        for (;;) {
            const Vector3d v = in_ball(1);
            const double n = v.norm();
            if (n > 1e-3)
                return v / n;
        }
    }
    Quaternion orientation() {
        for (;;) {
            const Eigen::Vector4d q(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
            const double n = q.norm();
            if (n > 1e-3 && n <= 1) {
                const Eigen::Vector4d u = q / n;
                return {static_cast<float>(u[0]), static_cast<float>(u[1]),
                        static_cast<float>(u[2]), static_cast<float>(u[3])};
            }
        }
    }

  private:
    std::mt19937_64 engine_;
};

// The contact parameters the simulation uses for material a against itself (the pair rule may
// round the harmonic mean of equal floats by an ulp).
PairParameters self_pair(const DataSet& data_set, std::uint32_t a) {
    return combine(material(data_set, a), material(data_set, a));
}

double stored_dt(const DataSet& data_set) {
    return data_set.parameters().as<float>("dt");
}

void set_dt(DataSet& data_set, double dt) {
    data_set.parameters().set("dt", static_cast<float>(dt));
}

// Rejection of new spheres that overlap earlier ones by more than a fraction of R_i + R_j, on a
// uniform grid of cells ≥ the largest diameter over the box [lo, hi].
class Placement {
  public:
    Placement(const Vector3d& lo, const Vector3d& hi, double max_radius) : lo_(lo) {
        cell_ = 2 * max_radius;
        for (int a = 0; a < 3; ++a)
            dims_[a] = std::max(1L, static_cast<long>(std::ceil((hi[a] - lo[a]) / cell_)));
        cells_.resize(static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]));
    }
    // True when the sphere overlaps no placed sphere by more than `max_overlap`·(R + R_j).
    bool fits(const Vector3d& x, double r, double max_overlap) const {
        const auto c = cell_of(x);
        for (long dz = -1; dz <= 1; ++dz)
            for (long dy = -1; dy <= 1; ++dy)
                for (long dx = -1; dx <= 1; ++dx) {
                    const std::array<long, 3> n{c[0] + dx, c[1] + dy, c[2] + dz};
                    if (n[0] < 0 || n[1] < 0 || n[2] < 0 || n[0] >= dims_[0] || n[1] >= dims_[1] ||
                        n[2] >= dims_[2])
                        continue;
                    for (const std::size_t j : cells_[flat(n)])
                        if ((x - centres_[j]).norm() < (r + radii_[j]) * (1 - max_overlap))
                            return false;
                }
        return true;
    }
    void add(const Vector3d& x, double r) {
        cells_[flat(cell_of(x))].push_back(centres_.size());
        centres_.push_back(x);
        radii_.push_back(r);
    }
    std::size_t size() const { return centres_.size(); }
    const Vector3d& centre(std::size_t i) const { return centres_[i]; }
    double radius(std::size_t i) const { return radii_[i]; }

  private:
    std::array<long, 3> cell_of(const Vector3d& x) const {
        std::array<long, 3> c{};
        for (int a = 0; a < 3; ++a)
            c[a] = std::clamp(static_cast<long>(std::floor((x[a] - lo_[a]) / cell_)), 0L,
                              dims_[a] - 1);
        return c;
    }
    std::size_t flat(const std::array<long, 3>& c) const {
        return static_cast<std::size_t>((c[2] * dims_[1] + c[1]) * dims_[0] + c[0]);
    }

    Vector3d lo_;
    double cell_ = 1;
    std::array<long, 3> dims_{1, 1, 1};
    std::vector<std::vector<std::size_t>> cells_;
    std::vector<Vector3d> centres_;
    std::vector<double> radii_;
};

// The materials of the large scenes: 0 and 1 for spheres, 2 for walls (SceneOptions comment).
void add_scene_materials(DataSet& data_set, const SceneOptions& o) {
    const double m = 4.0 / 3.0 * std::numbers::pi * std::pow(o.radius, 3) * o.density;
    const double critical = 2 * std::sqrt(o.stiffness * m / 2);  // 2√(k m_eff), m_eff = m/2
    Material soft;
    soft.density = static_cast<float>(o.density);
    soft.stiffness = static_cast<float>(o.stiffness);
    soft.normal_damping = static_cast<float>(o.zeta * critical);
    soft.tangential_damping = static_cast<float>(o.tangential_zeta * critical);
    soft.friction = static_cast<float>(o.friction);
    Material stiff = soft;
    stiff.stiffness = static_cast<float>(2 * o.stiffness);
    stiff.normal_damping = static_cast<float>(1.5 * o.zeta * critical);
    stiff.tangential_damping = static_cast<float>(0.5 * o.tangential_zeta * critical);
    stiff.friction = static_cast<float>(2.0 / 3.0 * o.friction);
    add_material(data_set, soft);
    add_material(data_set, stiff);
    add_material(data_set, soft);  // walls
}

// dt for the stiffest (material 1), lightest pair: two spheres of radius / radius_ratio.
double scene_dt(const DataSet& data_set, const SceneOptions& o) {
    const double r = o.radius / o.radius_ratio;
    const double m = 4.0 / 3.0 * std::numbers::pi * r * r * r * o.density;
    const double k = self_pair(data_set, 1).stiffness;
    return std::numbers::pi / std::sqrt(k / (m / 2)) / o.steps_per_contact;
}

DataSet make_scene_set(const std::string& name, const SceneOptions& o) {
    DataSet data_set(name);
    StepParameters p;
    p.gravity = o.gravity;
    make_dem_data_set(data_set, p);
    add_scene_materials(data_set, o);
    set_dt(data_set, scene_dt(data_set, o));
    return data_set;
}

double random_radius(Random& random, const SceneOptions& o) {
    return o.radius_ratio == 1 ? o.radius : random.uniform(o.radius / o.radius_ratio, o.radius);
}

void add_scene_sphere(DataSet& data_set, Random& random, const SceneOptions& o, const Vector3d& x,
                      double r) {
    Sphere s;
    s.position = arr(x);
    s.radius = r;
    s.material = random.uniform() < 0.5 ? 0 : 1;
    s.velocity = arr(random.in_ball(o.speed));
    s.angular_velocity = arr(random.in_ball(o.spin / r));
    s.orientation = random.orientation();
    add_sphere(data_set, s);
}

// Box walls [lo, hi] around `offset`, rounded to the stored floats; returns the stored corners.
std::pair<Vector3d, Vector3d> stored_box(const Vector3d& offset, const Vector3d& half) {
    return {stored(Vector3d(offset - half)), stored(Vector3d(offset + half))};
}

}  // namespace

// ---- analytic scenes ----

double touch_time(const DataSet& data_set, int steps_before_touch, double touch_fraction) {
    return (steps_before_touch + touch_fraction) * stored_dt(data_set);
}

DataSet head_on_collision(const HeadOnOptions& o) {
    DataSet data_set("head-on collision");
    StepParameters p;
    p.gravity = {0, 0, 0};
    make_dem_data_set(data_set, p);
    const double m0 = stored(o.mass_0), m1 = stored(o.mass_1);
    const double m_eff = effective_mass(m0, m1);
    Material material;
    material.stiffness = static_cast<float>(o.stiffness);
    material.normal_damping =
        static_cast<float>(damping_for_ratio(material.stiffness, m_eff, o.zeta));
    add_material(data_set, material);
    const PairParameters pair = self_pair(data_set, 0);
    const auto contact =
        clamped_collision(contact_oscillator(pair.stiffness, pair.normal_damping, m_eff));
    set_dt(data_set, contact.duration / o.steps_per_contact);

    const Vector3d axis = vec(o.axis).normalized();
    // Zero total momentum; the speeds as stored.
    const Vector3d v0 = stored(Vector3d(-o.approach_speed * m1 / (m0 + m1) * axis));
    const Vector3d v1 = stored(Vector3d(o.approach_speed * m0 / (m0 + m1) * axis));
    const double t = touch_time(data_set, o.steps_before_touch, o.touch_fraction);
    const double r0 = stored(o.radius_0), r1 = stored(o.radius_1);
    const Vector3d x0 = vec(o.offset) + axis * (r0 - v0.dot(axis) * t);
    const Vector3d x1 = vec(o.offset) - axis * (r1 + v1.dot(axis) * t);
    add_sphere(data_set, {arr(x0), arr(v0), {}, {}, r0, m0, 0});
    add_sphere(data_set, {arr(x1), arr(v1), {}, {}, r1, m1, 0});
    return data_set;
}

DataSet wall_impact(const WallImpactOptions& o) {
    DataSet data_set("wall impact");
    const Vector3d normal = vec(o.normal).normalized();
    StepParameters p;
    p.gravity = arr(-o.gravity * normal);
    make_dem_data_set(data_set, p);
    const double m = stored(o.mass);
    Material material;
    material.stiffness = static_cast<float>(o.stiffness);
    material.normal_damping = static_cast<float>(damping_for_ratio(material.stiffness, m, o.zeta));
    add_material(data_set, material);
    const PairParameters pair = self_pair(data_set, 0);
    const auto contact =
        clamped_collision(contact_oscillator(pair.stiffness, pair.normal_damping, m));
    set_dt(data_set, contact.duration / o.steps_per_contact);
    add_wall(data_set, {o.offset, arr(normal), 0});

    // Geometry as stored: wall point and normal, gravity along the normal, start velocity.
    const auto& walls = data_set.group(kWalls);
    const Vector3d point = stored(walls.attribute("point").at<Float3>(0));
    const Vector3d n = stored(walls.attribute("normal").at<Float3>(0));
    const double g = -stored(data_set.parameters().as<Float3>("gravity")).dot(n);
    const double t = touch_time(data_set, o.steps_before_touch, o.touch_fraction);
    const Vector3d v = stored(Vector3d(-(o.approach_speed - g * t) * n));
    const double u = -v.dot(n);  // speed towards the wall at the start
    const double r = stored(o.radius);
    // Height above the wall h(t) = h0 − u t − g t²/2 reaches r at t.
    const Vector3d x = point + n * (r + u * t + 0.5 * g * t * t);
    add_sphere(data_set, {arr(x), arr(v), {}, {}, r, m, 0});
    return data_set;
}

DataSet sliding_sphere(const SlidingOptions& o) {
    DataSet data_set("sliding sphere");
    StepParameters p;
    p.gravity = {0, -o.gravity, 0};
    make_dem_data_set(data_set, p);
    const double m = stored(o.mass);
    const double omega_0 = std::sqrt(stored(o.stiffness) / m);
    set_dt(data_set, std::numbers::pi / omega_0 / o.steps_per_contact);
    const double dt = stored_dt(data_set);
    Material material;
    material.stiffness = static_cast<float>(o.stiffness);
    material.normal_damping =
        static_cast<float>(damping_for_ratio(material.stiffness, m, o.normal_zeta));
    // λ = 7/2 c_t/m with λ Δt = slip_decay_per_step.
    material.tangential_damping = static_cast<float>(o.slip_decay_per_step * m / (3.5 * dt));
    material.friction = static_cast<float>(o.friction);
    add_material(data_set, material);
    add_wall(data_set, {o.offset, {0, 1, 0}, 0});

    const double k = self_pair(data_set, 0).stiffness;
    const double g = -static_cast<double>(data_set.parameters().as<Float3>("gravity").y);
    const double floor = stored(data_set.group(kWalls).attribute("point").at<Float3>(0)).y();
    const double r = stored(o.radius);
    Sphere s;
    s.position = {o.offset[0], floor + r - m * g / k, o.offset[2]};
    s.velocity = {o.speed, 0, 0};
    s.radius = r;
    s.mass = m;
    add_sphere(data_set, s);
    return data_set;
}

DataSet elastic_gas(const ElasticGasOptions& o) {
    DataSet data_set("elastic gas");
    StepParameters p;
    p.gravity = {0, -o.gravity, 0};
    make_dem_data_set(data_set, p);
    Material material;
    material.stiffness = static_cast<float>(o.stiffness);
    add_material(data_set, material);
    const double m = stored(o.mass);
    const double k = self_pair(data_set, 0).stiffness;
    set_dt(data_set, std::numbers::pi / std::sqrt(k / (m / 2)) / o.steps_per_contact);

    const long side = std::max(1L, static_cast<long>(std::ceil(std::cbrt(o.count))));
    const double spacing = o.spacing * o.radius;
    const Vector3d offset = vec(o.offset);
    const auto [lo, hi] = stored_box(offset, Vector3d::Constant(side * spacing / 2));
    add_box_walls(data_set, arr(lo), arr(hi));
    Random random(o.seed);
    const double jitter = std::max(0.0, (spacing - 2 * o.radius) / 4);
    std::size_t added = 0;
    for (long k_index = 0; k_index < side && added < o.count; ++k_index)
        for (long j = 0; j < side && added < o.count; ++j)
            for (long i = 0; i < side && added < o.count; ++i, ++added) {
                const Vector3d cell = Vector3d(static_cast<double>(i), static_cast<double>(j),
                                               static_cast<double>(k_index)) +
                                      Vector3d::Constant(0.5);
                Sphere s;
                s.position = arr(Vector3d(lo + spacing * cell + random.in_ball(jitter)));
                s.velocity = arr(random.in_ball(o.speed));
                s.radius = o.radius;
                s.mass = m;
                add_sphere(data_set, s);
            }
    return data_set;
}

// ---- large scenes ----

DataSet random_scene(const SceneOptions& o) {
    DataSet data_set = make_scene_set("random scene", o);
    Random random(o.seed);
    // Box from the mean sphere volume (radii uniform in [a, b]: <R³> = (b⁴ − a⁴)/(4(b − a))).
    const double a = o.radius / o.radius_ratio, b = o.radius;
    const double mean_r3 = a == b ? b * b * b : (std::pow(b, 4) - std::pow(a, 4)) / (4 * (b - a));
    const double volume = static_cast<double>(o.count) * 4.0 / 3.0 * std::numbers::pi * mean_r3;
    const double half = std::cbrt(volume / o.packing) / 2;
    const Vector3d offset = vec(o.offset);
    const auto box = stored_box(offset, Vector3d::Constant(half));
    const Vector3d lo = box.first, hi = box.second;
    if (o.walls)
        add_box_walls(data_set, arr(lo), arr(hi), 2);

    Placement placement(lo, hi, o.radius);
    const auto inside = [&](const Vector3d& x, double r) {
        return (x.array() - r >= lo.array()).all() && (x.array() + r <= hi.array()).all();
    };
    // Largest first: random sequential placement of a polydisperse set jams much later.
    std::vector<double> radii(o.count);
    for (double& r : radii)
        r = random_radius(random, o);
    std::sort(radii.begin(), radii.end(), std::greater<>());
    for (std::size_t i = 0; i < o.count; ++i) {
        const double r = radii[i];
        const bool touching = placement.size() > 0 && random.uniform() < o.contact_fraction;
        bool placed = false;
        for (int attempt = 0; attempt < 10000 && !placed; ++attempt) {
            Vector3d x;
            if (touching) {
                const std::size_t j = random.index(placement.size());
                const double distance =
                    (r + placement.radius(j)) * (1 - random.uniform() * o.max_overlap);
                x = placement.centre(j) + distance * random.direction();
            } else {
                x = Vector3d(random.uniform(lo.x() + r, hi.x() - r),
                             random.uniform(lo.y() + r, hi.y() - r),
                             random.uniform(lo.z() + r, hi.z() - r));
            }
            if (inside(x, r) && placement.fits(x, r, o.max_overlap)) {
                placement.add(x, r);
                add_scene_sphere(data_set, random, o, x, r);
                placed = true;
            }
        }
        if (!placed)
            throw Error("random scene: no room for sphere " + std::to_string(i) + " at packing " +
                        std::to_string(o.packing));
    }
    return data_set;
}

DataSet polydisperse_scene(SceneOptions o) {
    o.radius_ratio = 3;
    DataSet data_set = random_scene(o);
    return data_set;
}

DataSet dense_lattice_scene(const SceneOptions& o) {
    DataSet data_set = make_scene_set("dense lattice", o);
    Random random(o.seed);
    const long n = std::max(1L, std::lround(std::cbrt(static_cast<double>(o.count) / 4)));
    const double r = o.radius;
    const double nominal = 2 * r * (1 - o.max_overlap) * std::numbers::sqrt2;  // cube edge
    // Walls touch the outer layer by max_overlap·R: extent (n − ½) a + 2R(1 − max_overlap).
    const double wall_gap = r * (1 - o.max_overlap);
    const double half = ((static_cast<double>(n) - 0.5) * nominal + 2 * wall_gap) / 2;
    const auto [lo, hi] = stored_box(vec(o.offset), Vector3d::Constant(half));
    if (o.walls)
        add_box_walls(data_set, arr(lo), arr(hi), 2);
    // Edges fitted to the stored walls, so the wall overlaps do not depend on the offset.
    const Vector3d edge =
        (hi - lo - Vector3d::Constant(2 * wall_gap)) / (static_cast<double>(n) - 0.5);
    const Vector3d basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    const Vector3d first = lo + Vector3d::Constant(wall_gap);
    for (long k = 0; k < n; ++k)
        for (long j = 0; j < n; ++j)
            for (long i = 0; i < n; ++i)
                for (const Vector3d& site : basis) {
                    const Vector3d cell = Vector3d(static_cast<double>(i), static_cast<double>(j),
                                                   static_cast<double>(k)) +
                                          site;
                    const Vector3d x =
                        first + cell.cwiseProduct(edge) + random.in_ball(o.max_overlap * r / 4);
                    add_scene_sphere(data_set, random, o, x, r);
                }
    return data_set;
}

DataSet wall_contact_scene(const SceneOptions& o) {
    DataSet data_set = make_scene_set("wall contacts", o);
    Random random(o.seed);
    const double r = o.radius;
    // A square floor holding `count` spheres at an area fraction of 0.5.
    const double area = static_cast<double>(o.count) * std::numbers::pi * r * r / 0.5;
    const double half_xz = std::sqrt(area) / 2;
    const Vector3d offset = vec(o.offset);
    const auto box = stored_box(offset, Vector3d(half_xz, 4 * r, half_xz));
    const Vector3d lo = box.first, hi = box.second;
    add_box_walls(data_set, arr(lo), arr(hi), 2);
    // A tilted wall cutting the (x max, z max) corner, normal into the box.
    add_wall(data_set, {arr(Vector3d(hi.x() - 0.3 * half_xz, lo.y(), hi.z())),
                        arr(Vector3d(-1, 0.25, -1)), 2});
    const auto& walls = data_set.group(kWalls);
    std::vector<Vector3d> points, normals;
    for (std::size_t w = 0; w < walls.size(); ++w) {
        points.push_back(stored(walls.attribute("point").at<Float3>(w)));
        normals.push_back(stored(walls.attribute("normal").at<Float3>(w)));
    }
    const double floor = lo.y();
    const auto wall_overlap_ok = [&](const Vector3d& x) {
        for (std::size_t w = 0; w < points.size(); ++w)
            if (w != 2 && r - (x - points[w]).dot(normals[w]) > 2 * o.max_overlap * r)
                return false;  // the floor (wall 2, normal +y) is set separately
        return true;
    };

    Placement placement(lo, hi, r);
    const std::vector<std::size_t> side_walls = {0, 1, 4, 5, 6};  // x, z walls and the tilted one
    for (std::size_t i = 0; i < o.count; ++i) {
        bool placed = false;
        for (int attempt = 0; attempt < 10000 && !placed; ++attempt) {
            Vector3d x(random.uniform(lo.x() + r, hi.x() - r), 0,
                       random.uniform(lo.z() + r, hi.z() - r));
            const double choice = random.uniform();
            if (choice < 0.25) {
                // Touching a side wall: move horizontally to the distance R − ξ from it.
                const std::size_t w = side_walls[random.index(side_walls.size())];
                const Vector3d horizontal =
                    Vector3d(normals[w].x(), 0, normals[w].z()).normalized();
                x.y() = floor + r;  // provisional height for the distance
                const double target = r - random.uniform(0.1, 1) * 2 * o.max_overlap * r;
                const double distance = (x - points[w]).dot(normals[w]);
                x += horizontal * (target - distance) / horizontal.dot(normals[w]);
            } else if (choice < 0.25 + 0.5 * o.contact_fraction && placement.size() > 0) {
                // Touching an earlier sphere, side by side on the floor.
                const std::size_t j = random.index(placement.size());
                const double angle = random.uniform(0, 2 * std::numbers::pi);
                const double distance = 2 * r * (1 - random.uniform() * o.max_overlap);
                x = placement.centre(j) + distance * Vector3d(std::cos(angle), 0, std::sin(angle));
            }
            // On the floor with an overlap in (0, 2 max_overlap R].
            x.y() = floor + r - random.uniform(0.05, 1) * 2 * o.max_overlap * r;
            if (wall_overlap_ok(x) && placement.fits(x, r, o.max_overlap)) {
                placement.add(x, r);
                add_scene_sphere(data_set, random, o, x, r);
                placed = true;
            }
        }
        if (!placed)
            throw Error("wall contact scene: no room for sphere " + std::to_string(i));
    }
    return data_set;
}

// ---- float-vs-double error model ----

FloatErrorBounds float_error_bounds(const DataSet& data_set, int steps, int max_contacts) {
    constexpr double epsilon = 0x1p-24;
    const auto& spheres = data_set.group(kSpheres);
    const auto& walls = data_set.group(kWalls);
    double k_max = 0, c_max = 0;
    const auto materials = static_cast<std::uint32_t>(data_set.materials().size());
    for (std::uint32_t a = 0; a < materials; ++a)
        for (std::uint32_t b = 0; b < materials; ++b) {
            const PairParameters p = combine(material(data_set, a), material(data_set, b));
            k_max = std::max(k_max, static_cast<double>(p.stiffness));
            c_max = std::max(c_max, static_cast<double>(p.normal_damping) +
                                        static_cast<double>(p.tangential_damping));
        }
    double r_max = 0, m_min = 1e300, v_max = 0, x_max = 0;
    std::vector<Vector3d> x(spheres.size());
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        r_max = std::max(r_max, static_cast<double>(spheres.attribute("radius").at<float>(i)));
        m_min = std::min(m_min, static_cast<double>(spheres.attribute("mass").at<float>(i)));
        v_max = std::max(v_max, stored(spheres.attribute("velocity").at<Float3>(i)).norm());
        x[i] = vec(centre(spheres, i));
        x_max = std::max(x_max, x[i].cwiseAbs().maxCoeff());
    }
    // The lever of tilted walls: |x − p| for spheres near the plane (axis-aligned walls only
    // round the normal component, ≈ R).
    double length = 2 * r_max;
    for (std::size_t w = 0; w < walls.size(); ++w) {
        const Vector3d p = stored(walls.attribute("point").at<Float3>(w));
        const Vector3d n = stored(walls.attribute("normal").at<Float3>(w));
        if ((n.array().abs() == 1).any())
            continue;
        for (const Vector3d& xi : x)
            if (std::abs((xi - p).dot(n)) < 2 * r_max)
                length = std::max(length, (xi - p).norm());
    }
    const double dt = stored_dt(data_set);
    const double g = stored(data_set.parameters().as<Float3>("gravity")).norm();
    const double s = steps;
    v_max = 2 * v_max + g * s * dt;
    const double z = max_contacts;
    const double f_epsilon = 2 * k_max * epsilon * length;
    const double a_epsilon = z * f_epsilon / m_min;
    const double half_ulp = x_max > 0 ? std::ldexp(epsilon, std::ilogb(x_max)) : 0;
    FloatErrorBounds b;
    b.velocity = 2.5 * s * dt * a_epsilon + 2 * s * epsilon * v_max;
    b.position = 2.5 * (s * dt) * (s * dt) * a_epsilon / 2 + s * epsilon * (dt * v_max + half_ulp);
    b.force = z * (f_epsilon + k_max * b.position + c_max * b.velocity);
    b.torque = r_max * b.force;
    return b;
}

DataSet moving_walls_scene(const SceneOptions& o) {
    DataSet data_set = wall_contact_scene(o);
    auto& parameters = data_set.parameters();
    parameters.set("boundary_velocity", Float3{0.05f, 0.02f, -0.03f});
    parameters.set("boundary_target", Float3{3e-4f, -1e-4f, 1e-4f});
    parameters.set("boundary_response_time", 5e-4f);
    return data_set;
}

const std::vector<NamedScene>& verification_scenes() {
    static const std::vector<NamedScene> scenes = {
        {"RandomAtOrigin", random_scene, 1000, {0, 0, 0}},
        {"RandomAt1000", random_scene, 1000, {1000, 1000, 1000}},
        {"DenseAtOrigin", dense_lattice_scene, 1000, {0, 0, 0}},
        {"DenseAt1000", dense_lattice_scene, 1000, {1000, 0, -1000}},
        {"PolydisperseAt1000", polydisperse_scene, 500, {-1000, 1000, 0}},
        {"WallsAt1000", wall_contact_scene, 500, {1000, 1000, 0}},
        {"MovingWallsAt1000", moving_walls_scene, 500, {1000, 1000, 0}},
    };
    return scenes;
}

DataSet build(const NamedScene& scene) {
    SceneOptions options;
    options.count = scene.count;
    options.offset = scene.offset;
    return scene.build(options);
}

}  // namespace viper::dem::scenarios

#include "libcompute/simulators/dem/dem_reference.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <string>
#include <type_traits>

#include "integrators/velocity_verlet_reference.hpp"
#include "libcompute/runtime/error.hpp"

namespace viper::dem {

namespace {

template <class Real>
using Vec3 = typename ReferenceSystem<Real>::Vec3;

template <class Real>
Vec3<Real> to_vec(const Float3& v) {
    return {static_cast<Real>(v.x), static_cast<Real>(v.y), static_cast<Real>(v.z)};
}

template <class Real>
Float3 to_float3(const Vec3<Real>& v) {
    return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

// A uniform grid over the exact centres with cells of at least the largest diameter, so every
// contact partner of a sphere lies in its own or one of the 26 adjacent cells.
class Grid {
  public:
    template <class Real>
    explicit Grid(const ReferenceSystem<Real>& s) : centres_(s.size()), radii_(s.size()) {
        if (s.size() == 0)
            return;
        double max_radius = 0;
        for (std::size_t i = 0; i < s.size(); ++i) {
            centres_[i] = s.centre(i);
            radii_[i] = s.radius[i];
            max_radius = std::max(max_radius, radii_[i]);
            if (!centres_[i].allFinite())
                throw Error("DEM reference: sphere " + std::to_string(i) +
                            " has a non-finite position");
        }
        Eigen::Vector3d lo = centres_.front(), hi = centres_.front();
        for (const Eigen::Vector3d& x : centres_) {
            lo = lo.cwiseMin(x);
            hi = hi.cwiseMax(x);
        }
        origin_ = lo;
        cell_ = std::max(2 * max_radius * (1 + kMargin), 1e-300);
        // Keep the cell count O(n) when spheres are far apart.
        const double max_cells = 8.0 * static_cast<double>(s.size()) + 64;
        for (;;) {
            double count = 1;
            for (int a = 0; a < 3; ++a) {
                dims_[a] = static_cast<long>(std::floor((hi[a] - lo[a]) / cell_)) + 1;
                count *= static_cast<double>(dims_[a]);
            }
            if (count <= max_cells)
                break;
            cell_ *= 2;
        }
        cells_.resize(static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]));
        for (std::size_t i = 0; i < centres_.size(); ++i)
            cells_[flat(cell_of(centres_[i]))].push_back(i);
    }

    const Eigen::Vector3d& centre(std::size_t i) const { return centres_[i]; }

    // The spheres j ≠ i closer than (R_i + R_j)(1 + kMargin) to sphere i, in ascending j: a
    // superset of i's contacts in float and double (the margin covers the float rounding of
    // |x_i − x_j| and R_i + R_j, a few 1e-7 relative).
    void neighbours(std::size_t i, std::vector<std::size_t>& result) const {
        result.clear();
        const auto c = cell_of(centres_[i]);
        const double* xi = centres_[i].data();
        for (long dz = -1; dz <= 1; ++dz)
            for (long dy = -1; dy <= 1; ++dy)
                for (long dx = -1; dx <= 1; ++dx) {
                    const std::array<long, 3> n{c[0] + dx, c[1] + dy, c[2] + dz};
                    if (!inside(n))
                        continue;
                    for (const std::size_t j : cells_[flat(n)]) {
                        const double* xj = centres_[j].data();
                        const double d0 = xi[0] - xj[0], d1 = xi[1] - xj[1], d2 = xi[2] - xj[2];
                        const double reach = (radii_[i] + radii_[j]) * (1 + kMargin);
                        if (j != i && d0 * d0 + d1 * d1 + d2 * d2 < reach * reach)
                            result.push_back(j);
                    }
                }
        std::sort(result.begin(), result.end());
    }

  private:
    static constexpr double kMargin = 1e-5;

    std::array<long, 3> cell_of(const Eigen::Vector3d& x) const {
        std::array<long, 3> c{};
        for (int a = 0; a < 3; ++a)
            c[a] = std::clamp(static_cast<long>(std::floor((x[a] - origin_[a]) / cell_)), 0L,
                              dims_[a] - 1);
        return c;
    }
    bool inside(const std::array<long, 3>& c) const {
        for (int a = 0; a < 3; ++a)
            if (c[a] < 0 || c[a] >= dims_[a])
                return false;
        return true;
    }
    std::size_t flat(const std::array<long, 3>& c) const {
        return static_cast<std::size_t>((c[2] * dims_[1] + c[1]) * dims_[0] + c[0]);
    }

    std::vector<Eigen::Vector3d> centres_;
    std::vector<double> radii_;
    Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
    double cell_ = 1;
    std::array<long, 3> dims_{1, 1, 1};
    std::vector<std::vector<std::size_t>> cells_;
};

// q ← normalize(Δq ⊗ q), Δq the rotation by |ω|Δt about ω/|ω| (unchanged when ω = 0).
template <class Real>
void advance_orientation(typename ReferenceSystem<Real>::Quat& q, const Vec3<Real>& omega,
                         Real dt) {
    const Real speed = omega.norm();
    if (!(speed > 0))
        return;
    const Real half_angle = Real(0.5) * speed * dt;
    typename ReferenceSystem<Real>::Quat dq;
    dq.w() = std::cos(half_angle);
    dq.vec() = std::sin(half_angle) * (omega / speed);
    q = (dq * q).normalized();  // Eigen's * is the Hamilton product
}

// v, ω += Δt/2 F/m, Δt/2 T/I (the integrator's reference, as verlet_advance_velocities).
template <class Real>
void half_kick(ReferenceSystem<Real>& s) {
    for (std::size_t i = 0; i < s.size(); ++i) {
        reference::advance_velocity(s.velocity[i], s.force[i], s.mass[i], s.dt);
        reference::advance_angular_velocity(s.angular_velocity[i], s.torque[i], s.mass[i],
                                            s.radius[i], s.dt);
    }
}

// v += Δt/2 F/m, then x ← x + Δt v (verlet_advance_positions); ω += Δt/2 T/I and q turned by
// ω Δt (verlet_advance_rotations). Float: the compensated pair, TwoSum (docs/dem.md), so hi + lo
// is the exact sum of the rounded increments; double: the plain centre (lo stays 0).
template <class Real>
void open_step(ReferenceSystem<Real>& s) {
    advance(s.boundary, s.spring, static_cast<float>(s.dt));  // the walls of step n + 1
    for (std::size_t i = 0; i < s.size(); ++i) {
        if constexpr (std::is_same_v<Real, float>)
            reference::advance_position(s.position[i], s.position_low[i], s.velocity[i], s.force[i],
                                        s.mass[i], s.dt);
        else
            reference::advance_position(s.position[i], s.velocity[i], s.force[i], s.mass[i], s.dt);
        reference::advance_angular_velocity(s.angular_velocity[i], s.torque[i], s.mass[i],
                                            s.radius[i], s.dt);
        advance_orientation<Real>(s.orientation[i], s.angular_velocity[i], s.dt);
    }
}

}  // namespace

// ---- the contact law ----

// The contact law of docs/dem.md (declared in the header so other object types reuse it).
template <class Real>
ContactForce<Real> contact_law(const Vec3<Real>& n, Real overlap, const Vec3<Real>& v_rel,
                               const Vec3<Real>& spin, Real radius_i,
                               const ReferencePair<Real>& p) {
    ContactForce<Real> contact;
    contact.overlap = overlap;
    // Normal: F_n = max(0, k ξ + c ξ̇) with ξ̇ = −v_rel·n (no attraction: clamped).
    const Real normal_speed = v_rel.dot(n);
    const Real xi_dot = -normal_speed;
    const Real fn = std::max(Real(0), p.stiffness * overlap + p.normal_damping * xi_dot);
    contact.force = fn * n;
    // Slip of the contact point, then Haff & Werner (1986): F_t = −min(c_t|v_t|, μ F_n) v_t/|v_t|.
    const Vec3<Real> v_t = (v_rel - normal_speed * n) - spin.cross(n);
    const Real slip = v_t.norm();
    if (slip > 0) {
        const Real ft = std::min(p.tangential_damping * slip, p.friction * fn);
        const Vec3<Real> tangential = -(ft / slip) * v_t;
        contact.force += tangential;
        // The force acts at x_i − R_i n: T_i = −R_i n × F_t.
        contact.torque = -radius_i * n.cross(tangential);
    }
    return contact;
}

// ---- load / store ----

// The sphere attributes of docs/dem.md as typed spans: const for loading, mutable for storing.
template <class Group>
struct SphereColumns {
    template <class T>
    using Span = std::conditional_t<std::is_const_v<Group>, std::span<const T>, std::span<T>>;
    template <class T>
    static Span<T> column(Group& spheres, const char* name) {
        return spheres.attribute(name).template values<T>();
    }
    explicit SphereColumns(Group& spheres)
        : hi(column<Float3>(spheres, "position")),
          lo(column<Float3>(spheres, "position_low")),
          velocity(column<Float3>(spheres, "velocity")),
          angular(column<Float3>(spheres, "angular_velocity")),
          orientation(column<Quaternion>(spheres, "orientation")),
          force(column<Float3>(spheres, "force")),
          torque(column<Float3>(spheres, "torque")),
          radius(column<float>(spheres, "radius")),
          mass(column<float>(spheres, "mass")),
          sphere_material(column<std::uint32_t>(spheres, "material")) {}
    Span<Float3> hi, lo, velocity, angular;
    Span<Quaternion> orientation;
    Span<Float3> force, torque;
    Span<float> radius, mass;
    Span<std::uint32_t> sphere_material;
};

template <class Real>
ReferenceSystem<Real> load_reference(const DataSet& data_set, std::string_view spheres_name,
                                     std::string_view walls_name) {
    ReferenceSystem<Real> s;
    const ObjectGroup& spheres = data_set.group(spheres_name);  // Error lists the groups
    const SphereColumns<const ObjectGroup> columns(spheres);
    const std::size_t n = spheres.size();
    const std::size_t materials = data_set.materials().size();
    for (std::size_t i = 0; i < n; ++i) {
        if constexpr (std::is_same_v<Real, float>) {
            s.position.push_back(to_vec<Real>(columns.hi[i]));
            s.position_low.push_back(to_vec<Real>(columns.lo[i]));
        } else {
            s.position.push_back(to_vec<double>(columns.hi[i]) +
                                 to_vec<double>(columns.lo[i]));  // exact
            s.position_low.push_back(Vec3<Real>::Zero());
        }
        s.velocity.push_back(to_vec<Real>(columns.velocity[i]));
        s.angular_velocity.push_back(to_vec<Real>(columns.angular[i]));
        const Quaternion& q = columns.orientation[i];
        s.orientation.emplace_back(static_cast<Real>(q.w), static_cast<Real>(q.x),
                                   static_cast<Real>(q.y), static_cast<Real>(q.z));
        s.force.push_back(to_vec<Real>(columns.force[i]));
        s.torque.push_back(to_vec<Real>(columns.torque[i]));
        s.radius.push_back(static_cast<Real>(columns.radius[i]));
        s.mass.push_back(static_cast<Real>(columns.mass[i]));
        if (columns.sphere_material[i] >= materials)
            throw Error("DEM reference: group '" + std::string(spheres_name) + "': sphere " +
                        std::to_string(i) + " has material " +
                        std::to_string(columns.sphere_material[i]) + " of " +
                        std::to_string(materials));
        s.material.push_back(columns.sphere_material[i]);
    }

    const ObjectGroup& walls = data_set.group(walls_name);
    const auto point = walls.attribute("point").values<Float3>();
    const auto normal = walls.attribute("normal").values<Float3>();
    const auto wall_material = walls.attribute("material").values<std::uint32_t>();
    for (std::size_t w = 0; w < walls.size(); ++w) {
        s.wall_point.push_back(to_vec<Real>(point[w]));
        s.wall_normal.push_back(to_vec<Real>(normal[w]));
        if (wall_material[w] >= materials)
            throw Error("DEM reference: group '" + std::string(walls_name) + "': wall " +
                        std::to_string(w) + " has material " + std::to_string(wall_material[w]) +
                        " of " + std::to_string(materials));
        s.wall_material.push_back(wall_material[w]);
    }

    s.material_count = materials;
    s.pairs.resize(materials * materials);
    for (std::uint32_t a = 0; a < materials; ++a)
        for (std::uint32_t b = 0; b < materials; ++b) {
            const PairParameters p = combine(material(data_set, a), material(data_set, b));
            s.pairs[a * materials + b] = {
                static_cast<Real>(p.stiffness), static_cast<Real>(p.normal_damping),
                static_cast<Real>(p.tangential_damping), static_cast<Real>(p.friction)};
        }

    const auto& parameters = data_set.parameters();
    s.dt = static_cast<Real>(parameters.as<float>("dt"));
    s.gravity = to_vec<Real>(parameters.as<Float3>("gravity"));
    s.external_force = to_vec<Real>(parameters.as<Float3>("external_force"));
    s.boundary = read_moving_boundary(parameters);
    s.spring = read_boundary_spring(parameters);
    return s;
}

template <class Real>
void store_reference(const ReferenceSystem<Real>& s, DataSet& data_set,
                     std::string_view spheres_name, std::string_view walls_name) {
    ObjectGroup& spheres = data_set.group(spheres_name);
    ObjectGroup& walls = data_set.group(walls_name);
    if (spheres.size() != s.size() || walls.size() != s.wall_count())
        throw Error("DEM reference: store into '" + std::string(spheres_name) + "' (" +
                    std::to_string(spheres.size()) + " spheres) and '" + std::string(walls_name) +
                    "' (" + std::to_string(walls.size()) + " walls) from a system of " +
                    std::to_string(s.size()) + " spheres and " + std::to_string(s.wall_count()) +
                    " walls");
    SphereColumns<ObjectGroup> columns(spheres);
    for (std::size_t i = 0; i < s.size(); ++i) {
        if constexpr (std::is_same_v<Real, float>) {
            columns.hi[i] = to_float3<Real>(s.position[i]);
            columns.lo[i] = to_float3<Real>(s.position_low[i]);
        } else {
            const auto x = split(s.position[i].x()), y = split(s.position[i].y()),
                       z = split(s.position[i].z());
            columns.hi[i] = Float3{x[0], y[0], z[0]};
            columns.lo[i] = Float3{x[1], y[1], z[1]};
        }
        columns.velocity[i] = to_float3<Real>(s.velocity[i]);
        columns.angular[i] = to_float3<Real>(s.angular_velocity[i]);
        const auto& q = s.orientation[i];
        columns.orientation[i] = Quaternion{static_cast<float>(q.x()), static_cast<float>(q.y()),
                                            static_cast<float>(q.z()), static_cast<float>(q.w())};
        columns.force[i] = to_float3<Real>(s.force[i]);
        columns.torque[i] = to_float3<Real>(s.torque[i]);
        columns.radius[i] = static_cast<float>(s.radius[i]);
        columns.mass[i] = static_cast<float>(s.mass[i]);
        columns.sphere_material[i] = s.material[i];
    }
    const auto point = walls.attribute("point").values<Float3>();
    const auto normal = walls.attribute("normal").values<Float3>();
    const auto wall_material = walls.attribute("material").values<std::uint32_t>();
    for (std::size_t w = 0; w < s.wall_count(); ++w) {
        point[w] = to_float3<Real>(s.wall_point[w]);
        normal[w] = to_float3<Real>(s.wall_normal[w]);
        wall_material[w] = s.wall_material[w];
    }
    spheres.mark_all_dirty();
    walls.mark_all_dirty();
    write_moving_boundary(data_set.parameters(), s.boundary);
}

// ---- contacts ----

template <class Real>
ContactForce<Real> sphere_contact(const ReferenceSystem<Real>& s, std::size_t i, std::size_t j) {
    const Vec3<Real> d = s.relative_position(i, j);
    const Real distance = d.norm();
    const Real overlap = (s.radius[i] + s.radius[j]) - distance;
    if (!(overlap > 0) || !(distance > 0)) {
        // No contact, or coincident centres: no normal, no force, but the full overlap is
        // reported, so that the guard stops the run as the kernels do.
        ContactForce<Real> none;
        none.overlap = overlap;
        none.coincident = distance == 0;
        return none;
    }
    const Vec3<Real> n = d / distance;
    const Vec3<Real> v_rel = s.velocity[i] - s.velocity[j];
    const Vec3<Real> spin =
        s.radius[i] * s.angular_velocity[i] + s.radius[j] * s.angular_velocity[j];
    return contact_law<Real>(n, overlap, v_rel, spin, s.radius[i],
                             s.pair(s.material[i], s.material[j]));
}

template <class Real>
ContactForce<Real> wall_contact(const ReferenceSystem<Real>& s, std::size_t i, std::size_t w) {
    const Vec3<Real>& n = s.wall_normal[w];
    // x_i − (p + offset) with the compensated centre and offset: ((hi − p) − oh) + (lo − ol).
    const Vec3<Real> offset = to_vec<Real>(s.boundary.offset),
                     offset_low = to_vec<Real>(s.boundary.offset_low);
    const Vec3<Real> d =
        ((s.position[i] - s.wall_point[w]) - offset) + (s.position_low[i] - offset_low);
    const Real overlap = s.radius[i] - d.dot(n);
    if (!(overlap > 0)) {
        ContactForce<Real> none;
        none.overlap = overlap;
        return none;
    }
    const Vec3<Real> spin = s.radius[i] * s.angular_velocity[i];  // R_j = 0, ω_j = 0
    const Vec3<Real> v_rel = s.velocity[i] - to_vec<Real>(s.boundary.velocity);  // §6.4
    return contact_law<Real>(n, overlap, v_rel, spin, s.radius[i],
                             s.pair(s.material[i], s.wall_material[w]));
}

// ---- integrator ----

template <class Real>
void compute_forces(ReferenceSystem<Real>& s) {
    const Grid grid(s);
    std::vector<std::size_t> neighbours;
    for (std::size_t i = 0; i < s.size(); ++i) {
        Vec3<Real> force = Vec3<Real>::Zero();
        Vec3<Real> torque = Vec3<Real>::Zero();
        grid.neighbours(i, neighbours);
        for (const std::size_t j : neighbours) {
            const ContactForce<Real> c = sphere_contact(s, i, j);
            if (c.touching()) {
                force += c.force;
                torque += c.torque;
            }
        }
        for (std::size_t w = 0; w < s.wall_count(); ++w) {
            const ContactForce<Real> c = wall_contact(s, i, w);
            if (c.touching()) {
                force += c.force;
                torque += c.torque;
            }
        }
        force += s.mass[i] * s.gravity + s.external_force;
        s.force[i] = force;
        s.torque[i] = torque;
    }
}

template <class Real>
void prime(ReferenceSystem<Real>& s) {
    compute_forces(s);
}

template <class Real>
void step(ReferenceSystem<Real>& s) {
    step(s, {});
}

template <class Real>
void step(ReferenceSystem<Real>& s, const std::function<void(ReferenceSystem<Real>&)>& add_forces) {
    open_step(s);       // 1. v, ω to n + 1/2; x, q to n + 1
    compute_forces(s);  // 2.–5. at x_{n+1}, v_{n+1/2}, ω_{n+1/2}
    if (add_forces)
        add_forces(s);  // other object types (LabSphere), after step 5
    half_kick(s);       // 6. v, ω to n + 1
}

// ---- diagnostics ----

template <class Real>
double kinetic_energy(const ReferenceSystem<Real>& s) {
    double energy = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double m = s.mass[i], r = s.radius[i];
        energy +=
            0.5 * m * s.velocity[i].template cast<double>().squaredNorm() +
            0.5 * (0.4 * m * r * r) * s.angular_velocity[i].template cast<double>().squaredNorm();
    }
    return energy;
}

template <class Real>
double potential_energy(const ReferenceSystem<Real>& s) {
    double energy = 0;
    const Eigen::Vector3d g = s.gravity.template cast<double>();
    for (std::size_t i = 0; i < s.size(); ++i)
        energy -= static_cast<double>(s.mass[i]) * g.dot(s.centre(i));
    return energy;
}

namespace {

// Calls visit(overlap, k_n, min radius) for every contact in double: each sphere pair once, and
// every sphere–wall contact.
template <class Real, class Visit>
void for_each_contact(const ReferenceSystem<Real>& s, Visit visit) {
    const Grid grid(s);
    std::vector<std::size_t> neighbours;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double ri = s.radius[i];
        const Eigen::Vector3d& xi = grid.centre(i);
        grid.neighbours(i, neighbours);
        for (const std::size_t j : neighbours) {
            if (j < i)
                continue;
            const double rj = s.radius[j];
            const double overlap = ri + rj - (xi - grid.centre(j)).norm();
            if (overlap > 0)
                visit(overlap, static_cast<double>(s.pair(s.material[i], s.material[j]).stiffness),
                      std::min(ri, rj));
        }
        for (std::size_t w = 0; w < s.wall_count(); ++w) {
            const Float3 shift = displacement(s.boundary);
            const Eigen::Vector3d p = s.wall_point[w].template cast<double>() +
                                      Eigen::Vector3d(shift.x, shift.y, shift.z);
            const Eigen::Vector3d n = s.wall_normal[w].template cast<double>();
            const double overlap = ri - (xi - p).dot(n);
            if (overlap > 0)
                visit(overlap,
                      static_cast<double>(s.pair(s.material[i], s.wall_material[w]).stiffness), ri);
        }
    }
}

}  // namespace

template <class Real>
double elastic_energy(const ReferenceSystem<Real>& s) {
    double energy = 0;
    for_each_contact(
        s, [&](double overlap, double k, double) { energy += 0.5 * k * overlap * overlap; });
    return energy;
}

template <class Real>
double max_overlap_ratio(const ReferenceSystem<Real>& s) {
    double ratio = 0;
    for_each_contact(
        s, [&](double overlap, double, double r) { ratio = std::max(ratio, overlap / r); });
    return ratio;
}

template <class Real>
Eigen::Vector3d total_momentum(const ReferenceSystem<Real>& s) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < s.size(); ++i)
        p += static_cast<double>(s.mass[i]) * s.velocity[i].template cast<double>();
    return p;
}

template <class Real>
Eigen::Vector3d total_angular_momentum(const ReferenceSystem<Real>& s) {
    Eigen::Vector3d l = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double m = s.mass[i], r = s.radius[i];
        l += m * s.centre(i).cross(s.velocity[i].template cast<double>()) +
             (0.4 * m * r * r) * s.angular_velocity[i].template cast<double>();
    }
    return l;
}

// ---- explicit instantiations ----

#define VIPER_DEM_REFERENCE_INSTANTIATE(Real)                                                     \
    template struct ReferenceSystem<Real>;                                                        \
    template ReferenceSystem<Real> load_reference<Real>(const DataSet&, std::string_view,         \
                                                        std::string_view);                        \
    template void store_reference<Real>(const ReferenceSystem<Real>&, DataSet&, std::string_view, \
                                        std::string_view);                                        \
    template ContactForce<Real> sphere_contact<Real>(const ReferenceSystem<Real>&, std::size_t,   \
                                                     std::size_t);                                \
    template ContactForce<Real> wall_contact<Real>(const ReferenceSystem<Real>&, std::size_t,     \
                                                   std::size_t);                                  \
    template void compute_forces<Real>(ReferenceSystem<Real>&);                                   \
    template void prime<Real>(ReferenceSystem<Real>&);                                            \
    template void step<Real>(ReferenceSystem<Real>&);                                             \
    template void step<Real>(ReferenceSystem<Real>&,                                              \
                             const std::function<void(ReferenceSystem<Real>&)>&);                 \
    template ContactForce<Real> contact_law<Real>(                                                \
        const typename ReferenceSystem<Real>::Vec3&, Real,                                        \
        const typename ReferenceSystem<Real>::Vec3&, const typename ReferenceSystem<Real>::Vec3&, \
        Real, const ReferencePair<Real>&);                                                        \
    template double kinetic_energy<Real>(const ReferenceSystem<Real>&);                           \
    template double potential_energy<Real>(const ReferenceSystem<Real>&);                         \
    template double elastic_energy<Real>(const ReferenceSystem<Real>&);                           \
    template double max_overlap_ratio<Real>(const ReferenceSystem<Real>&);                        \
    template Eigen::Vector3d total_momentum<Real>(const ReferenceSystem<Real>&);                  \
    template Eigen::Vector3d total_angular_momentum<Real>(const ReferenceSystem<Real>&);

VIPER_DEM_REFERENCE_INSTANTIATE(float)
VIPER_DEM_REFERENCE_INSTANTIATE(double)

#undef VIPER_DEM_REFERENCE_INSTANTIATE

}  // namespace viper::dem

#include "libcompute/simulators/labsphere/labsphere_reference.hpp"

#include <algorithm>
#include <cmath>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/labsphere/labsphere_data.hpp"

namespace viper::labsphere {

namespace {

template <class Real>
using Vec3 = typename LabSphereReference<Real>::Vec3;

template <class Real>
Vec3<Real> to_vec(const Float3& v) {
    return {static_cast<Real>(v.x), static_cast<Real>(v.y), static_cast<Real>(v.z)};
}

template <class Real>
std::vector<Vec3<Real>> vectors(const ObjectGroup& group, const char* name) {
    std::vector<Vec3<Real>> out;
    for (const Float3& v : group.attribute(name).values<Float3>())
        out.push_back(to_vec<Real>(v));
    return out;
}

template <class Real>
std::vector<Real> scalars(const ObjectGroup& group, const char* name) {
    std::vector<Real> out;
    for (const float v : group.attribute(name).values<float>())
        out.push_back(static_cast<Real>(v));
    return out;
}

// Closest point to x on the segment s + t e, t in [0, 1] (wedge_closest_on_segment).
template <class Real>
Vec3<Real> closest_on_segment(const Vec3<Real>& x, const Vec3<Real>& s, const Vec3<Real>& e) {
    const Real t = std::clamp((x - s).dot(e) / e.dot(e), Real(0), Real(1));
    return s + t * e;
}

// x − c for sphere i: (hi − c) + lo, as the kernels form it.
template <class Real>
Vec3<Real> relative(const dem::ReferenceSystem<Real>& s, std::size_t i, const Vec3<Real>& c) {
    return (s.position[i] - c) + s.position_low[i];
}

}  // namespace

template <class Real>
LabSphereReference<Real> load_labsphere(const DataSet& set, std::string_view spheres) {
    LabSphereReference<Real> o;
    if (has_double_sphere_boundary(set)) {
        const auto b = double_sphere_boundary(set);
        o.has_boundary = true;
        // As the driver passes them: float.
        o.boundary_centre = {Real(float(b.centre[0])), Real(float(b.centre[1])),
                             Real(float(b.centre[2]))};
        o.inner_radius = Real(float(b.inner_radius));
        o.outer_radius = Real(float(b.outer_radius));
        o.boundary_material = b.material;
    }
    if (wedge_count(set) > 0) {
        const auto& w = set.group(kWedges);
        o.corner_a = vectors<Real>(w, "corner_a");
        o.corner_b = vectors<Real>(w, "corner_b");
        o.corner_c = vectors<Real>(w, "corner_c");
        o.wedge_normal = vectors<Real>(w, "normal");
        const auto m = w.attribute("material").values<std::uint32_t>();
        o.wedge_material.assign(m.begin(), m.end());
    }
    if (sink_count(set) > 0) {
        const auto& k = set.group(kSinks);
        o.sink_position = vectors<Real>(k, "position");
        o.sink_radius = scalars<Real>(k, "radius");
        o.sink_strength = scalars<Real>(k, "strength");
        o.sink_range = scalars<Real>(k, "range");
        const auto counts = k.attribute("captured_count").values<std::uint32_t>();
        o.sink_captured.assign(counts.begin(), counts.end());
        const auto& group = set.group(spheres);
        if (!group.has_attribute(kCaptured))
            throw Error("group '" + std::string(spheres) + "': no attribute '" + kCaptured +
                        "' although the data set has sinks");
        const auto captured = group.attribute(kCaptured).values<std::uint32_t>();
        o.captured.assign(captured.begin(), captured.end());
    } else {
        o.captured.assign(set.group(spheres).size(), 0u);
    }
    return o;
}

template <class Real>
void store_labsphere(const LabSphereReference<Real>& o, DataSet& set, std::string_view spheres) {
    if (o.sink_count() == 0)
        return;
    auto& counts = set.group(kSinks).attribute("captured_count");
    auto& captured = set.group(spheres).attribute(kCaptured);
    for (std::size_t k = 0; k < o.sink_count(); ++k)
        counts.set(k, o.sink_captured[k]);
    for (std::size_t i = 0; i < o.captured.size(); ++i)
        captured.set(i, o.captured[i]);
}

template <class Real>
WedgeTouch<Real> wedge_touch(const Vec3<Real>& x_a, const Vec3<Real>& ab, const Vec3<Real>& ac,
                             const Vec3<Real>& normal, Real radius) {
    WedgeTouch<Real> touch;
    const Real h = x_a.dot(normal);
    if (!(std::abs(h) < radius))
        return touch;  // 1. farther from the plane than R
    const Vec3<Real> p = x_a - h * normal;
    const Vec3<Real> bc = ac - ab;
    const Real side_ab = ab.cross(p).dot(normal);
    const Real side_bc = bc.cross(p - ab).dot(normal);
    const Vec3<Real> ca = -ac;
    const Real side_ca = ca.cross(p - ac).dot(normal);
    const Vec3<Real> face_normal = h < 0 ? Vec3<Real>(-normal) : normal;
    if (side_ab >= 0 && side_bc >= 0 && side_ca >= 0) {  // 2. face
        touch = {true, face_normal, radius - std::abs(h)};
        return touch;
    }
    // 3. the nearest edge (first on a tie), its closest point (a corner if clamped)
    const Vec3<Real> zero = Vec3<Real>::Zero();
    Vec3<Real> d = x_a - closest_on_segment<Real>(x_a, zero, ab);
    Real best = d.dot(d);
    const Vec3<Real> d_bc = x_a - closest_on_segment<Real>(x_a, ab, bc);
    if (d_bc.dot(d_bc) < best) {
        d = d_bc;
        best = d_bc.dot(d_bc);
    }
    const Vec3<Real> d_ca = x_a - closest_on_segment<Real>(x_a, ac, ca);
    if (d_ca.dot(d_ca) < best)
        d = d_ca;
    const Real distance = d.norm();
    if (!(distance < radius))
        return touch;
    if (distance == 0) {
        touch = {true, face_normal, radius - std::abs(h)};
        return touch;
    }
    touch = {true, d / distance, radius - distance};
    return touch;
}

template <class Real>
dem::ContactForce<Real> wedge_contact(const dem::ReferenceSystem<Real>& s,
                                      const LabSphereReference<Real>& o, std::size_t i,
                                      std::size_t w) {
    const Vec3<Real>& a = o.corner_a[w];
    const auto touch = wedge_touch<Real>(relative(s, i, a), o.corner_b[w] - a, o.corner_c[w] - a,
                                         o.wedge_normal[w], s.radius[i]);
    if (!touch.touching)
        return {};
    return dem::contact_law<Real>(touch.normal, touch.overlap, s.velocity[i],
                                  s.radius[i] * s.angular_velocity[i], s.radius[i],
                                  s.pair(s.material[i], o.wedge_material[w]));
}

template <class Real>
dem::ContactForce<Real> inner_boundary_contact(const dem::ReferenceSystem<Real>& s,
                                               const LabSphereReference<Real>& o, std::size_t i) {
    const Vec3<Real> d = relative(s, i, o.boundary_centre);
    const Real distance = d.norm();
    const Real overlap = (o.inner_radius + s.radius[i]) - distance;
    if (!o.has_boundary || !(distance > 0) || !(o.inner_radius > 0) || !(overlap > 0))
        return {};
    return dem::contact_law<Real>(d / distance, overlap, s.velocity[i],
                                  s.radius[i] * s.angular_velocity[i], s.radius[i],
                                  s.pair(s.material[i], o.boundary_material));
}

template <class Real>
dem::ContactForce<Real> outer_boundary_contact(const dem::ReferenceSystem<Real>& s,
                                               const LabSphereReference<Real>& o, std::size_t i) {
    const Vec3<Real> d = relative(s, i, o.boundary_centre);
    const Real distance = d.norm();
    const Real overlap = (distance + s.radius[i]) - o.outer_radius;
    if (!o.has_boundary || !(distance > 0) || !(overlap > 0))
        return {};
    const Vec3<Real> outward = d / distance;
    return dem::contact_law<Real>(Vec3<Real>(-outward), overlap, s.velocity[i],
                                  s.radius[i] * s.angular_velocity[i], s.radius[i],
                                  s.pair(s.material[i], o.boundary_material));
}

template <class Real>
Vec3<Real> sink_attraction(const dem::ReferenceSystem<Real>& s, const LabSphereReference<Real>& o,
                           std::size_t i, std::size_t k) {
    const Vec3<Real> d = (o.sink_position[k] - s.position[i]) - s.position_low[i];
    const Real distance = d.norm();
    if (!(distance < o.sink_range[k]))
        return Vec3<Real>::Zero();
    const Real capped = std::max(distance, o.sink_radius[k]);
    return (o.sink_strength[k] / (capped * capped * capped)) * d;
}

template <class Real>
void add_labsphere_forces(dem::ReferenceSystem<Real>& s, LabSphereReference<Real>& o) {
    const auto add = [&](std::size_t i, const dem::ContactForce<Real>& c) {
        if (c.touching()) {
            s.force[i] += c.force;
            s.torque[i] += c.torque;
        }
    };
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (o.has_boundary) {
            add(i, inner_boundary_contact(s, o, i));
            add(i, outer_boundary_contact(s, o, i));
        }
        for (std::size_t w = 0; w < o.wedge_count(); ++w)
            add(i, wedge_contact(s, o, i, w));
    }
    if (o.sink_count() == 0)
        return;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto stop = [&] {
            s.velocity[i] = s.angular_velocity[i] = Vec3<Real>::Zero();
            s.force[i] = s.torque[i] = Vec3<Real>::Zero();
        };
        if (o.captured[i] != 0) {
            stop();
            continue;
        }
        bool captured_now = false;
        for (std::size_t k = 0; k < o.sink_count() && !captured_now; ++k) {
            const Vec3<Real> d = (o.sink_position[k] - s.position[i]) - s.position_low[i];
            if (d.norm() < o.sink_radius[k]) {
                o.captured[i] = static_cast<std::uint32_t>(k + 1);
                ++o.sink_captured[k];
                s.position[i] = o.sink_position[k];
                s.position_low[i] = Vec3<Real>::Zero();
                stop();
                captured_now = true;
            }
        }
        if (captured_now)
            continue;
        Vec3<Real> f = s.force[i];
        for (std::size_t k = 0; k < o.sink_count(); ++k)
            f += sink_attraction(s, o, i, k);
        s.force[i] = f;
    }
}

template <class Real>
void prime(dem::ReferenceSystem<Real>& s, LabSphereReference<Real>& o) {
    dem::prime(s);
    add_labsphere_forces(s, o);
}

template <class Real>
void step(dem::ReferenceSystem<Real>& s, LabSphereReference<Real>& o) {
    dem::step<Real>(s,
                    [&](dem::ReferenceSystem<Real>& system) { add_labsphere_forces(system, o); });
}

#define VIPER_LABSPHERE_REFERENCE_INSTANTIATE(Real)                                           \
    template struct LabSphereReference<Real>;                                                 \
    template LabSphereReference<Real> load_labsphere<Real>(const DataSet&, std::string_view); \
    template void store_labsphere<Real>(const LabSphereReference<Real>&, DataSet&,            \
                                        std::string_view);                                    \
    template WedgeTouch<Real> wedge_touch<Real>(const Vec3<Real>&, const Vec3<Real>&,         \
                                                const Vec3<Real>&, const Vec3<Real>&, Real);  \
    template dem::ContactForce<Real> wedge_contact<Real>(const dem::ReferenceSystem<Real>&,   \
                                                         const LabSphereReference<Real>&,     \
                                                         std::size_t, std::size_t);           \
    template dem::ContactForce<Real> inner_boundary_contact<Real>(                            \
        const dem::ReferenceSystem<Real>&, const LabSphereReference<Real>&, std::size_t);     \
    template dem::ContactForce<Real> outer_boundary_contact<Real>(                            \
        const dem::ReferenceSystem<Real>&, const LabSphereReference<Real>&, std::size_t);     \
    template Vec3<Real> sink_attraction<Real>(const dem::ReferenceSystem<Real>&,              \
                                              const LabSphereReference<Real>&, std::size_t,   \
                                              std::size_t);                                   \
    template void add_labsphere_forces<Real>(dem::ReferenceSystem<Real>&,                     \
                                             LabSphereReference<Real>&);                      \
    template void prime<Real>(dem::ReferenceSystem<Real>&, LabSphereReference<Real>&);        \
    template void step<Real>(dem::ReferenceSystem<Real>&, LabSphereReference<Real>&);

VIPER_LABSPHERE_REFERENCE_INSTANTIATE(float)
VIPER_LABSPHERE_REFERENCE_INSTANTIATE(double)

#undef VIPER_LABSPHERE_REFERENCE_INSTANTIATE

}  // namespace viper::labsphere

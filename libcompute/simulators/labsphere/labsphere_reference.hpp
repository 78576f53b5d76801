// labsphere_reference.hpp — CPU reference of the LabSphere objects (thesis §7.1;
// docs/labsphere.md), for verification only.
//
// Extends the DEM reference (dem_reference.hpp) with the double-sphere boundary, wedges and
// sinks, with the operations of kernels/labsphere/labsphere.cl and wedge_contact.h in the same
// order, and the contact law of the DEM reference (dem::contact_law), not a copy of it. Forces
// are added after the DEM's (spheres, walls, gravity): boundary (inner, outer), wedges
// (ascending), then sinks (capture, else attraction), as the control sequence runs them.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/simulators/dem/dem_reference.hpp"

namespace viper::labsphere {

template <class Real>
struct LabSphereReference {
    using Vec3 = typename dem::ReferenceSystem<Real>::Vec3;

    bool has_boundary = false;
    Vec3 boundary_centre = Vec3::Zero();
    Real inner_radius = 0, outer_radius = 0;
    std::uint32_t boundary_material = 0;

    std::vector<Vec3> corner_a, corner_b, corner_c, wedge_normal;
    std::vector<std::uint32_t> wedge_material;

    std::vector<Vec3> sink_position;
    std::vector<Real> sink_radius, sink_strength, sink_range;
    std::vector<std::uint32_t> sink_captured;  // captured_count per sink

    std::vector<std::uint32_t> captured;  // per sphere: 0 free, k + 1 captured by sink k

    std::size_t wedge_count() const { return corner_a.size(); }
    std::size_t sink_count() const { return sink_position.size(); }
};

// Reads the LabSphere objects of a data set (labsphere_data.hpp); absent ones stay empty.
template <class Real>
LabSphereReference<Real> load_labsphere(const DataSet& data_set,
                                        std::string_view spheres = dem::kSpheres);
// Writes the state the steps change (captured flags, captured counts) back.
template <class Real>
void store_labsphere(const LabSphereReference<Real>& objects, DataSet& data_set,
                     std::string_view spheres = dem::kSpheres);

// ---- geometry (wedge_contact.h) ----
template <class Real>
struct WedgeTouch {
    bool touching = false;
    typename LabSphereReference<Real>::Vec3 normal = LabSphereReference<Real>::Vec3::Zero();
    Real overlap = 0;
};
// x_a = centre − a, ab = b − a, ac = c − a, normal = unit (b − a) × (c − a).
template <class Real>
WedgeTouch<Real> wedge_touch(const typename LabSphereReference<Real>::Vec3& x_a,
                             const typename LabSphereReference<Real>::Vec3& ab,
                             const typename LabSphereReference<Real>::Vec3& ac,
                             const typename LabSphereReference<Real>::Vec3& normal, Real radius);

// ---- forces on sphere i (force and torque on i; overlap 0 when not touching) ----
template <class Real>
dem::ContactForce<Real> wedge_contact(const dem::ReferenceSystem<Real>& system,
                                      const LabSphereReference<Real>& objects, std::size_t i,
                                      std::size_t wedge);
template <class Real>
dem::ContactForce<Real> inner_boundary_contact(const dem::ReferenceSystem<Real>& system,
                                               const LabSphereReference<Real>& objects,
                                               std::size_t i);
template <class Real>
dem::ContactForce<Real> outer_boundary_contact(const dem::ReferenceSystem<Real>& system,
                                               const LabSphereReference<Real>& objects,
                                               std::size_t i);
// strength (c − x) / max(d, radius)³ for d < range, else 0 (capture is not tested here).
template <class Real>
typename LabSphereReference<Real>::Vec3 sink_attraction(const dem::ReferenceSystem<Real>& system,
                                                        const LabSphereReference<Real>& objects,
                                                        std::size_t i, std::size_t sink);

// Adds the LabSphere forces to F, T of the last dem::compute_forces and applies the sinks
// (capture: x = c, v = ω = F = T = 0; captured spheres: v = ω = F = T = 0).
template <class Real>
void add_labsphere_forces(dem::ReferenceSystem<Real>& system, LabSphereReference<Real>& objects);
// dem::prime / dem::step with the LabSphere forces.
template <class Real>
void prime(dem::ReferenceSystem<Real>& system, LabSphereReference<Real>& objects);
template <class Real>
void step(dem::ReferenceSystem<Real>& system, LabSphereReference<Real>& objects);

}  // namespace viper::labsphere

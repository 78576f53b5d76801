// sph_reference.hpp — CPU reference of the SPH model of docs/sph.md, in double or float.
//
// Same equations and the same order of summation as the OpenCL kernels (kernels/sph/sph.cl):
// every particle gathers over its neighbours in ascending index, its own density term first.
// Centres are kept in double (the device keeps compensated float pairs, exact to ~2^-48
// relative), all other arithmetic is in Real. For verification only: O(n) per step through a
// cell list, single-threaded.
//
//   auto reference = sph::SphReference<double>::from(data_set);
//   reference.evaluate_forces();          // density, pressure and F at the initial state
//   for (int s = 0; s < 100; ++s) reference.step();
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/simulators/sph/sph_data.hpp"

namespace viper::sph {

template <class Real>
class SphReference {
  public:
    using Vec = std::array<Real, 3>;

    SphReference(const FluidParameters& fluid, std::vector<Double3> centres,
                 std::vector<Vec> velocities);
    // The particles of `group` and the parameters of `data_set`, the moving boundary's included
    // (forces, density and pressure are taken as they are: call evaluate_forces() for a fresh
    // start).
    static SphReference from(const DataSet& data_set, std::string_view group = kFluid);

    // The walls' displacement and velocity and the spring that pulls them (moving_boundary.hpp);
    // the constructor's boundary is at rest with the default spring.
    void set_boundary(const MovingBoundary& boundary, const BoundarySpring& spring);
    const MovingBoundary& boundary() const { return boundary_; }

    // Density and pressure at the current positions, then forces with the current velocities.
    void evaluate_forces();
    // One velocity-Verlet step: v += dt/2 F/m; x += dt v and the boundary advanced by dt (the
    // drift); evaluate_forces(); v += dt/2 F/m.
    void step();

    std::size_t size() const { return centres_.size(); }
    const std::vector<Double3>& centres() const { return centres_; }
    const std::vector<Vec>& velocities() const { return velocities_; }
    const std::vector<Vec>& forces() const { return forces_; }
    const std::vector<Real>& densities() const { return densities_; }
    const std::vector<Real>& pressures() const { return pressures_; }
    // Neighbours j != i with |x_i − x_j| < h at the last evaluation, ascending.
    const std::vector<std::vector<std::uint32_t>>& neighbours() const { return neighbours_; }
    const FluidParameters& fluid() const { return fluid_; }
    // Σ m v (in double, whatever Real is).
    Double3 momentum() const;

    // The equation of state of docs/sph.md.
    Real pressure(Real density) const;

  private:
    void find_neighbours();
    void compute_densities();
    void compute_forces();

    FluidParameters fluid_;
    MovingBoundary boundary_;
    BoundarySpring spring_;
    Tank tank_;  // the tank displaced by boundary_
    std::vector<Double3> centres_;
    std::vector<Vec> velocities_;
    std::vector<Vec> forces_;
    std::vector<Real> densities_;
    std::vector<Real> pressures_;
    std::vector<std::vector<std::uint32_t>> neighbours_;
};

extern template class SphReference<float>;
extern template class SphReference<double>;

}  // namespace viper::sph

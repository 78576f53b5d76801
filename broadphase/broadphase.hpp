// broadphase.hpp — the neighbour search every particle method uses (thesis §3.2).
//
// Whatever the method, the result is the same canonical data: for each particle i, the list of
// all j != i with |x_i - x_j| < R_i + R_j + skin, in ascending j, as two device buffers
//   counts[i]                       list length (may exceed capacity only during a failed build)
//   neighbours[i * capacity + k]    k-th neighbour, k < counts[i]
// Because the lists are canonical, force gathers over them give the same bits whichever method
// built them. A method never truncates a list: it detects overflow and rebuilds with more room.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "libcompute/runtime/data/value.hpp"
#include "libcompute/runtime/ids.hpp"
#include "libcompute/runtime/opencl/context.hpp"

namespace viper {

// The particles to search: centres as compensated float4 pairs, radii as floats.
struct ParticleBuffers {
    BufferId position = kNoBuffer;
    BufferId position_low = kNoBuffer;
    BufferId radius = kNoBuffer;
    std::uint32_t count = 0;
};

struct BroadphaseSettings {
    float max_radius = 0.5f;     // largest R over all particles
    float skin = 0.f;            // added to R_i + R_j in the list cutoff (Verlet skin)
    Float3 bounds_min{};         // region the search structure covers; particles outside still
    Float3 bounds_max{1, 1, 1};  // work (clamped into border cells), only less efficiently
};

struct NeighbourLists {
    BufferId counts = kNoBuffer;
    BufferId neighbours = kNoBuffer;
    std::uint32_t capacity = 0;  // entries per particle
};

struct BroadphaseStats {
    std::uint64_t builds = 0;
    std::uint64_t overflow_rebuilds = 0;  // builds repeated because a capacity was too small
    std::uint32_t max_neighbours = 0;     // longest list of the last build
    std::size_t device_bytes = 0;         // memory the method holds on the device
};

class Broadphase {
  public:
    virtual ~Broadphase() = default;
    virtual std::string_view name() const = 0;
    // Builds the lists for the particles' current positions.
    virtual void build(const ParticleBuffers& particles, const BroadphaseSettings& settings) = 0;
    virtual const NeighbourLists& lists() const = 0;
    virtual BroadphaseStats stats() const = 0;
};

// The methods by name (broadphase_names(): binning, neighbour_lists, compound, uniform_grid, ...);
// an unknown name throws Error listing the known ones.
std::unique_ptr<Broadphase> make_broadphase(std::string_view name, ComputeContext& context);
std::vector<std::string> broadphase_names();
// The names as one line "binning, neighbour_lists, ..." for messages and help texts.
std::string broadphase_name_list();

}  // namespace viper

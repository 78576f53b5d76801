// scene_memory.hpp — how much memory a scene needs, checked before anything is allocated.
//
// A typo in a scene (a spacing of 1e-5, a count of 1e9) would otherwise grow vectors until the
// machine runs out. The loader estimates the bytes of the particles it is about to create from
// the data model's attribute layout and refuses, naming the key, when they exceed the host's
// physical memory; the simulator's caller checks the device the same way once a device is known:
//
//   const scene::MemoryEstimate need = scene::estimate_scene_memory(scene);
//   scene::check_device_memory(need, device.global_memory_bytes, device.max_allocation_bytes,
//                              scene.source);
#pragma once

#include <cstdint>
#include <string>

#include "libcompute/runtime/data/data_set.hpp"

namespace viper::scene {

struct Scene;

// Bytes one particle of a group costs, from its base attributes (Attribute::stride()).
struct ParticleCost {
    std::uint64_t attribute_bytes = 0;  // every base attribute: the host storage
    std::uint64_t device_bytes = 0;  // attributes with a device buffer (Simulation/Visualization)
    std::uint64_t largest_device_attribute = 0;  // the widest attribute with a device buffer
};
ParticleCost particle_cost(const ObjectGroup& group);

struct MemoryEstimate {
    std::uint64_t host_bytes = 0;
    std::uint64_t device_bytes = 0;
    std::uint64_t largest_device_buffer = 0;  // compared with CL_DEVICE_MAX_MEM_ALLOC_SIZE
};

// The broad phase's device buffers per particle (hash_grid, the largest of the methods): sorted
// cell keys and ids (2 × 4), sorted position and position_low (2 × 16), sorted radius (4), list
// counts (4) and the neighbour lists at their initial capacity of 32 entries (32 × 4).
inline constexpr std::uint64_t kNeighbourListBytesPerParticle = std::uint64_t{32} * 4;
inline constexpr std::uint64_t kBroadphaseBytesPerParticle =
    std::uint64_t{2 * 4 + 2 * 16 + 4 + 4} + kNeighbourListBytesPerParticle;

// `count` particles of `cost`. Host: the attributes three times over (the storage, the slack of
// its growth by doubling, the initial state captured for reset) plus `loader_bytes` per particle
// the loader holds while building (its copies for overlap checks). Device: the attributes with a
// buffer plus the broad phase.
MemoryEstimate estimate_particles(const ParticleCost& cost, double count,
                                  std::uint64_t loader_bytes = 0);

// The whole scene as loaded: every particle group of every data set.
MemoryEstimate estimate_scene_memory(const Scene& scene);
MemoryEstimate estimate_data_set_memory(const DataSet& data_set);

// Physical memory of this machine (sysconf), 0 when unknown.
std::uint64_t physical_memory_bytes();

// The host memory a scene may use and what that limit is, for messages: `requested` bytes if
// not 0 (LoadOptions::host_memory_limit), else the smaller of the physical memory and the
// process's address-space limit (ulimit -v, RLIMIT_AS).
struct HostLimit {
    std::uint64_t bytes = 0;  // 0: unknown, not checked
    std::string what;         // "physical memory", "the address-space limit (ulimit -v)", …
};
HostLimit host_memory_limit(std::uint64_t requested);

// "" when `estimate` fits `host_limit` bytes (0: no limit), else what it needs, for a message
// "… need <this>": "about 31.2 GB of host memory, more than the 24.6 GB of physical memory".
std::string host_shortfall(const MemoryEstimate& estimate, std::uint64_t host_limit,
                           std::string_view what_limit = "physical memory");
// The same for a device (either limit 0: not checked): "about 9 GB of device memory, more than
// the device's 8 GB (CL_DEVICE_GLOBAL_MEM_SIZE)" or "a device buffer of about …".
std::string device_shortfall(const MemoryEstimate& estimate, std::uint64_t global_memory_bytes,
                             std::uint64_t max_allocation_bytes);
// Throws Error "<source>: the scene needs about ... of device memory ..." when it does not fit.
void check_device_memory(const MemoryEstimate& estimate, std::uint64_t global_memory_bytes,
                         std::uint64_t max_allocation_bytes, const std::string& source);

// "6.5 GB", "312 bytes" (decimal units, 3 significant digits).
std::string text_bytes(double bytes);

}  // namespace viper::scene

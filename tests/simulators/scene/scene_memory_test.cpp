// scene_memory_test.cpp — the memory estimate of scenes (scene/scene_memory.hpp): bytes per
// particle from the data model's layout, the host and device limits and their messages.
#include "libcompute/simulators/scene/scene_memory.hpp"

#include <sys/resource.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/scene/scene.hpp"
#include "libcompute/simulators/sph/sph_data.hpp"

namespace viper::scene {
namespace {

TEST(ParticleCost, IsTheSumOfTheGroupsAttributes) {
    DataSet data_set("d");
    dem::make_dem_data_set(data_set, {});
    const ParticleCost cost = particle_cost(data_set.group(dem::kSpheres));
    // position, position_low, velocity, angular_velocity, orientation, force, torque (7 × 16 B:
    // Float3 is 16 bytes like cl_float3) and radius, mass, material, max_overlap, selected (5 ×
    // 4 B; selected has a visualization buffer, the others a simulation buffer).
    EXPECT_EQ(cost.attribute_bytes, 7u * 16u + 5u * 4u);
    EXPECT_EQ(cost.device_bytes, cost.attribute_bytes);  // every one has a device buffer
    EXPECT_EQ(cost.largest_device_attribute, 16u);

    DataSet fluid("f");
    // position, position_low, velocity, force (4 × 16 B), density, pressure, mass, radius,
    // selected (5 × 4 B).
    EXPECT_EQ(particle_cost(sph::add_fluid_group(fluid)).attribute_bytes, 4u * 16u + 5u * 4u);
}

TEST(MemoryEstimate, CountsTheAttributesThriceTheLoaderAndTheBroadPhase) {
    const ParticleCost cost{
        .attribute_bytes = 128, .device_bytes = 100, .largest_device_attribute = 16};
    const MemoryEstimate e = estimate_particles(cost, 99'999'999, 64);
    // Host: storage, its growth slack and the initial snapshot (3 × 128) plus the loader's 64.
    EXPECT_EQ(e.host_bytes, 99'999'999ull * (3 * 128 + 64));
    EXPECT_GT(e.host_bytes, 6'500'000'000ull);  // the 6.5 GB of the issue's lattice, and more
    EXPECT_EQ(e.device_bytes, 99'999'999ull * (100 + kBroadphaseBytesPerParticle));
    EXPECT_EQ(e.largest_device_buffer, 99'999'999ull * kNeighbourListBytesPerParticle);
    // A count no machine holds saturates instead of wrapping.
    EXPECT_EQ(estimate_particles(cost, 1e300).host_bytes, UINT64_MAX);
}

TEST(MemoryEstimate, OfALoadedSceneIsItsParticlesAndWalls) {
    const Scene scene = parse_scene(R"({"version": 1, "datasets": [{"name": "a",
        "materials": [{"name": "m", "density": 1000, "stiffness": 1e4}],
        "domain": {"min": [0, 0, 0], "max": [4, 4, 4]},
        "groups": [{"radius": 0.5, "generator": {"type": "cubic_lattice"}}]}]})",
                                    "s.json");
    const DataSet& set = scene.data_sets.active();
    const MemoryEstimate e = estimate_scene_memory(scene);
    const std::uint64_t spheres = set.group(dem::kSpheres).size();  // 4³ = 64
    const std::uint64_t walls = set.group(dem::kWalls).size();      // 6
    ASSERT_EQ(spheres, 64u);
    const std::uint64_t wall_bytes = particle_cost(set.group(dem::kWalls)).attribute_bytes;
    EXPECT_EQ(e.host_bytes, 3 * (spheres * (7 * 16 + 5 * 4) + walls * wall_bytes));
}

TEST(MemoryLimits, MessagesNameTheEstimateAndTheLimit) {
    const MemoryEstimate e{.host_bytes = 31'200'000'000,
                           .device_bytes = 9'000'000'000,
                           .largest_device_buffer = 3'000'000'000};
    EXPECT_EQ(host_shortfall(e, 24'600'000'000),
              "about 31.2 GB of host memory, more than the 24.6 GB of physical memory");
    EXPECT_EQ(host_shortfall(e, 0), "");  // unknown: not checked
    EXPECT_EQ(device_shortfall(e, 8'000'000'000, 0),
              "about 9 GB of device memory, more than the device's 8 GB "
              "(CL_DEVICE_GLOBAL_MEM_SIZE)");
    EXPECT_EQ(device_shortfall(e, 80'000'000'000, 2'000'000'000),
              "a device buffer of about 3 GB, more than the device's largest allocation of 2 GB "
              "(CL_DEVICE_MAX_MEM_ALLOC_SIZE)");
    EXPECT_THAT([&] { check_device_memory(e, 8'000'000'000, 0, "big.json"); },
                testing::ThrowsMessage<Error>(
                    "big.json: the scene needs about 9 GB of device memory, more than the "
                    "device's 8 GB (CL_DEVICE_GLOBAL_MEM_SIZE); use fewer particles or a device "
                    "with more memory"));
    EXPECT_NO_THROW(check_device_memory(e, 80'000'000'000, 4'000'000'000, "big.json"));
    EXPECT_GT(physical_memory_bytes(), 0u);
    EXPECT_EQ(text_bytes(312), "312 bytes");
    EXPECT_EQ(text_bytes(6.5e9), "6.5 GB");
}

TEST(MemoryLimits, TheHostLimitIsTheSmallerOfPhysicalMemoryAndTheAddressSpace) {
    EXPECT_EQ(host_memory_limit(1000).bytes, 1000u);
    EXPECT_EQ(host_memory_limit(1000).what, "the memory limit (LoadOptions::host_memory_limit)");
    rlimit saved{};
    ASSERT_EQ(getrlimit(RLIMIT_AS, &saved), 0);
    // Half the physical memory: the soft limit only bounds new mappings, and none is made until
    // it is restored.
    const rlim_t lowered = physical_memory_bytes() / 2;
    if (lowered == 0 || (saved.rlim_max != RLIM_INFINITY && saved.rlim_max < lowered)) {
        GTEST_SKIP() << "no physical memory size, or a hard address-space limit below half of it";
    }
    rlimit low = saved;
    low.rlim_cur = saved.rlim_cur == RLIM_INFINITY ? lowered : std::min(saved.rlim_cur, lowered);
    ASSERT_EQ(setrlimit(RLIMIT_AS, &low), 0);
    const HostLimit limit = host_memory_limit(0);
    ASSERT_EQ(setrlimit(RLIMIT_AS, &saved), 0);  // restored before any assertion can return
    EXPECT_EQ(limit.bytes, low.rlim_cur);
    EXPECT_EQ(limit.what, "the address-space limit (ulimit -v)");
}

}  // namespace
}  // namespace viper::scene

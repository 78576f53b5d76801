// broadphase_fixtures.hpp — clouds of particles, their upload as compensated centres, and the
// comparison with the CPU reference, shared by the broad-phase specifications.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>
#include <span>
#include <vector>

#include "broadphase/broadphase.hpp"
#include "broadphase/neighbour_reference.hpp"
#include "kernels/common/viper_shared.h"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "support/test_context.hpp"

namespace viper::testing {

struct Cloud {
    std::vector<reference::Centre> centres;
    std::vector<double> radii;
    std::size_t size() const { return centres.size(); }
    double max_radius() const {
        return radii.empty() ? 0.5 : *std::max_element(radii.begin(), radii.end());
    }
};

inline double uniform01(std::mt19937_64& random) {
    return double(random() >> 11) * 0x1.0p-53;  // mt19937_64 is specified exactly: portable
}

// Uniform random centres in a cube of side `side` starting at `offset` on every axis (seeded).
inline Cloud random_cloud(std::size_t n, double side, double r_min, double r_max,
                          std::uint64_t seed, double offset = 0) {
    std::mt19937_64 random(seed);
    Cloud cloud;
    for (std::size_t i = 0; i < n; ++i) {
        cloud.centres.push_back({offset + side * uniform01(random),
                                 offset + side * uniform01(random),
                                 offset + side * uniform01(random)});
        cloud.radii.push_back(r_min + (r_max - r_min) * uniform01(random));
    }
    return cloud;
}

// The cube side that gives radius-r spheres a packing fraction `phi` (overlaps allowed).
inline double side_for_packing(std::size_t n, double r, double phi) {
    return std::cbrt(double(n) * (4.0 / 3.0) * 3.14159265358979 * r * r * r / phi);
}

// A simple-cubic lattice of radius-0.5 spheres, spacing 1 (touching), shuffled ids so lists
// are not trivially sorted by construction.
inline Cloud lattice_cloud(std::size_t n, std::uint64_t seed) {
    const auto side = static_cast<std::size_t>(std::ceil(std::cbrt(double(n))));
    Cloud cloud;
    for (std::size_t k = 0; k < n; ++k)
        cloud.centres.push_back({double(k % side) + 0.5, double(k / side % side) + 0.5,
                                 double(k / (side * side)) + 0.5});
    std::mt19937_64 random(seed);
    std::shuffle(cloud.centres.begin(), cloud.centres.end(), random);
    cloud.radii.assign(n, 0.5);
    return cloud;
}

// Everything in a few cells: `clusters` balls of radius 0.4 filled with small spheres
// (R = 0.05), plus one sphere of R = 0.5 that sets the cell size — crowded cells, long lists.
inline Cloud clustered_cloud(std::size_t n, std::size_t clusters, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    Cloud cloud;
    std::vector<reference::Centre> middles;
    for (std::size_t c = 0; c < clusters; ++c)
        middles.push_back(
            {1 + 8 * uniform01(random), 1 + 8 * uniform01(random), 1 + 8 * uniform01(random)});
    for (std::size_t i = 0; i < n; ++i) {
        const auto& m = middles[i % clusters];
        cloud.centres.push_back({m[0] + 0.4 * (uniform01(random) - 0.5),
                                 m[1] + 0.4 * (uniform01(random) - 0.5),
                                 m[2] + 0.4 * (uniform01(random) - 0.5)});
        cloud.radii.push_back(i == 0 ? 0.5 : 0.05);
    }
    return cloud;
}

// A cloud on the device, as the broad phases read it (compensated float4 centres, radii).
class DeviceCloud {
  public:
    explicit DeviceCloud(const Cloud& cloud) { upload(cloud); }
    ~DeviceCloud() {
        for (const auto id : {particles_.position, particles_.position_low, particles_.radius})
            if (id != kNoBuffer)
                buffers().destroy(id);
    }
    DeviceCloud(const DeviceCloud&) = delete;
    DeviceCloud& operator=(const DeviceCloud&) = delete;

    // Writes new centres and radii, into the existing buffers while they are large enough.
    const ParticleBuffers& upload(const Cloud& cloud) {
        const auto n = cloud.size();
        std::vector<cl_float4> hi(n), lo(n);
        std::vector<float> radius(n);
        for (std::size_t i = 0; i < n; ++i) {
            for (int c = 0; c < 3; ++c) {
                const auto [h, l] = dem::split(cloud.centres[i][c]);
                hi[i].s[c] = h;
                lo[i].s[c] = l;
            }
            hi[i].s[3] = lo[i].s[3] = 0;
            radius[i] = static_cast<float>(cloud.radii[i]);
        }
        write(particles_.position, "test position", hi);
        write(particles_.position_low, "test position_low", lo);
        write(particles_.radius, "test radius", radius);
        particles_.count = static_cast<std::uint32_t>(n);
        return particles_;
    }
    const ParticleBuffers& particles() const { return particles_; }

  private:
    static BufferManager& buffers() { return test_context().buffers(); }
    template <typename T>
    void write(BufferId& id, const char* name, const std::vector<T>& values) {
        const auto bytes = std::max<std::size_t>(values.size(), 1) * sizeof(T);
        if (id == kNoBuffer)
            id = buffers().create(name, bytes);
        else if (buffers().size(id) < bytes)
            buffers().resize(id, bytes, /*preserve=*/false);
        buffers().write(id, std::span<const T>(values));
    }
    ParticleBuffers particles_;
};

// Settings covering [min, max] for the cloud's largest radius.
inline BroadphaseSettings settings_for(const Cloud& cloud, float skin, Float3 min, Float3 max) {
    return {static_cast<float>(cloud.max_radius()), skin, min, max};
}

// Downloads a method's lists; a list longer than the capacity is a failure (truncated).
inline std::vector<std::vector<std::uint32_t>> read_lists(const Broadphase& method, std::size_t n) {
    std::vector<std::vector<std::uint32_t>> result(n);
    if (n == 0)
        return result;
    auto& buffers = test_context().buffers();
    const auto& lists = method.lists();
    const auto counts = buffers.read_all<std::uint32_t>(lists.counts);
    const auto entries = buffers.read_all<std::uint32_t>(lists.neighbours);
    for (std::size_t i = 0; i < n; ++i) {
        EXPECT_LE(counts[i], lists.capacity) << method.name() << ": list " << i << " truncated";
        const auto length = std::min<std::size_t>(counts[i], lists.capacity);
        result[i].assign(entries.begin() + i * lists.capacity,
                         entries.begin() + i * lists.capacity + length);
    }
    return result;
}

// Compares with the CPU reference (brute force below 5000 particles, else the cell-list
// reference that equals it). Pairs closer to the cutoff than kBorder (relative) may go either
// way: the device decides with float32 differences of compensated centres (relative error
// ~1e-7 of the distance), the reference with doubles. Returns the number of reference pairs,
// so callers can check their scene is not void.
inline std::size_t expect_same_lists(const Cloud& cloud, double skin,
                                     const std::vector<std::vector<std::uint32_t>>& device,
                                     std::string_view label = "") {
    constexpr double kBorder = 1e-5;
    const auto expected = cloud.size() < 5000
                              ? reference::brute_force_neighbours(cloud.centres, cloud.radii, skin)
                              : reference::cell_list_neighbours(cloud.centres, cloud.radii, skin);
    std::size_t pairs = 0, failures = 0;
    for (std::size_t i = 0; i < device.size() && failures < 10; ++i) {
        EXPECT_TRUE(std::is_sorted(device[i].begin(), device[i].end())) << label << " list " << i;
        auto borderline = [&](std::uint32_t j) {
            double squared = 0;
            for (int c = 0; c < 3; ++c) {
                const double d = cloud.centres[i][c] - cloud.centres[j][c];
                squared += d * d;
            }
            const double cutoff = cloud.radii[i] + cloud.radii[j] + skin;
            return std::abs(std::sqrt(squared) - cutoff) < kBorder * cutoff;
        };
        std::vector<std::uint32_t> missing, extra;
        std::set_difference(expected[i].begin(), expected[i].end(), device[i].begin(),
                            device[i].end(), std::back_inserter(missing));
        std::set_difference(device[i].begin(), device[i].end(), expected[i].begin(),
                            expected[i].end(), std::back_inserter(extra));
        for (const auto j : missing) {
            EXPECT_TRUE(borderline(j)) << label << ": pair " << i << "-" << j << " missing";
            failures += !borderline(j);
        }
        for (const auto j : extra) {
            EXPECT_TRUE(borderline(j)) << label << ": pair " << i << "-" << j << " extra";
            failures += !borderline(j);
        }
        pairs += expected[i].size();
    }
    return pairs;
}

}  // namespace viper::testing

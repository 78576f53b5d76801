// scene_memory.cpp — see scene_memory.hpp.
#include "libcompute/simulators/scene/scene_memory.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/scene/scene.hpp"

namespace viper::scene {

namespace {

bool has_device_buffer(const Attribute& attribute) {
    return attribute.flags() != BufferFlags::None;
}

std::uint64_t saturated(double bytes) {
    return bytes >= 1.8e19 ? UINT64_MAX : static_cast<std::uint64_t>(std::max(bytes, 0.0));
}

}  // namespace

std::string text_bytes(double bytes) {
    static constexpr const char* kUnits[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
    std::size_t unit = 0;
    while (bytes >= 1000 && unit + 1 < std::size(kUnits)) {
        bytes /= 1000;
        ++unit;
    }
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, unit == 0 ? "%.0f %s" : "%.3g %s", bytes, kUnits[unit]);
    return buffer;
}

ParticleCost particle_cost(const ObjectGroup& group) {
    ParticleCost cost;
    for (const Attribute& attribute : group.attributes()) {
        cost.attribute_bytes += attribute.stride();
        if (has_device_buffer(attribute)) {
            cost.device_bytes += attribute.stride();
            cost.largest_device_attribute =
                std::max<std::uint64_t>(cost.largest_device_attribute, attribute.stride());
        }
    }
    return cost;
}

MemoryEstimate estimate_particles(const ParticleCost& cost, double count,
                                  std::uint64_t loader_bytes) {
    count = std::max(count, 0.0);  // NaN and negatives: nothing
    MemoryEstimate estimate;
    estimate.host_bytes = saturated(count * (3.0 * static_cast<double>(cost.attribute_bytes) +
                                             static_cast<double>(loader_bytes)));
    estimate.device_bytes =
        saturated(count * static_cast<double>(cost.device_bytes + kBroadphaseBytesPerParticle));
    estimate.largest_device_buffer =
        saturated(count * static_cast<double>(std::max(cost.largest_device_attribute,
                                                       kNeighbourListBytesPerParticle)));
    return estimate;
}

MemoryEstimate estimate_data_set_memory(const DataSet& data_set) {
    MemoryEstimate total;
    for (const ObjectGroup& group : data_set.groups()) {
        const MemoryEstimate part =
            estimate_particles(particle_cost(group), static_cast<double>(group.size()));
        total.host_bytes += part.host_bytes;
        total.device_bytes += part.device_bytes;
        total.largest_device_buffer =
            std::max(total.largest_device_buffer, part.largest_device_buffer);
    }
    return total;
}

MemoryEstimate estimate_scene_memory(const Scene& scene) {
    MemoryEstimate total;
    for (const DataSet& data_set : scene.data_sets.all()) {
        const MemoryEstimate part = estimate_data_set_memory(data_set);
        total.host_bytes += part.host_bytes;
        total.device_bytes += part.device_bytes;
        total.largest_device_buffer =
            std::max(total.largest_device_buffer, part.largest_device_buffer);
    }
    return total;
}

std::uint64_t physical_memory_bytes() {
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long page_size = sysconf(_SC_PAGESIZE);
    if (pages <= 0 || page_size <= 0) {
        return 0;
    }
    return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size);
}

namespace {
// "about 6.5 GB", or "more than 18.4 EB" for an estimate that saturated.
std::string about(std::uint64_t bytes) {
    return (bytes == UINT64_MAX ? "more than " : "about ") + text_bytes(static_cast<double>(bytes));
}
}  // namespace

HostLimit host_memory_limit(std::uint64_t requested) {
    if (requested != 0) {
        return {requested, "the memory limit (LoadOptions::host_memory_limit)"};
    }
    HostLimit limit{physical_memory_bytes(), "physical memory"};
    rlimit address_space{};
    if (getrlimit(RLIMIT_AS, &address_space) == 0 && address_space.rlim_cur != RLIM_INFINITY &&
        (limit.bytes == 0 || address_space.rlim_cur < limit.bytes)) {
        limit = {static_cast<std::uint64_t>(address_space.rlim_cur),
                 "the address-space limit (ulimit -v)"};
    }
    return limit;
}

std::string host_shortfall(const MemoryEstimate& estimate, std::uint64_t host_limit,
                           std::string_view what_limit) {
    if (host_limit == 0 || estimate.host_bytes <= host_limit) {
        return "";
    }
    return about(estimate.host_bytes) + " of host memory, more than the " +
           text_bytes(static_cast<double>(host_limit)) + " of " + std::string(what_limit);
}

std::string device_shortfall(const MemoryEstimate& estimate, std::uint64_t global_memory_bytes,
                             std::uint64_t max_allocation_bytes) {
    if (global_memory_bytes != 0 && estimate.device_bytes > global_memory_bytes) {
        return about(estimate.device_bytes) + " of device memory, more than the device's " +
               text_bytes(static_cast<double>(global_memory_bytes)) +
               " (CL_DEVICE_GLOBAL_MEM_SIZE)";
    }
    if (max_allocation_bytes != 0 && estimate.largest_device_buffer > max_allocation_bytes) {
        return "a device buffer of " + about(estimate.largest_device_buffer) +
               ", more than the device's largest allocation of " +
               text_bytes(static_cast<double>(max_allocation_bytes)) +
               " (CL_DEVICE_MAX_MEM_ALLOC_SIZE)";
    }
    return "";
}

void check_device_memory(const MemoryEstimate& estimate, std::uint64_t global_memory_bytes,
                         std::uint64_t max_allocation_bytes, const std::string& source) {
    const std::string reason =
        device_shortfall(estimate, global_memory_bytes, max_allocation_bytes);
    if (!reason.empty()) {
        throw Error(source + ": the scene needs " + reason +
                    "; use fewer particles or a device with more memory");
    }
}

}  // namespace viper::scene

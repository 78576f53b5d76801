// kernel_manager.hpp — programs and kernels addressed by id (thesis §2.2).
//
// Programs are built from the sources embedded in the library (kernel_sources.hpp) with
// `-cl-std=CL1.2` plus the caller's defines and options, and cached in-process per
// (source hash, options, device). Kernels are created from programs, take arguments by index
// and are enqueued with global/local sizes on the context's in-order queue. With profiling on,
// every launch is timed from its OpenCL event so benchmarks can report time per kernel.
//
// A build failure throws viper::Error carrying the full build log; a failing launch throws
// viper::Error naming the call, the kernel and the symbolic CL code.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "libcompute/runtime/ids.hpp"
#include "libcompute/runtime/opencl/context.hpp"

namespace viper {

class BufferManager;

struct BuildOptions {
    std::vector<std::pair<std::string, std::string>> defines;  // -D NAME=VALUE
    std::string extra;  // further compiler options, e.g. "-cl-mad-enable"

    // The full option string passed to clBuildProgram (always starts with -cl-std=CL1.2).
    std::string to_string() const;
};

// Up to three dimensions; unused dimensions are 1. A local range of {} lets the driver choose.
struct WorkRange {
    std::array<std::size_t, 3> sizes{0, 1, 1};
    unsigned dimensions = 0;  // 0 = not given

    WorkRange() = default;
    WorkRange(std::size_t x) : sizes{x, 1, 1}, dimensions(1) {}  // NOLINT: implicit on purpose
    WorkRange(std::size_t x, std::size_t y) : sizes{x, y, 1}, dimensions(2) {}
    WorkRange(std::size_t x, std::size_t y, std::size_t z) : sizes{x, y, z}, dimensions(3) {}
};

// The smallest multiple of `multiple` that is >= n (global sizes must be multiples of local).
constexpr std::size_t round_up(std::size_t n, std::size_t multiple) {
    return multiple == 0 ? n : (n + multiple - 1) / multiple * multiple;
}

// Time spent in one kernel, summed over its launches (profiling events, device clock).
struct KernelTiming {
    std::string kernel;
    std::uint64_t launches = 0;
    double total_ms = 0;
    double min_ms = 0;
    double max_ms = 0;
};

class KernelManager {
  public:
    KernelManager(ComputeContext::Native& native, const DeviceInfo& device, bool profiling,
                  const BufferManager& buffers);
    ~KernelManager();
    KernelManager(const KernelManager&) = delete;
    KernelManager& operator=(const KernelManager&) = delete;

    // Builds an embedded source ("common/self_check.cl"), resolving its #includes.
    ProgramId build_program(std::string_view source_path, const BuildOptions& options = {});
    // Builds source text the caller supplies; `name` appears in compiler messages.
    ProgramId build_program_from_source(std::string_view name, std::string_view source,
                                        const BuildOptions& options = {});
    std::size_t cached_program_count() const;
    std::size_t program_cache_hits() const;

    KernelId create_kernel(ProgramId program, std::string_view kernel_name);
    // Convenience: build (or reuse) the program and create a kernel from it.
    KernelId create_kernel(std::string_view source_path, std::string_view kernel_name,
                           const BuildOptions& options = {});
    const std::string& kernel_name(KernelId kernel) const;

    void set_arg(KernelId kernel, unsigned index, BufferId buffer);
    void set_arg_bytes(KernelId kernel, unsigned index, const void* value, std::size_t bytes);
    void set_local_arg(KernelId kernel, unsigned index, std::size_t bytes);
    template <class T>
    void set_arg(KernelId kernel, unsigned index, const T& value) {
        static_assert(std::is_trivially_copyable_v<T> && !std::is_pointer_v<T>,
                      "kernel arguments are plain values; pass buffers by BufferId");
        set_arg_bytes(kernel, index, &value, sizeof(T));
    }

    // Sets arguments 0, 1, 2, ... in order (buffers by BufferId, values as with set_arg).
    template <class... Args>
    void set_args(KernelId kernel, const Args&... args) {
        unsigned index = 0;
        (set_arg(kernel, index++, args), ...);
    }

    void enqueue(KernelId kernel, const WorkRange& global, const WorkRange& local = {});
    // One work-item per element: `count` rounded up to a multiple of `local` (the kernel guards
    // i >= count); nothing is enqueued for count 0.
    void enqueue_elements(KernelId kernel, std::size_t count, std::size_t local);

    // Per-kernel times of all launches since the last reset (waits for them to finish).
    // Empty when the context was created without profiling.
    std::vector<KernelTiming> timings();
    void reset_timings();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace viper

#include "libcompute/runtime/opencl/kernel_manager.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>

#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/detail/cl.hpp"
#include "libcompute/runtime/opencl/kernel_sources.hpp"
#include "libcompute/runtime/opencl/native.hpp"

namespace viper {

namespace {

// Launch events are folded into the totals once this many are pending, so a long profiled run
// does not hold an unbounded number of events.
constexpr std::size_t kMaxPendingEvents = 4096;

std::uint64_t fnv1a(std::string_view text) {
    std::uint64_t hash = 1469598103934665603ull;
    for (const char c : text) {
        hash ^= static_cast<unsigned char>(c);
        hash *= 1099511628211ull;
    }
    return hash;
}

}  // namespace

std::string BuildOptions::to_string() const {
    std::string options = "-cl-std=CL1.2";
    for (const auto& [name, value] : defines) {
        options += " -D" + name;
        if (!value.empty())
            options += "=" + value;
    }
    if (!extra.empty())
        options += " " + extra;
    return options;
}

struct KernelManager::Impl {
    struct Program {
        std::string name;
        cl::Program program;
    };
    struct Kernel {
        std::string name;
        cl::Kernel kernel;
        KernelTiming timing;
    };
    struct PendingLaunch {
        std::uint32_t kernel;
        cl::Event event;
    };

    ComputeContext::Native& native;
    DeviceInfo device;
    bool profiling;
    const BufferManager& buffers;
    std::vector<Program> programs;
    std::vector<Kernel> kernels;
    // (source hash, options) -> program; one KernelManager serves one device.
    std::map<std::pair<std::uint64_t, std::string>, std::uint32_t> cache;
    std::size_t cache_hits = 0;
    std::vector<PendingLaunch> pending;

    Kernel& kernel(KernelId id) {
        const auto index = static_cast<std::uint32_t>(id);
        if (index >= kernels.size())
            throw Error("kernel id " + std::to_string(index) + " does not exist");
        return kernels[index];
    }

    Program& program(ProgramId id) {
        const auto index = static_cast<std::uint32_t>(id);
        if (index >= programs.size())
            throw Error("program id " + std::to_string(index) + " does not exist");
        return programs[index];
    }

    ProgramId build(std::string_view name, const std::string& source, const BuildOptions& options) {
        const auto option_string = options.to_string();
        const auto key = std::make_pair(fnv1a(source), option_string);
        if (const auto found = cache.find(key); found != cache.end()) {
            ++cache_hits;
            return ProgramId{found->second};
        }
        cl::Program built;
        try {
            built = cl::Program(native.context, source);
            built.build(std::vector<cl::Device>{native.device}, option_string.c_str());
        } catch (const cl::Error& error) {
            std::string log;
            try {
                log = built.getBuildInfo<CL_PROGRAM_BUILD_LOG>(native.device);
            } catch (const cl::Error&) {
                log = "(no build log available)";
            }
            throw Error("building OpenCL program '" + std::string(name) + "' for device '" +
                        device.name + "' failed: " + error.what() + " returned " +
                        cl_error_name(error.err()) + "\noptions: " + option_string +
                        "\nbuild log:\n" + log);
        }
        const auto id = static_cast<std::uint32_t>(programs.size());
        programs.push_back({std::string(name), std::move(built)});
        cache.emplace(key, id);
        return ProgramId{id};
    }

    void collect_pending() {
        for (auto& launch : pending) {
            detail::cl_guard("reading profiling events", [&] {
                launch.event.wait();
                const auto start = launch.event.getProfilingInfo<CL_PROFILING_COMMAND_START>();
                const auto end = launch.event.getProfilingInfo<CL_PROFILING_COMMAND_END>();
                const double ms = static_cast<double>(end - start) * 1e-6;
                auto& timing = kernels[launch.kernel].timing;
                timing.min_ms = timing.launches == 0 ? ms : std::min(timing.min_ms, ms);
                timing.max_ms = std::max(timing.max_ms, ms);
                timing.total_ms += ms;
                ++timing.launches;
            });
        }
        pending.clear();
    }
};

KernelManager::KernelManager(ComputeContext::Native& native, const DeviceInfo& device,
                             bool profiling, const BufferManager& buffers)
    : impl_(std::make_unique<Impl>(Impl{native, device, profiling, buffers, {}, {}, {}, 0, {}})) {}

KernelManager::~KernelManager() = default;

ProgramId KernelManager::build_program(std::string_view source_path, const BuildOptions& options) {
    return impl_->build(source_path,
                        expand_kernel_includes(kernel_source(source_path), source_path), options);
}

ProgramId KernelManager::build_program_from_source(std::string_view name, std::string_view source,
                                                   const BuildOptions& options) {
    return impl_->build(name, expand_kernel_includes(source, name), options);
}

std::size_t KernelManager::cached_program_count() const {
    return impl_->programs.size();
}
std::size_t KernelManager::program_cache_hits() const {
    return impl_->cache_hits;
}

KernelId KernelManager::create_kernel(ProgramId program_id, std::string_view kernel_name) {
    auto& program = impl_->program(program_id);
    cl::Kernel kernel;
    try {
        kernel = cl::Kernel(program.program, std::string(kernel_name).c_str());
    } catch (const cl::Error& error) {
        std::string available;
        try {
            available = program.program.getInfo<CL_PROGRAM_KERNEL_NAMES>();
        } catch (const cl::Error&) {
        }
        throw Error("creating kernel '" + std::string(kernel_name) + "' from program '" +
                    program.name + "' failed: " + error.what() + " returned " +
                    cl_error_name(error.err()) + "; the program defines: " + available);
    }
    const auto id = static_cast<std::uint32_t>(impl_->kernels.size());
    impl_->kernels.push_back({std::string(kernel_name), std::move(kernel), {}});
    impl_->kernels.back().timing.kernel = std::string(kernel_name);
    return KernelId{id};
}

KernelId KernelManager::create_kernel(std::string_view source_path, std::string_view kernel_name,
                                      const BuildOptions& options) {
    return create_kernel(build_program(source_path, options), kernel_name);
}

const std::string& KernelManager::kernel_name(KernelId kernel) const {
    return impl_->kernel(kernel).name;
}

void KernelManager::set_arg(KernelId kernel, unsigned index, BufferId buffer) {
    auto& k = impl_->kernel(kernel);
    const auto memory = static_cast<cl_mem>(impl_->buffers.native_handle(buffer));
    const cl_int status = clSetKernelArg(k.kernel(), index, sizeof(cl_mem), &memory);
    if (status != CL_SUCCESS)
        detail::throw_cl_error("clSetKernelArg", status,
                               k.name + " argument " + std::to_string(index) + " = buffer '" +
                                   impl_->buffers.name(buffer) + "'");
}

void KernelManager::set_arg_bytes(KernelId kernel, unsigned index, const void* value,
                                  std::size_t bytes) {
    auto& k = impl_->kernel(kernel);
    const cl_int status = clSetKernelArg(k.kernel(), index, bytes, value);
    if (status != CL_SUCCESS)
        detail::throw_cl_error("clSetKernelArg", status,
                               k.name + " argument " + std::to_string(index) + " (" +
                                   std::to_string(bytes) + " bytes)");
}

void KernelManager::set_local_arg(KernelId kernel, unsigned index, std::size_t bytes) {
    set_arg_bytes(kernel, index, nullptr, bytes);
}

void KernelManager::enqueue(KernelId kernel, const WorkRange& global, const WorkRange& local) {
    auto& k = impl_->kernel(kernel);
    if (global.dimensions == 0)
        throw Error("enqueueing kernel '" + k.name + "': no global size");
    if (local.dimensions != 0 && local.dimensions != global.dimensions)
        throw Error("enqueueing kernel '" + k.name + "': local size has " +
                    std::to_string(local.dimensions) + " dimensions, global size " +
                    std::to_string(global.dimensions));
    cl_event event = nullptr;
    const cl_int status =
        clEnqueueNDRangeKernel(impl_->native.queue(), k.kernel(), global.dimensions, nullptr,
                               global.sizes.data(), local.dimensions ? local.sizes.data() : nullptr,
                               0, nullptr, impl_->profiling ? &event : nullptr);
    if (status != CL_SUCCESS) {
        std::ostringstream context;
        context << k.name << ", global " << global.sizes[0];
        for (unsigned d = 1; d < global.dimensions; ++d)
            context << "x" << global.sizes[d];
        if (local.dimensions) {
            context << ", local " << local.sizes[0];
            for (unsigned d = 1; d < local.dimensions; ++d)
                context << "x" << local.sizes[d];
        }
        detail::throw_cl_error("clEnqueueNDRangeKernel", status, context.str());
    }
    if (impl_->profiling) {
        impl_->pending.push_back({static_cast<std::uint32_t>(kernel), cl::Event(event)});
        if (impl_->pending.size() >= kMaxPendingEvents)
            impl_->collect_pending();
    }
}

void KernelManager::enqueue_elements(KernelId kernel, std::size_t count, std::size_t local) {
    if (count == 0)
        return;
    enqueue(kernel, round_up(count, local), local);
}

std::vector<KernelTiming> KernelManager::timings() {
    impl_->collect_pending();
    std::vector<KernelTiming> result;
    for (const auto& k : impl_->kernels)
        if (k.timing.launches > 0)
            result.push_back(k.timing);
    return result;
}

void KernelManager::reset_timings() {
    impl_->collect_pending();
    for (auto& k : impl_->kernels)
        k.timing = KernelTiming{k.name, 0, 0, 0, 0};
}

}  // namespace viper

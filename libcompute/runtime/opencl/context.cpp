#include "libcompute/runtime/opencl/context.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/detail/cl.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"
#include "libcompute/runtime/opencl/native.hpp"

namespace viper {

namespace {

constexpr const char* kInstallHint =
    "no OpenCL platform found. viper needs an OpenCL driver; on Debian/Ubuntu the CPU driver "
    "PoCL is installed with `apt-get install pocl-opencl-icd ocl-icd-opencl-dev` (or run "
    "./setup.sh deps). Check with `clinfo -l`.";

std::string trimmed(std::string text) {
    // Drivers return strings with trailing NULs or spaces.
    while (!text.empty() &&
           (text.back() == '\0' || std::isspace(static_cast<unsigned char>(text.back()))))
        text.pop_back();
    return text;
}

std::string lowercase(std::string_view text) {
    std::string out(text);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

DeviceKind kind_of(cl_device_type type) {
    if (type & CL_DEVICE_TYPE_GPU)
        return DeviceKind::Gpu;
    if (type & CL_DEVICE_TYPE_CPU)
        return DeviceKind::Cpu;
    if (type & CL_DEVICE_TYPE_ACCELERATOR)
        return DeviceKind::Accelerator;
    return DeviceKind::Other;
}

std::vector<cl::Platform> platforms() {
    std::vector<cl::Platform> found;
    try {
        cl::Platform::get(&found);
    } catch (const cl::Error& error) {
        if (error.err() == CL_PLATFORM_NOT_FOUND_KHR)
            throw Error(kInstallHint);
        detail::throw_cl_error(error.what(), error.err(), "listing OpenCL platforms");
    }
    if (found.empty())
        throw Error(kInstallHint);
    return found;
}

std::vector<cl::Device> devices_of(const cl::Platform& platform) {
    std::vector<cl::Device> found;
    try {
        platform.getDevices(CL_DEVICE_TYPE_ALL, &found);
    } catch (const cl::Error& error) {
        if (error.err() != CL_DEVICE_NOT_FOUND)
            throw;  // a platform without devices is fine
    }
    return found;
}

DeviceInfo info_of(const cl::Platform& platform, const cl::Device& device,
                   std::size_t platform_index, std::size_t device_index) {
    DeviceInfo info;
    info.platform_index = platform_index;
    info.device_index = device_index;
    info.platform_name = trimmed(platform.getInfo<CL_PLATFORM_NAME>());
    info.platform_version = trimmed(platform.getInfo<CL_PLATFORM_VERSION>());
    info.name = trimmed(device.getInfo<CL_DEVICE_NAME>());
    info.vendor = trimmed(device.getInfo<CL_DEVICE_VENDOR>());
    info.version = trimmed(device.getInfo<CL_DEVICE_VERSION>());
    info.driver_version = trimmed(device.getInfo<CL_DRIVER_VERSION>());
    info.opencl_c_version = trimmed(device.getInfo<CL_DEVICE_OPENCL_C_VERSION>());
    info.kind = kind_of(device.getInfo<CL_DEVICE_TYPE>());
    info.compute_units = device.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>();
    info.max_clock_mhz = device.getInfo<CL_DEVICE_MAX_CLOCK_FREQUENCY>();
    info.max_work_group_size = device.getInfo<CL_DEVICE_MAX_WORK_GROUP_SIZE>();
    info.global_memory_bytes = device.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
    info.max_allocation_bytes = device.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
    info.local_memory_bytes = device.getInfo<CL_DEVICE_LOCAL_MEM_SIZE>();
    info.preferred_float_vector_width = device.getInfo<CL_DEVICE_PREFERRED_VECTOR_WIDTH_FLOAT>();
    info.extensions = trimmed(device.getInfo<CL_DEVICE_EXTENSIONS>());
    info.supports_fp64 = info.extensions.find("cl_khr_fp64") != std::string::npos;
    info.profiling_supported =
        (device.getInfo<CL_DEVICE_QUEUE_PROPERTIES>() & CL_QUEUE_PROFILING_ENABLE) != 0;
    return info;
}

struct Candidate {
    DeviceInfo info;
    cl::Platform platform;
    cl::Device device;
};

std::vector<Candidate> all_candidates() {
    return detail::cl_guard("enumerating OpenCL devices", [] {
        std::vector<Candidate> candidates;
        const auto found_platforms = platforms();
        for (std::size_t p = 0; p < found_platforms.size(); ++p) {
            const auto found_devices = devices_of(found_platforms[p]);
            for (std::size_t d = 0; d < found_devices.size(); ++d) {
                candidates.push_back({info_of(found_platforms[p], found_devices[d], p, d),
                                      found_platforms[p], found_devices[d]});
            }
        }
        if (candidates.empty())
            throw Error(kInstallHint);
        return candidates;
    });
}

std::optional<std::size_t> parse_index(std::string_view text) {
    std::size_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || text.empty())
        return {};
    return value;
}

std::string device_list(const std::vector<Candidate>& candidates) {
    std::ostringstream out;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const auto& info = candidates[i].info;
        out << "\n  " << i << " (" << info.platform_index << ":" << info.device_index << ") "
            << info.platform_name << " / " << info.name << " [" << to_string(info.kind) << "]";
    }
    return out.str();
}

const Candidate& choose(const std::vector<Candidate>& candidates, std::string_view selector) {
    auto first_of_kind = [&](DeviceKind kind) -> const Candidate* {
        for (const auto& candidate : candidates)
            if (candidate.info.kind == kind)
                return &candidate;
        return nullptr;
    };
    auto fail = [&](const std::string& why) -> const Candidate& {
        throw Error("device selector '" + std::string(selector) + "': " + why +
                    ". Devices:" + device_list(candidates));
    };
    if (selector.empty()) {
        if (const auto* gpu = first_of_kind(DeviceKind::Gpu))
            return *gpu;
        if (const auto* cpu = first_of_kind(DeviceKind::Cpu))
            return *cpu;
        return candidates.front();
    }
    const auto lowered = lowercase(selector);
    if (lowered == "gpu" || lowered == "cpu") {
        const auto* found = first_of_kind(lowered == "gpu" ? DeviceKind::Gpu : DeviceKind::Cpu);
        return found ? *found : fail("no " + lowered + " device");
    }
    if (const auto colon = selector.find(':'); colon != std::string_view::npos) {
        const auto platform = parse_index(selector.substr(0, colon));
        const auto device = parse_index(selector.substr(colon + 1));
        if (platform && device) {
            for (const auto& candidate : candidates)
                if (candidate.info.platform_index == *platform &&
                    candidate.info.device_index == *device)
                    return candidate;
            return fail("no device " + std::to_string(*device) + " on platform " +
                        std::to_string(*platform));
        }
    }
    if (const auto index = parse_index(selector)) {
        if (*index < candidates.size())
            return candidates[*index];
        return fail("index out of range");
    }
    for (const auto& candidate : candidates) {
        const auto haystack = lowercase(candidate.info.platform_name + " / " + candidate.info.name);
        if (haystack.find(lowered) != std::string::npos)
            return candidate;
    }
    return fail("no device name contains it");
}

std::string effective_selector(std::string_view selector) {
    if (!selector.empty())
        return std::string(selector);
    if (const char* from_environment = std::getenv("VIPER_DEVICE"))
        return from_environment;
    return {};
}

}  // namespace

std::string_view to_string(DeviceKind kind) {
    switch (kind) {
        case DeviceKind::Gpu:
            return "GPU";
        case DeviceKind::Cpu:
            return "CPU";
        case DeviceKind::Accelerator:
            return "accelerator";
        case DeviceKind::Other:
            break;
    }
    return "other";
}

std::vector<DeviceInfo> list_devices() {
    std::vector<DeviceInfo> infos;
    for (auto& candidate : all_candidates())
        infos.push_back(std::move(candidate.info));
    return infos;
}

DeviceInfo select_device(std::string_view selector) {
    const auto candidates = all_candidates();
    return choose(candidates, effective_selector(selector)).info;
}

std::string describe(const DeviceInfo& device) {
    std::ostringstream out;
    out << device.name << " [" << to_string(device.kind) << ", platform " << device.platform_index
        << ":" << device.device_index << " " << device.platform_name << "]\n"
        << "  version          " << device.version << " (" << device.opencl_c_version << ")\n"
        << "  driver           " << device.driver_version << "\n"
        << "  compute units    " << device.compute_units << " @ " << device.max_clock_mhz
        << " MHz\n"
        << "  work-group max   " << device.max_work_group_size << "\n"
        << "  global memory    " << (device.global_memory_bytes >> 20) << " MiB (max allocation "
        << (device.max_allocation_bytes >> 20) << " MiB)\n"
        << "  local memory     " << (device.local_memory_bytes >> 10) << " KiB\n"
        << "  float vector     " << device.preferred_float_vector_width << " preferred\n"
        << "  fp64             " << (device.supports_fp64 ? "yes" : "no") << "\n";
    return out.str();
}

ComputeContext::ComputeContext(const ContextOptions& options) : profiling_(options.profiling) {
    const auto candidates = all_candidates();
    const auto& chosen = choose(candidates, effective_selector(options.device));
    device_ = chosen.info;
    native_ = std::make_unique<Native>();
    detail::cl_guard("creating the OpenCL context on " + device_.name, [&] {
        native_->platform = chosen.platform;
        native_->device = chosen.device;
        native_->context = cl::Context(chosen.device);
        const cl_command_queue_properties properties =
            (profiling_ && device_.profiling_supported) ? CL_QUEUE_PROFILING_ENABLE : 0;
        native_->queue = cl::CommandQueue(native_->context, chosen.device, properties);
    });
    profiling_ = profiling_ && device_.profiling_supported;
    buffers_ = std::make_unique<BufferManager>(*native_, device_);
    kernels_ = std::make_unique<KernelManager>(*native_, device_, profiling_, *buffers_);
}

ComputeContext::~ComputeContext() {
    // Drain the queue so no kernel still uses a buffer when the managers release it.
    try {
        if (native_)
            native_->queue.finish();
    } catch (...) {
    }
    kernels_.reset();
    buffers_.reset();
}

const DeviceInfo& ComputeContext::device() const {
    return device_;
}
bool ComputeContext::profiling() const {
    return profiling_;
}
BufferManager& ComputeContext::buffers() {
    return *buffers_;
}
KernelManager& ComputeContext::kernels() {
    return *kernels_;
}
ComputeContext::Native& ComputeContext::native() {
    return *native_;
}

void ComputeContext::flush() {
    detail::cl_guard("flushing the queue", [&] { native_->queue.flush(); });
}

void ComputeContext::finish() {
    detail::cl_guard("finishing the queue", [&] { native_->queue.finish(); });
}

}  // namespace viper

// context.hpp — the OpenCL context: device choice, device facts, and the managers (thesis §2.2).
//
// A ComputeContext owns one OpenCL context and one in-order command queue on one device, plus
// the BufferManager and KernelManager that modules use through ids. Construction does
// everything needed to use OpenCL; destruction releases it. No cl:: type appears here.
//
//   viper::ComputeContext context({.device = "pocl"});
//   auto& buffers = context.buffers();
//   auto& kernels = context.kernels();
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace viper {

class BufferManager;
class KernelManager;

enum class DeviceKind { Gpu, Cpu, Accelerator, Other };
std::string_view to_string(DeviceKind kind);

// Facts about one OpenCL device, as reported by the driver.
struct DeviceInfo {
    std::size_t platform_index = 0;
    std::size_t device_index = 0;  // within its platform
    std::string platform_name;
    std::string platform_version;
    std::string name;
    std::string vendor;
    std::string version;  // "OpenCL 3.0 PoCL ..."
    std::string driver_version;
    std::string opencl_c_version;  // "OpenCL C 1.2 ..."
    DeviceKind kind = DeviceKind::Other;
    std::uint32_t compute_units = 0;
    std::uint32_t max_clock_mhz = 0;
    std::size_t max_work_group_size = 0;
    std::uint64_t global_memory_bytes = 0;
    std::uint64_t max_allocation_bytes = 0;
    std::uint64_t local_memory_bytes = 0;
    std::uint32_t preferred_float_vector_width = 0;
    bool supports_fp64 = false;
    bool profiling_supported = true;
    std::string extensions;
};

// Every device of every platform. Throws viper::Error explaining how to install PoCL when no
// OpenCL platform is present.
std::vector<DeviceInfo> list_devices();

// Chooses a device. `selector` (else the VIPER_DEVICE environment variable, else empty) is
//   ""            the first GPU, else the first CPU device, else the first device
//   "gpu"/"cpu"   the first device of that kind
//   "P:D"         device D of platform P
//   "N"           the N-th device in list_devices() order
//   anything else a case-insensitive substring of "platform name / device name"
// An unmatched selector throws viper::Error listing the devices there are.
DeviceInfo select_device(std::string_view selector = {});

// A multi-line human-readable report of one device (used by `viper info`).
std::string describe(const DeviceInfo& device);

struct ContextOptions {
    std::string device;      // a selector as for select_device()
    bool profiling = false;  // record kernel times (KernelManager::timings())
};

class ComputeContext {
  public:
    explicit ComputeContext(const ContextOptions& options = {});
    ~ComputeContext();
    ComputeContext(const ComputeContext&) = delete;
    ComputeContext& operator=(const ComputeContext&) = delete;

    const DeviceInfo& device() const;
    bool profiling() const;

    BufferManager& buffers();
    KernelManager& kernels();

    void flush();   // submit queued work
    void finish();  // wait until all queued work is done

    // The OpenCL objects, for code that must call OpenCL directly (see opencl/native.hpp).
    struct Native;
    Native& native();

  private:
    std::unique_ptr<Native> native_;
    DeviceInfo device_;
    bool profiling_ = false;
    std::unique_ptr<BufferManager> buffers_;
    std::unique_ptr<KernelManager> kernels_;
};

}  // namespace viper

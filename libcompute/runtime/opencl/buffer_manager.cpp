#include "libcompute/runtime/opencl/buffer_manager.hpp"

#include <algorithm>
#include <bit>
#include <unordered_map>

#include "libcompute/runtime/opencl/detail/cl.hpp"
#include "libcompute/runtime/opencl/native.hpp"

namespace viper {

namespace {

// OpenCL forbids zero-sized buffers; empty attributes still get a (tiny) buffer so kernels can
// take them as arguments.
constexpr std::size_t kMinimumAllocation = 16;

std::string mib(std::uint64_t bytes) {
    constexpr std::uint64_t kMiB = std::uint64_t{1} << 20;
    const auto tenths = bytes * 10 / kMiB;
    return std::to_string(tenths / 10) + "." + std::to_string(tenths % 10) + " MiB";
}

cl_mem_flags flags_of(BufferAccess access) {
    switch (access) {
        case BufferAccess::ReadOnly:
            return CL_MEM_READ_ONLY;
        case BufferAccess::WriteOnly:
            return CL_MEM_WRITE_ONLY;
        case BufferAccess::ReadWrite:
            break;
    }
    return CL_MEM_READ_WRITE;
}

}  // namespace

struct BufferManager::Impl {
    struct Entry {
        std::string name;
        std::size_t bytes = 0;
        BufferAccess access = BufferAccess::ReadWrite;
        cl::Buffer buffer;
    };

    ComputeContext::Native& native;
    DeviceInfo device;
    std::unordered_map<std::uint32_t, Entry> entries;
    std::uint32_t next_id = 0;
    std::size_t allocated = 0;
    TransferCounters counters;

    Entry& entry(BufferId id) {
        const auto found = entries.find(static_cast<std::uint32_t>(id));
        if (found == entries.end())
            throw Error("buffer id " + std::to_string(static_cast<std::uint32_t>(id)) +
                        " does not exist (destroyed or never created)");
        return found->second;
    }

    cl::Buffer allocate(const std::string& name, std::size_t bytes, BufferAccess access) {
        auto failure = [&](const std::string& why) {
            return Error("allocating buffer '" + name + "' of " + std::to_string(bytes) +
                         " bytes (" + mib(bytes) + ") failed: " + why + "; device '" + device.name +
                         "' allows " + mib(device.max_allocation_bytes) + " per buffer and has " +
                         mib(device.global_memory_bytes) + " global memory, of which viper holds " +
                         mib(allocated));
        };
        if (bytes > device.max_allocation_bytes)
            throw failure("larger than the device allows");
        try {
            return cl::Buffer(native.context, flags_of(access),
                              std::max(bytes, kMinimumAllocation));
        } catch (const cl::Error& error) {
            throw failure(std::string(error.what()) + " returned " + cl_error_name(error.err()));
        }
    }

    void check_range(const Entry& e, std::size_t offset, std::size_t bytes,
                     const char* what) const {
        if (offset > e.bytes || bytes > e.bytes - offset)
            throw Error(std::string(what) + " buffer '" + e.name + "': byte range [" +
                        std::to_string(offset) + ", " + std::to_string(offset + bytes) +
                        ") exceeds its size " + std::to_string(e.bytes));
    }
};

BufferManager::BufferManager(ComputeContext::Native& native, const DeviceInfo& device)
    : impl_(std::make_unique<Impl>(Impl{native, device, {}, 0, 0, {}})) {}

BufferManager::~BufferManager() = default;

BufferId BufferManager::create(std::string name, std::size_t bytes, BufferAccess access) {
    auto buffer = impl_->allocate(name, bytes, access);
    const auto id = impl_->next_id++;
    impl_->entries.emplace(id, Impl::Entry{std::move(name), bytes, access, std::move(buffer)});
    impl_->allocated += bytes;
    return BufferId{id};
}

void BufferManager::resize(BufferId id, std::size_t bytes, bool preserve) {
    auto& e = impl_->entry(id);
    if (bytes == e.bytes)
        return;
    auto replacement = impl_->allocate(e.name, bytes, e.access);
    const auto kept = std::min(bytes, e.bytes);
    if (preserve && kept > 0) {
        detail::cl_guard("resizing buffer '" + e.name + "'", [&] {
            impl_->native.queue.enqueueCopyBuffer(e.buffer, replacement, 0, 0, kept);
            impl_->native.queue.finish();
        });
    }
    impl_->allocated = impl_->allocated - e.bytes + bytes;
    e.buffer = std::move(replacement);
    e.bytes = bytes;
}

void BufferManager::destroy(BufferId id) {
    auto& e = impl_->entry(id);
    // Kernels still queued may use the buffer: OpenCL keeps it alive until they finish.
    impl_->allocated -= e.bytes;
    impl_->entries.erase(static_cast<std::uint32_t>(id));
}

bool BufferManager::exists(BufferId id) const {
    return impl_->entries.contains(static_cast<std::uint32_t>(id));
}
std::size_t BufferManager::size(BufferId id) const {
    return impl_->entry(id).bytes;
}
const std::string& BufferManager::name(BufferId id) const {
    return impl_->entry(id).name;
}
std::size_t BufferManager::allocated_bytes() const {
    return impl_->allocated;
}
std::size_t BufferManager::buffer_count() const {
    return impl_->entries.size();
}

void BufferManager::write(BufferId id, std::size_t offset, const void* data, std::size_t bytes) {
    auto& e = impl_->entry(id);
    impl_->check_range(e, offset, bytes, "writing");
    if (bytes == 0)
        return;
    detail::cl_guard("writing buffer '" + e.name + "'", [&] {
        impl_->native.queue.enqueueWriteBuffer(e.buffer, CL_TRUE, offset, bytes, data);
    });
    impl_->counters.bytes_written += bytes;
    ++impl_->counters.write_calls;
}

void BufferManager::read(BufferId id, std::size_t offset, void* data, std::size_t bytes) const {
    auto& e = impl_->entry(id);
    impl_->check_range(e, offset, bytes, "reading");
    if (bytes == 0)
        return;
    detail::cl_guard("reading buffer '" + e.name + "'", [&] {
        impl_->native.queue.enqueueReadBuffer(e.buffer, CL_TRUE, offset, bytes, data);
    });
    impl_->counters.bytes_read += bytes;
    ++impl_->counters.read_calls;
}

void BufferManager::copy(BufferId source, BufferId destination, std::size_t source_offset,
                         std::size_t destination_offset, std::size_t bytes) {
    auto& from = impl_->entry(source);
    auto& to = impl_->entry(destination);
    impl_->check_range(from, source_offset, bytes, "copying from");
    impl_->check_range(to, destination_offset, bytes, "copying to");
    if (bytes == 0)
        return;
    detail::cl_guard("copying buffer '" + from.name + "' to '" + to.name + "'", [&] {
        impl_->native.queue.enqueueCopyBuffer(from.buffer, to.buffer, source_offset,
                                              destination_offset, bytes);
    });
}

void BufferManager::fill(BufferId id, const void* pattern, std::size_t pattern_bytes,
                         std::size_t offset, std::size_t bytes) {
    auto& e = impl_->entry(id);
    impl_->check_range(e, offset, bytes, "filling");
    if (!std::has_single_bit(pattern_bytes) || pattern_bytes > 128 || offset % pattern_bytes ||
        bytes % pattern_bytes)
        throw Error(
            "filling buffer '" + e.name +
            "': the pattern must be 1, 2, 4, ..., 128 bytes and divide offset and size (pattern " +
            std::to_string(pattern_bytes) + ", offset " + std::to_string(offset) + ", size " +
            std::to_string(bytes) + ")");
    if (bytes == 0)
        return;
    detail::cl_guard("filling buffer '" + e.name + "'", [&] {
        const cl_int status =
            clEnqueueFillBuffer(impl_->native.queue(), e.buffer(), pattern, pattern_bytes, offset,
                                bytes, 0, nullptr, nullptr);
        if (status != CL_SUCCESS)
            detail::throw_cl_error("clEnqueueFillBuffer", status, e.name);
        impl_->native.queue.finish();
    });
}

BufferManager::Mapping BufferManager::map(BufferId id, std::size_t offset, std::size_t bytes,
                                          MapMode mode) {
    auto& e = impl_->entry(id);
    impl_->check_range(e, offset, bytes, "mapping");
    const cl_map_flags flags = mode == MapMode::Read    ? CL_MAP_READ
                               : mode == MapMode::Write ? CL_MAP_WRITE
                                                        : CL_MAP_READ | CL_MAP_WRITE;
    void* pointer = detail::cl_guard("mapping buffer '" + e.name + "'", [&] {
        return impl_->native.queue.enqueueMapBuffer(e.buffer, CL_TRUE, flags, offset,
                                                    std::max<std::size_t>(bytes, 1));
    });
    return Mapping(this, id, {static_cast<std::byte*>(pointer), bytes});
}

void BufferManager::unmap(BufferId id, void* pointer) {
    auto& e = impl_->entry(id);
    detail::cl_guard("unmapping buffer '" + e.name + "'", [&] {
        impl_->native.queue.enqueueUnmapMemObject(e.buffer, pointer);
        impl_->native.queue.finish();
    });
}

const TransferCounters& BufferManager::transfers() const {
    return impl_->counters;
}
void BufferManager::reset_transfer_counters() {
    impl_->counters = {};
}

void* BufferManager::native_handle(BufferId id) const {
    return impl_->entry(id).buffer();
}

BufferManager::Mapping::Mapping(BufferManager* owner, BufferId id, std::span<std::byte> bytes)
    : owner_(owner), id_(id), bytes_(bytes) {}

BufferManager::Mapping::Mapping(Mapping&& other) noexcept
    : owner_(std::exchange(other.owner_, nullptr)), id_(other.id_), bytes_(other.bytes_) {}

BufferManager::Mapping::~Mapping() {
    if (!owner_)
        return;
    try {
        owner_->unmap(id_, bytes_.data());
    } catch (...) {
        // A failed unmap in a destructor cannot be reported; the buffer stays mapped.
    }
}

}  // namespace viper

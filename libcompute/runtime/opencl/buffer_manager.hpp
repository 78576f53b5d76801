// buffer_manager.hpp — device buffers addressed by id (thesis §2.2).
//
// Create, resize and destroy buffers by id with a debug name; typed and raw read, write, copy,
// fill and map; byte accounting of what is allocated and what was transferred. All transfers
// (reads and writes) are blocking on the context's in-order queue, so host memory may be
// reused on return.
// Allocation failures name the buffer, the requested size and the device limits. Fills are
// enqueued without waiting (later commands on the in-order queue see them).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "libcompute/runtime/ids.hpp"
#include "libcompute/runtime/opencl/context.hpp"

namespace viper {

enum class BufferAccess { ReadWrite, ReadOnly, WriteOnly };  // as seen by kernels
enum class MapMode { Read, Write, ReadWrite };

// Transfer totals since construction (or reset_transfer_counters()).
struct TransferCounters {
    std::uint64_t bytes_written = 0;  // host -> device
    std::uint64_t bytes_read = 0;     // device -> host
    std::uint64_t write_calls = 0;
    std::uint64_t read_calls = 0;
};

class BufferManager {
  public:
    BufferManager(ComputeContext::Native& native, const DeviceInfo& device);
    ~BufferManager();
    BufferManager(const BufferManager&) = delete;
    BufferManager& operator=(const BufferManager&) = delete;

    BufferId create(std::string name, std::size_t bytes,
                    BufferAccess access = BufferAccess::ReadWrite);
    // Grows or shrinks; with preserve, the first min(old, new) bytes are kept (device-side copy).
    void resize(BufferId id, std::size_t bytes, bool preserve = true);
    void destroy(BufferId id);

    bool exists(BufferId id) const;
    std::size_t size(BufferId id) const;
    const std::string& name(BufferId id) const;
    std::size_t allocated_bytes() const;  // sum over live buffers
    std::size_t buffer_count() const;

    // Raw bytes; offsets and sizes in bytes, checked against the buffer size.
    void write(BufferId id, std::size_t offset, const void* data, std::size_t bytes);
    void read(BufferId id, std::size_t offset, void* data, std::size_t bytes) const;
    void copy(BufferId source, BufferId destination, std::size_t source_offset,
              std::size_t destination_offset, std::size_t bytes);
    // Repeats `pattern` (1, 2, 4, ..., 128 bytes) over [offset, offset + bytes).
    void fill(BufferId id, const void* pattern, std::size_t pattern_bytes, std::size_t offset,
              std::size_t bytes);

    // Typed helpers: element offsets are in units of T.
    template <class T>
    void write(BufferId id, std::span<const T> values, std::size_t first_element = 0);
    template <class T>
    void read(BufferId id, std::span<T> out, std::size_t first_element = 0) const;
    template <class T>
    std::vector<T> read_all(BufferId id) const;
    template <class T>
    void fill(BufferId id, const T& value);

    // A mapped host view of a buffer range; unmapped when destroyed.
    class Mapping {
      public:
        Mapping(Mapping&& other) noexcept;
        Mapping& operator=(Mapping&&) = delete;
        ~Mapping();
        std::span<std::byte> bytes() const { return bytes_; }
        template <class T>
        std::span<T> as() const {
            return {reinterpret_cast<T*>(bytes_.data()), bytes_.size() / sizeof(T)};
        }

      private:
        friend class BufferManager;
        Mapping(BufferManager* owner, BufferId id, std::span<std::byte> bytes);
        BufferManager* owner_;
        BufferId id_;
        std::span<std::byte> bytes_;
    };
    Mapping map(BufferId id, std::size_t offset, std::size_t bytes, MapMode mode);

    const TransferCounters& transfers() const;
    void reset_transfer_counters();

    // For KernelManager::set_arg: the native cl_mem of a buffer.
    void* native_handle(BufferId id) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    void unmap(BufferId id, void* pointer);
};

template <class T>
void BufferManager::write(BufferId id, std::span<const T> values, std::size_t first_element) {
    static_assert(std::is_trivially_copyable_v<T>);
    write(id, first_element * sizeof(T), values.data(), values.size_bytes());
}

template <class T>
void BufferManager::read(BufferId id, std::span<T> out, std::size_t first_element) const {
    static_assert(std::is_trivially_copyable_v<T>);
    read(id, first_element * sizeof(T), out.data(), out.size_bytes());
}

template <class T>
std::vector<T> BufferManager::read_all(BufferId id) const {
    std::vector<T> out(size(id) / sizeof(T));
    read(id, std::span<T>(out));
    return out;
}

template <class T>
void BufferManager::fill(BufferId id, const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    fill(id, &value, sizeof(T), 0, size(id) / sizeof(T) * sizeof(T));
}

}  // namespace viper

// device_sync.hpp — mirrors data-set attributes in device buffers (thesis §3.1).
//
//   for each attribute type in any data set
//     if any attribute of that type requires a buffer
//       find the maximum size required, create one buffer, register it at all those attributes
//
// An "attribute type" is (object type, group name, attribute name), so two sphere groups of one
// data set never share a buffer while the same group in several data sets does (only the
// active set is on the device at a time; switching marks it all dirty). Parameters that need a
// buffer are mirrored the same way under ("parameters", name).
//
// push_dirty uploads only each attribute's dirty element range, then clears it; pull reads
// device data back on demand. Both lock the attribute while they copy.
#pragma once

#include <cstddef>

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"

namespace viper {

enum class BufferRole { Simulation, Visualization };

struct SyncStats {
    std::size_t bytes = 0;      // bytes transferred
    std::size_t transfers = 0;  // buffer reads or writes issued
};

// Creates (or grows) one buffer per attribute type that needs a `role` buffer and registers its
// id on every such attribute of every data set. Safe to call again after groups were added.
void allocate_device_buffers(DataSets& data_sets, BufferManager& buffers, BufferRole role);

// Uploads the dirty range of every attribute of `data_set` that has a `role` buffer, growing a
// buffer (and then uploading all of the attribute) when the attribute outgrew it.
SyncStats push_dirty(DataSet& data_set, BufferManager& buffers, BufferRole role);

// Reads an attribute's elements [first, first + count) (default: all) back from its buffer.
SyncStats pull(Attribute& attribute, BufferManager& buffers, BufferRole role, std::size_t first = 0,
               std::size_t count = SIZE_MAX);
// Reads every attribute of the data set that has a `role` buffer.
SyncStats pull_all(DataSet& data_set, BufferManager& buffers, BufferRole role);

// Destroys the buffers and resets the ids to kNoBuffer on every data set.
void release_device_buffers(DataSets& data_sets, BufferManager& buffers, BufferRole role);

}  // namespace viper

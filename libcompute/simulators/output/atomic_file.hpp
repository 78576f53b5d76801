// atomic_file.hpp — replace a file so that it is either the old or the complete new version.
//
// The content goes to a temporary file beside the target ("<name>.tmp-<pid>"), which is then
// renamed over the target: readers and crashes never see a partial file, and an existing file
// survives any failure (full disk, bad permissions). With Durability::Sync the data and the
// directory entry are also flushed to the disk (fsync) before returning, so a checkpoint
// survives a power cut; frames skip that cost.
#pragma once

#include <filesystem>
#include <span>
#include <string_view>

namespace viper::output {

enum class Durability { Rename, Sync };

// Throws Error naming `path` and the system's reason on failure; the target is then unchanged.
void write_file_atomically(const std::filesystem::path& path, std::span<const std::byte> bytes,
                           Durability durability = Durability::Rename);
void write_file_atomically(const std::filesystem::path& path, std::string_view text,
                           Durability durability = Durability::Rename);

}  // namespace viper::output

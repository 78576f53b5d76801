// ids.hpp — small ids by which buffers and kernels are addressed (thesis §2.2).
//
// Modules keep ids, never OpenCL objects, so the data model stays free of cl:: types.
#pragma once

#include <cstdint>

namespace viper {

enum class BufferId : std::uint32_t {};
enum class KernelId : std::uint32_t {};
enum class ProgramId : std::uint32_t {};

inline constexpr BufferId kNoBuffer{UINT32_MAX};

}  // namespace viper

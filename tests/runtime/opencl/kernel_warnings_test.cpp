// Specification: every OpenCL program the library builds compiles without a single warning on
// the test device, with the defines its driver passes (each variant), so that no warning can
// come back unnoticed: the builds here add -Werror, and a warning fails them with its log. Every
// embedded .cl file is a program of the table below, so a new one cannot be forgotten.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "broadphase/projected_grid.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"
#include "libcompute/runtime/opencl/kernel_sources.hpp"
#include "support/test_context.hpp"

namespace viper {
namespace {

using ::testing::HasSubstr;

struct Program {
    std::string path;
    std::vector<std::pair<std::string, std::string>> defines;
};

std::string describe(const Program& program) {
    std::string text = program.path;
    for (const auto& [name, value] : program.defines)
        text.append(" -D").append(name).append("=").append(value);
    return text;
}

// The programs and defines of every build_program call: broadphase/*.cpp,
// libcompute/runtime/opencl/self_check.cpp, libcompute/simulators/{dem,sph,labsphere}/*.cpp,
// integrators/velocity_verlet.cpp, and the test-only check programs.
std::vector<Program> library_programs() {
    std::vector<Program> programs = {
        {"broadphase/binning.cl", {}},
        {"broadphase/hash_grid.cl", {}},
        {"broadphase/neighbour_lists.cl", {}},
        {"broadphase/projected_grid.cl",
         {{"PG_GROUP_WORDS", std::to_string(ProjectedGrid::kGroupWords) + "u"}}},
        {"broadphase/radix_sort.cl", {}},
        {"broadphase/skin.cl", {}},
        {"broadphase/uniform_grid.cl", {}},
        {"common/self_check.cl", {}},
        {"dem/dem.cl", {}},
        {"integrators/velocity_verlet.cl", {}},
        {"labsphere/labsphere.cl", {}},
        {"sph/smoothing_kernels_check.cl", {}},
        {"sph/sph.cl", {}},
    };
    // The fast programs at both widths (DemFastStep, SphFastStep), SPH with and without the
    // compensated pair distances.
    for (const char* width : {"8", "16"}) {
        programs.push_back({"dem/dem_fast_step.cl", {{"VW", width}}});
        for (const char* compensated : {"0", "1"})
            programs.push_back(
                {"sph/sph_fast_step.cl", {{"VW", width}, {"COMPENSATED_PAIRS", compensated}}});
    }
    return programs;
}

BuildOptions with_werror(const Program& program) {
    BuildOptions options;
    options.defines = program.defines;
    options.extra = "-Werror";
    return options;
}

TEST(KernelWarnings, EveryProgramBuildsWithoutWarnings) {
    auto& kernels = testing::test_context().kernels();
    for (const Program& program : library_programs()) {
        try {
            kernels.build_program(program.path, with_werror(program));
        } catch (const Error& error) {
            ADD_FAILURE() << describe(program) << " has warnings:\n" << error.what();
        }
    }
}

TEST(KernelWarnings, EveryEmbeddedProgramIsInTheTable) {
    std::set<std::string> listed;
    for (const Program& program : library_programs())
        listed.insert(program.path);
    for (const KernelSource& source : kernel_sources()) {
        if (!source.path.ends_with(".cl"))
            continue;
        EXPECT_TRUE(listed.contains(std::string(source.path)))
            << source.path << " is embedded but not built here";
    }
}

// tests/CMakeLists.txt reruns this suite with PoCL's kernel libraries for narrower x86 targets
// (POCL_KERNELLIB_NAME=sse2: no AVX, where an 8-lane vector through a call warns; avx), naming
// the device each must give in VIPER_EXPECTED_DEVICE, so that a PoCL which ignored the variant
// could not pass for it (docs/building.md, "Other CPU targets").
TEST(KernelWarnings, RunsOnTheExpectedDevice) {
    const char* expected = std::getenv("VIPER_EXPECTED_DEVICE");
    if (expected == nullptr)
        GTEST_SKIP() << "VIPER_EXPECTED_DEVICE is not set (only the CPU-target variants set it)";
    EXPECT_THAT(testing::test_context().device().name, HasSubstr(expected));
}

// The check itself: -Werror reaches the device compiler, so a warning fails the build.
TEST(KernelWarnings, AWarningFailsTheBuild) {
    auto& kernels = testing::test_context().kernels();
    constexpr std::string_view source = R"(
#warning "a warning the build must not accept"
__kernel void copy(__global const float* in, __global float* out) {
    out[get_global_id(0)] = in[get_global_id(0)];
}
)";
    EXPECT_NO_THROW(kernels.build_program_from_source("warning.cl", source));
    try {
        kernels.build_program_from_source("warning.cl", source, with_werror({"warning.cl", {}}));
        ADD_FAILURE() << "a program with a warning built with -Werror";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), HasSubstr("a warning the build must not accept"));
    }
}

}  // namespace
}  // namespace viper

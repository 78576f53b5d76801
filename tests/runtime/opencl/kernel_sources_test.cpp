// Specification: kernel sources are embedded at build time and their #includes resolve against
// the embedded set, with #line markers so compiler messages name the original file and line.
#include "libcompute/runtime/opencl/kernel_sources.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "libcompute/runtime/error.hpp"

namespace viper {
namespace {

using ::testing::HasSubstr;

TEST(KernelSources, EmbedsEveryKernelFileUnderItsPathRelativeToKernels) {
    EXPECT_THAT(std::string(kernel_source("common/self_check.cl")),
                HasSubstr("__kernel __attribute__((reqd_work_group_size"));
    EXPECT_THAT(std::string(kernel_source("common/viper_shared.h")),
                HasSubstr("typedef struct vp_self_check_params"));
    const auto& all = kernel_sources();
    EXPECT_TRUE(std::is_sorted(all.begin(), all.end(),
                               [](const auto& a, const auto& b) { return a.path < b.path; }));
}

TEST(KernelSources, UnknownPathNamesThePath) {
    try {
        (void)kernel_source("dem/missing.cl");
        FAIL() << "expected an error";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), HasSubstr("dem/missing.cl"));
    }
}

TEST(KernelSources, ExpandsIncludesOnceWithLineMarkers) {
    const std::string text =
        "#include \"common/viper_shared.h\"\n#include \"common/viper_shared.h\"\nkernel body\n";
    const auto expanded = expand_kernel_includes(text, "test.cl");
    EXPECT_THAT(expanded, HasSubstr("#line 1 \"test.cl\""));
    EXPECT_THAT(expanded, HasSubstr("#line 1 \"common/viper_shared.h\""));
    EXPECT_THAT(expanded, HasSubstr("#line 3 \"test.cl\"\nkernel body"));
    // Included once: the header's guard line appears a single time.
    const auto first = expanded.find("typedef struct vp_self_check_params");
    EXPECT_NE(first, std::string::npos);
    EXPECT_EQ(expanded.find("typedef struct vp_self_check_params", first + 1), std::string::npos);
}

TEST(KernelSources, UnknownIncludeNamesTheIncludingFileAndLine) {
    try {
        (void)expand_kernel_includes("// one\n#include \"nope/absent.h\"\n", "caller.cl");
        FAIL() << "expected an error";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), HasSubstr("caller.cl:2"));
        EXPECT_THAT(error.what(), HasSubstr("nope/absent.h"));
    }
}

}  // namespace
}  // namespace viper

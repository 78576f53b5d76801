// Specification: the steering selection ("selected", dem::kSelected) is saved and restored by
// checkpoints, is added with nothing selected to checkpoints written before it existed (reset
// included), and is no column of the frames (the frame formats stay as they were).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/output/checkpoint.hpp"
#include "libcompute/simulators/output/frame_writer.hpp"
#include "output_test_support.hpp"

namespace viper::output {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

DataSets selected_spheres() {
    DataSets sets;
    auto& set = dem::make_dem_data_set(sets.add("pour"), {});
    dem::add_material(set, {});
    for (int i = 0; i < 5; ++i)
        dem::add_sphere(set, dem::Sphere{.position = {double(i), 0, 0}});
    set.capture_initial();
    auto& selected = set.group(dem::kSpheres).attribute(dem::kSelected);
    selected.set(1, 1u);
    selected.set(3, 1u);
    return sets;
}

TEST(SelectionCheckpoint, TheSelectionRoundTrips) {
    const auto sets = selected_spheres();
    const auto restored = deserialize_checkpoint(serialize_checkpoint(sets, {}), "memory");
    const auto& a = restored.data_sets.active().group(dem::kSpheres).attribute(dem::kSelected);
    ASSERT_EQ(a.size(), 5u);
    for (std::size_t i = 0; i < 5; ++i)
        EXPECT_EQ(a.at<std::uint32_t>(i), (i == 1 || i == 3) ? 1u : 0u) << i;
    EXPECT_EQ(a.flags(), BufferFlags::Visualization);
}

TEST(SelectionCheckpoint, AnOlderCheckpointWithoutItLoadsWithNothingSelected) {
    // A sphere group as viper wrote it before steering: no "selected"; 3 objects captured as
    // the initial state, 2 added since.
    DataSets sets;
    auto& set = sets.add("old");
    auto& spheres = set.add_group("spheres", ObjectType::Sphere);
    spheres.add_attribute("position", ElementType::Float3, Float3{});
    spheres.add_attribute("radius", ElementType::Float, 0.5f);
    spheres.add_objects(3);
    auto& walls = set.add_group("walls", ObjectType::Plane);
    walls.add_attribute("normal", ElementType::Float3, Float3{0, 1, 0});
    walls.add_objects(1);
    set.capture_initial();
    spheres.add_objects(2);

    auto restored = deserialize_checkpoint(serialize_checkpoint(sets, {}), "memory");
    auto& loaded = restored.data_sets.active();
    auto& group = loaded.group("spheres");
    ASSERT_TRUE(group.has_attribute(dem::kSelected));
    EXPECT_EQ(group.attribute(dem::kSelected).size(), 5u);
    for (std::size_t i = 0; i < 5; ++i)
        EXPECT_EQ(group.attribute(dem::kSelected).at<std::uint32_t>(i), 0u);
    EXPECT_FALSE(loaded.group("walls").has_attribute(dem::kSelected));  // planes: not objects
    // The reset still works, to the 3 initial objects with nothing selected.
    group.attribute(dem::kSelected).set(4, 1u);
    loaded.reset_to_initial();
    EXPECT_EQ(group.size(), 3u);
    EXPECT_EQ(group.attribute(dem::kSelected).size(), 3u);
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_EQ(group.attribute(dem::kSelected).at<std::uint32_t>(i), 0u);
}

TEST(SelectionFrames, TheSelectionIsNoColumn) {
    test::TemporaryDirectory dir("selection_frames");
    const auto sets = selected_spheres();
    const auto& set = sets.active();
    const auto& spheres = set.group(dem::kSpheres);
    write_vtp(dir / "a.vtp", spheres, {1, 0.5}, /*binary=*/false);
    write_csv(dir / "a.csv", spheres);
    write_extended_xyz(dir / "a.xyz", set, spheres, {1, 0.5});
    write_lammps_dump(dir / "a.dump", set, spheres, {1, 0.5});
    EXPECT_THAT(test::read_text(dir / "a.vtp"), Not(HasSubstr("selected")));
    EXPECT_THAT(test::read_text(dir / "a.vtp"), HasSubstr("Name=\"max_overlap\""));
    EXPECT_THAT(test::read_text(dir / "a.csv"), Not(HasSubstr("selected")));
    EXPECT_THAT(test::read_text(dir / "a.csv"), HasSubstr("max_overlap"));
    EXPECT_THAT(test::read_text(dir / "a.xyz"), Not(HasSubstr("selected")));
    EXPECT_THAT(test::read_text(dir / "a.dump"), Not(HasSubstr("selected")));
}

}  // namespace
}  // namespace viper::output

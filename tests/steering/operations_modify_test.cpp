// Specification: v = v (op) m on parameters, on the selected objects' attributes and material
// attributes (thesis §6.5), summarize materials, print, gravity on/off and remove selected
// (§6.6), each checked completely before anything changes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/labsphere/labsphere_data.hpp"
#include "libcompute/steering/operations.hpp"
#include "operations_support.hpp"

namespace viper::steering {
namespace {

using ::testing::HasSubstr;
using testing::random_dem;
using testing::select_indices;
using testing::selected;

Applied apply(DataSet& set, const Command& command) {
    OperationState state;
    return apply_to_data(set, command, state);
}

template <class F>
void expect_error(F&& f, const std::string& words) {
    try {
        f();
        ADD_FAILURE() << "no error; expected one with: " << words;
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr(words));
    }
}

// Every material attribute of the material of object i, the values the simulation sees.
std::vector<float> effective_material(const DataSet& set, const ObjectGroup& group, std::size_t i) {
    std::vector<float> values;
    const auto m = group.attribute("material").at<std::uint32_t>(i);
    for (const Attribute& a : set.materials().attributes())
        values.push_back(a.at<float>(m));
    return values;
}

std::vector<std::size_t> every_third(std::size_t n) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < n; i += 3)
        out.push_back(i);
    return out;
}

TEST(ModifyParameter, AppliesTheOperationAndNamesTheParameter) {
    DataSets sets;
    auto& set = random_dem(sets, 1, 1);
    const float dt = set.parameters().as<float>("dt");
    auto applied = apply(set, Modify{Target::Parameter, "dt", Op::Mul, {2}});
    EXPECT_EQ(set.parameters().as<float>("dt"), dt * 2);
    EXPECT_EQ(applied.changed_parameters, std::vector<std::string>{"dt"});
    EXPECT_EQ(applied.reply, "dt = " + set.parameters().get("dt").print(0));
    // A view: one component (§6.5, "without any changes").
    applied = apply(set, Modify{Target::Parameter, "gravity.y", Op::Assign, {-3}});
    EXPECT_EQ(set.parameters().as<Float3>("gravity"), (Float3{0, -3, 0}));
    EXPECT_EQ(applied.changed_parameters, std::vector<std::string>{"gravity"});
    // A whole vector for Assign.
    apply(set, Modify{Target::Parameter, "gravity", Op::Assign, {1, 2, 3}});
    EXPECT_EQ(set.parameters().as<Float3>("gravity"), (Float3{1, 2, 3}));
    // Vectors scale by a scalar.
    apply(set, Modify{Target::Parameter, "gravity", Op::Mul, {2}});
    EXPECT_EQ(set.parameters().as<Float3>("gravity"), (Float3{2, 4, 6}));
}

TEST(ModifyParameter, RefusesWhatDoesNotFitAndChangesNothing) {
    DataSets sets;
    auto& set = random_dem(sets, 1, 1);
    const float dt = set.parameters().as<float>("dt");
    expect_error(
        [&] {
            apply(set, Modify{Target::Parameter, "tim_step", Op::Mul, {2}});
        },
        "no parameter 'tim_step' (parameters: boundary_max_speed, boundary_offset, "
        "boundary_offset_low, boundary_response_time, boundary_target, boundary_velocity, "
        "domain_max, domain_min, dt,");
    expect_error(
        [&] {
            apply(set, Modify{Target::Parameter, "dt", Op::Div, {0}});
        },
        "would not be finite");
    expect_error(
        [&] {
            apply(set, Modify{Target::Parameter, "dt", Op::Assign, {1, 2, 3}});
        },
        "give one number");
    expect_error(
        [&] {
            apply(set, Modify{Target::Parameter, "dt", Op::Mul, {INFINITY}});
        },
        "finite");
    expect_error(
        [&] {
            apply(set, Modify{Target::Parameter, "gravity", Op::Add, {1, 2, 3}});
        },
        "give one number, or 3 numbers to set it");
    EXPECT_EQ(set.parameters().as<float>("dt"), dt);
}

TEST(ModifyAttribute, ChangesTheSelectedObjectsOnly) {
    DataSets sets;
    auto& set = random_dem(sets, 100, 2);
    auto& spheres = set.group(dem::kSpheres);
    std::vector<Float3> before;
    for (std::size_t i = 0; i < 100; ++i)
        before.push_back(spheres.attribute("velocity").at<Float3>(i));
    const auto chosen = every_third(100);
    select_indices(spheres, chosen);
    const auto applied = apply(set, Modify{Target::Attribute, "velocity", Op::Mul, {2}});
    EXPECT_EQ(applied.reply, "multiply velocity of 34 spheres");
    for (std::size_t i = 0; i < 100; ++i) {
        const auto v = spheres.attribute("velocity").at<Float3>(i);
        const float k = i % 3 == 0 ? 2.f : 1.f;
        EXPECT_EQ(v, (Float3{before[i].x * k, before[i].y * k, before[i].z * k})) << i;
    }
    // A view: the x component of the selected ones.
    apply(set, Modify{Target::Attribute, "velocity.x", Op::Assign, {7}});
    for (std::size_t i = 0; i < 100; ++i)
        EXPECT_EQ(spheres.attribute("velocity").at<Float3>(i).x == 7.f, i % 3 == 0) << i;
}

TEST(ModifyAttribute, RefusesWithoutSelectionOrAttributeAndChangesNothing) {
    DataSets sets;
    auto& set = random_dem(sets, 10, 3);
    auto& spheres = set.group(dem::kSpheres);
    expect_error(
        [&] {
            apply(set, Modify{Target::Attribute, "radius", Op::Mul, {2}});
        },
        "no objects selected");
    select_indices(spheres, {1, 2});
    expect_error(
        [&] {
            apply(set, Modify{Target::Attribute, "radus", Op::Mul, {2}});
        },
        "no attribute 'radus' on the selected objects (spheres: position,");
    // Material ids must stay valid (4 materials).
    expect_error(
        [&] {
            apply(set, Modify{Target::Attribute, "material", Op::Assign, {4}});
        },
        "would get material 4 but there are 4 materials");
    expect_error(
        [&] {
            apply(set, Modify{Target::Attribute, "material", Op::Assign, {-1}});
        },
        "non-negative integers");
    const auto unselected = spheres.attribute("material").at<std::uint32_t>(0);
    const auto applied = apply(set, Modify{Target::Attribute, "material", Op::Assign, {3}});
    EXPECT_TRUE(applied.materials_changed);
    EXPECT_EQ(spheres.attribute("material").at<std::uint32_t>(1), 3u);
    EXPECT_EQ(spheres.attribute("material").at<std::uint32_t>(2), 3u);
    EXPECT_EQ(spheres.attribute("material").at<std::uint32_t>(0), unselected);
}

// The invariants of §6.5's split: unselected objects (walls included) see exactly their
// materials' values; selected objects see the changed value and the others unchanged; the
// material group grows by the number of materials that were shared.
TEST(ModifyMaterial, SplitsSharedMaterialsAndKeepsEveryUnselectedObjectsValues) {
    DataSets sets;
    auto& set = random_dem(sets, 400, 4);
    auto& spheres = set.group(dem::kSpheres);
    auto& walls = set.group(dem::kWalls);
    // Material 3 used by selected spheres only: changed in place, not split.
    auto& ids = spheres.attribute("material");
    const auto chosen = every_third(400);
    for (std::size_t i = 0; i < 400; ++i)
        if (ids.at<std::uint32_t>(i) == 3 && i % 3 != 0)
            ids.set(i, 2u);
    select_indices(spheres, chosen);
    std::vector<std::vector<float>> before;
    for (std::size_t i = 0; i < 400; ++i)
        before.push_back(effective_material(set, spheres, i));
    const auto wall_before = effective_material(set, walls, 0);
    std::set<std::uint32_t> shared;
    for (std::size_t i : chosen)
        if (ids.at<std::uint32_t>(i) != 3)
            shared.insert(ids.at<std::uint32_t>(i));
    ASSERT_EQ(shared.size(), 3u);  // materials 0, 1, 2: used by both
    const std::size_t count = set.materials().size();

    const auto applied = apply(set, Modify{Target::MaterialAttribute, "stiffness", Op::Mul, {2}});
    EXPECT_TRUE(applied.materials_changed);
    EXPECT_EQ(set.materials().size(), count + shared.size());
    EXPECT_THAT(applied.reply, HasSubstr("(3 split from unselected objects)"));
    const std::size_t stiffness = 1;  // the order of the material attributes
    for (std::size_t i = 0; i < 400; ++i) {
        auto expected = before[i];
        if (i % 3 == 0)
            expected[stiffness] *= 2;
        EXPECT_EQ(effective_material(set, spheres, i), expected) << i;
    }
    for (std::size_t w = 0; w < walls.size(); ++w)
        EXPECT_EQ(effective_material(set, walls, w), wall_before);
    for (std::size_t i = 0; i < 400; ++i)
        EXPECT_LT(ids.at<std::uint32_t>(i), set.materials().size());
}

TEST(ModifyMaterial, DensityScalesTheMassOfTheObjectsOfThatMaterial) {
    DataSets sets;
    auto& set = random_dem(sets, 30, 5);
    auto& spheres = set.group(dem::kSpheres);
    std::vector<float> mass(spheres.attribute("mass").values<float>().begin(),
                            spheres.attribute("mass").values<float>().end());
    select_indices(spheres, {0, 1, 2});
    apply(set, Modify{Target::MaterialAttribute, "density", Op::Mul, {3}});
    for (std::size_t i = 0; i < 30; ++i) {
        // m = 4/3 π R³ ρ: tripled with ρ; float rounding of the ratio and the product, 2 ulp.
        const float expected = i < 3 ? mass[i] * 3 : mass[i];
        EXPECT_NEAR(spheres.attribute("mass").at<float>(i), expected, 2e-7 * expected) << i;
        const double radius = spheres.attribute("radius").at<float>(i);
        const double density = set.materials().attribute("density").at<float>(
            spheres.attribute("material").at<std::uint32_t>(i));
        EXPECT_NEAR(spheres.attribute("mass").at<float>(i),
                    4.0 / 3.0 * std::numbers::pi * radius * radius * radius * density,
                    1e-6 * expected)
            << i;
    }
}

TEST(ModifyMaterial, RefusesUnknownAttributesAndEmptySelections) {
    DataSets sets;
    auto& set = random_dem(sets, 10, 6);
    const std::size_t count = set.materials().size();
    expect_error(
        [&] {
            apply(set, Modify{Target::MaterialAttribute, "stiffness", Op::Mul, {2}});
        },
        "no objects selected");
    select_indices(set.group(dem::kSpheres), {0});
    expect_error(
        [&] {
            apply(set, Modify{Target::MaterialAttribute, "stifness", Op::Mul, {2}});
        },
        "no material attribute 'stifness' (material attributes: density, stiffness,");
    expect_error(
        [&] {
            apply(set, Modify{Target::MaterialAttribute, "friction", Op::Div, {0}});
        },
        "divide 'friction' by 0");
    EXPECT_EQ(set.materials().size(), count);
}

TEST(SummarizeMaterials, FusesIdenticalDropsUnusedAndRemapsEveryId) {
    DataSets sets;
    auto& set = random_dem(sets, 300, 7, 5);
    auto& spheres = set.group(dem::kSpheres);
    auto& walls = set.group(dem::kWalls);
    // Material 4 unused; material 3 a copy of 1; the walls on 2.
    auto& ids = spheres.attribute("material");
    for (std::size_t i = 0; i < 300; ++i)
        if (ids.at<std::uint32_t>(i) == 4)
            ids.set(i, 0u);
    for (Attribute& a : set.materials().attributes())
        a.set(3, a.get(1));
    for (std::size_t w = 0; w < walls.size(); ++w)
        walls.attribute("material").set(w, 2u);
    // Split and undo: two more identical materials (the thesis's example, §6.5).
    select_indices(spheres, every_third(300));
    apply(set, Modify{Target::MaterialAttribute, "density", Op::Mul, {2}});
    apply(set, Modify{Target::MaterialAttribute, "density", Op::Div, {2}});

    std::vector<std::vector<float>> before;
    for (std::size_t i = 0; i < 300; ++i)
        before.push_back(effective_material(set, spheres, i));
    const auto wall_before = effective_material(set, walls, 0);
    const auto applied = apply(set, SummarizeMaterials{});
    EXPECT_TRUE(applied.materials_changed);

    auto& materials = set.materials();
    EXPECT_EQ(materials.size(), 3u) << applied.reply;  // 0, 1 (= 3), 2 (the walls')
    for (std::size_t i = 0; i < 300; ++i)
        EXPECT_EQ(effective_material(set, spheres, i), before[i]) << i;
    for (std::size_t w = 0; w < walls.size(); ++w)
        EXPECT_EQ(effective_material(set, walls, w), wall_before);
    // No duplicate, no unused, every id in range (the group is linear: ids 0..size-1).
    std::set<std::vector<float>> distinct;
    std::set<std::uint32_t> used;
    for (std::size_t m = 0; m < materials.size(); ++m) {
        std::vector<float> values;
        for (const Attribute& a : materials.attributes())
            values.push_back(a.at<float>(m));
        distinct.insert(values);
    }
    EXPECT_EQ(distinct.size(), materials.size());
    for (const ObjectGroup* g : {&spheres, &walls})
        for (std::size_t i = 0; i < g->size(); ++i)
            used.insert(g->attribute("material").at<std::uint32_t>(i));
    EXPECT_EQ(used.size(), materials.size());
    EXPECT_EQ(*used.rbegin(), materials.size() - 1);
    // Nothing left to do the second time.
    EXPECT_FALSE(apply(set, SummarizeMaterials{}).materials_changed);
}

TEST(SummarizeMaterials, KeepsTheMaterialNewObjectsGet) {
    DataSets sets;
    auto& set = random_dem(sets, 20, 8, 3);
    auto& spheres = set.group(dem::kSpheres);
    for (std::size_t i = 0; i < 20; ++i)
        spheres.attribute("material").set(i, 2u);
    for (std::size_t w = 0; w < set.group(dem::kWalls).size(); ++w)
        set.group(dem::kWalls).attribute("material").set(w, 2u);
    apply(set, SummarizeMaterials{});
    // Material 0 is every group's default "material": kept, and still first.
    EXPECT_EQ(set.materials().size(), 2u);
    EXPECT_EQ(spheres.attribute("material").at<std::uint32_t>(0), 1u);
}

TEST(Print, ParametersAndMeansOverTheSelection) {
    DataSets sets;
    auto& set = random_dem(sets, 4, 9);
    auto& spheres = set.group(dem::kSpheres);
    EXPECT_EQ(apply(set, Print{Target::Parameter, "gravity"}).reply, "gravity = (0, -9.81, 0)");
    EXPECT_EQ(apply(set, Print{Target::Parameter, "gravity.y"}).reply, "gravity.y = -9.81");
    expect_error([&] { apply(set, Print{Target::Attribute, "radius"}); }, "no objects selected");
    const float radius[] = {1, 2, 4, 8};
    for (std::size_t i = 0; i < 4; ++i) {
        spheres.attribute("radius").set(i, radius[i]);
        spheres.attribute("velocity").set(i, Float3{float(i), 1, -2});
        spheres.attribute("material").set(i, std::uint32_t(i % 2));
    }
    select_indices(spheres, {0, 1, 3});
    // (1 + 2 + 8) / 3 and (0 + 1 + 3) / 3 by hand.
    EXPECT_EQ(apply(set, Print{Target::Attribute, "radius"}).reply,
              "mean radius of 3 selected: 3.66667");
    EXPECT_EQ(apply(set, Print{Target::Attribute, "velocity"}).reply,
              "mean velocity of 3 selected: (1.33333, 1, -2)");
    // Materials 0, 1, 1 of the selected: weighted per object.
    auto& density = set.materials().attribute("density");
    density.set(0, 600.f);
    density.set(1, 900.f);
    EXPECT_EQ(apply(set, Print{Target::MaterialAttribute, "density"}).reply,
              "mean material density of 3 selected: 800");
}

TEST(Gravity, DisableKeepsItAndEnableRestoresIt) {
    DataSets sets;
    auto& set = random_dem(sets, 1, 10);
    OperationState state;
    set.parameters().set("gravity", Float3{1, -2, 3});
    const auto off = apply_to_data(set, Gravity{GravityChange::Disable}, state);
    EXPECT_EQ(set.parameters().as<Float3>("gravity"), (Float3{}));
    EXPECT_EQ(off.changed_parameters, std::vector<std::string>{"gravity"});
    expect_error([&] { apply_to_data(set, Gravity{GravityChange::Disable}, state); },
                 "disabled already");
    apply_to_data(set, Gravity{GravityChange::Enable}, state);
    EXPECT_EQ(set.parameters().as<Float3>("gravity"), (Float3{1, -2, 3}));
    expect_error([&] { apply_to_data(set, Gravity{GravityChange::Enable}, state); },
                 "gravity is not disabled");
    expect_error([&] { apply_to_data(set, Gravity{GravityChange::Freeze}, state); }, "viewer");
    expect_error([&] { apply_to_data(set, Start{}, state); }, "'start' is not an operation");
}

TEST(RemoveSelected, RemovesExactlyTheSelectedAndFillsHolesFromTheEnd) {
    DataSets sets;
    auto& set = random_dem(sets, 50, 11);
    auto& spheres = set.group(dem::kSpheres);
    // A tag per object: its index, in the x velocity.
    for (std::size_t i = 0; i < 50; ++i)
        spheres.attribute("velocity.x").set(i, float(i));
    const auto chosen = every_third(50);
    select_indices(spheres, chosen);
    expect_error(
        [&] {
            DataSets other;
            apply(random_dem(other, 3, 1), RemoveSelected{});
        },
        "no objects selected");
    const auto applied = apply(set, RemoveSelected{});
    EXPECT_EQ(applied.resized_groups, std::vector<std::string>{dem::kSpheres});
    EXPECT_EQ(applied.reply, "removed 17 spheres");
    ASSERT_EQ(spheres.size(), 50u - chosen.size());
    std::multiset<int> left, expected;
    for (std::size_t i = 0; i < spheres.size(); ++i)
        left.insert(int(spheres.attribute("velocity.x").at<float>(i)));
    for (std::size_t i = 0; i < 50; ++i)
        if (i % 3 != 0)
            expected.insert(int(i));
    EXPECT_EQ(left, expected);
    EXPECT_TRUE(selected(spheres).empty());  // what moved was unselected
}

// LabSphere's spheres name the sink that captured them (k + 1): removing sinks moves the last
// ones into the holes, and the spheres follow; those of a removed sink are free again.
TEST(RemoveSelected, CapturedSpheresFollowTheirSinks) {
    DataSets sets;
    auto& set = random_dem(sets, 4, 12);
    for (int k = 0; k < 3; ++k)
        labsphere::add_sink(set, {{10.0 * (k + 1), 10, 10}, 1, 1, 2});
    auto& captured = set.group(dem::kSpheres).attribute(labsphere::kCaptured);
    const std::uint32_t before[] = {0, 1, 2, 3};  // free, sink 0, sink 1, sink 2
    for (std::size_t i = 0; i < 4; ++i)
        captured.set(i, before[i]);
    select_indices(set.group(labsphere::kSinks), {0});
    EXPECT_EQ(apply(set, RemoveSelected{}).reply, "removed 1 sink");
    // Sink 2 moved into the hole at 0; sink 1 stayed.
    EXPECT_EQ(set.group(labsphere::kSinks).attribute("position").at<Float3>(0).x, 30.f);
    const std::uint32_t after[] = {0, 0, 2, 1};
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_EQ(captured.at<std::uint32_t>(i), after[i]) << i;
    EXPECT_NO_THROW(labsphere::validate_labsphere(set));
}

}  // namespace
}  // namespace viper::steering

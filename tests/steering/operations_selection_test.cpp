// Specification: select and select none (thesis §6.1) on the data model — the selection
// attribute the scenes build, filters against brute force, first n and random n, the count
// spread over types, and errors that change nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/labsphere/labsphere_data.hpp"
#include "libcompute/simulators/sph/sph_data.hpp"
#include "libcompute/steering/operations.hpp"
#include "operations_support.hpp"

namespace viper::steering {
namespace {

using ::testing::HasSubstr;
using testing::random_dem;
using testing::selected;

Applied apply(DataSet& set, const Command& command) {
    OperationState state;
    return apply_to_data(set, command, state);
}

// The scalar §6.1 compares, computed the plain way: Attribute::to_scalar (the magnitude of a
// vector) or a component view's, through the material index for material attributes.
double brute_scalar(DataSet& set, ObjectGroup& group, const Filter& f, std::size_t i) {
    if (f.target == Target::MaterialAttribute) {
        auto& a = set.materials().attribute(f.name);
        const auto m = group.attribute("material").at<std::uint32_t>(i);
        return f.component < 0 ? a.to_scalar(m)
                               : a.view(static_cast<std::size_t>(f.component)).to_scalar(m);
    }
    auto& a = group.attribute(f.name);
    return f.component < 0 ? a.to_scalar(i)
                           : a.view(static_cast<std::size_t>(f.component)).to_scalar(i);
}

// Float-typed values compare in float (selection.cpp): the user's number rounded once.
bool brute_match(double x, const Filter& f, bool is_float) {
    if (is_float) {
        const float a = float(x), v = float(f.value);
        return f.comparison == Comparison::Smaller  ? a < v
               : f.comparison == Comparison::Larger ? a > v
                                                    : a == v;
    }
    return f.comparison == Comparison::Smaller  ? x < f.value
           : f.comparison == Comparison::Larger ? x > f.value
                                                : x == f.value;
}

TEST(SelectionAttribute, EverySelectableGroupOfTheScenesHasItUnselected) {
    EXPECT_STREQ(kSelectionAttribute, dem::kSelected);  // one name in both layers
    DataSets sets;
    auto& set = random_dem(sets, 10, 1);
    const auto& selection = set.group(dem::kSpheres).attribute(kSelectionAttribute);
    EXPECT_EQ(selection.type(), ElementType::UInt);
    EXPECT_TRUE(selection.needs_visualization_buffer());  // the viewer's halo reads it
    EXPECT_FALSE(selection.needs_simulation_buffer());
    EXPECT_TRUE(selected(set.group(dem::kSpheres)).empty());
    EXPECT_FALSE(set.group(dem::kWalls).has_attribute(kSelectionAttribute));  // planes: no

    labsphere::add_wedge(set, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0});
    labsphere::add_sink(set, {{5, 5, 5}, 1, 1, 1});
    EXPECT_TRUE(set.group(labsphere::kWedges).has_attribute(kSelectionAttribute));
    EXPECT_TRUE(set.group(labsphere::kSinks).has_attribute(kSelectionAttribute));

    DataSet fluid("fluid");
    sph::make_sph_data_set(fluid, sph::fluid_for_spacing(0.01, 10));
    EXPECT_TRUE(fluid.group(sph::kFluid).has_attribute(kSelectionAttribute));
}

TEST(SelectionAttribute, AddSelectionAttributesSkipsPlanesAndExistingOnes) {
    DataSet set("plain");
    set.add_group("balls", ObjectType::Sphere, 3);
    set.add_group("floor", ObjectType::Plane, 1);
    set.add_group("fluid", ObjectType::SphParticle, 2)
        .add_attribute(kSelectionAttribute, ElementType::UInt, 0u);
    add_selection_attributes(set);
    EXPECT_TRUE(set.group("balls").has_attribute(kSelectionAttribute));
    EXPECT_EQ(set.group("balls").attribute(kSelectionAttribute).size(), 3u);
    EXPECT_FALSE(set.group("floor").has_attribute(kSelectionAttribute));
    EXPECT_TRUE(set.group("fluid").has_attribute(kSelectionAttribute));
}

TEST(SelectionAttribute, ResetRestoresNoSelection) {
    DataSets sets;
    auto& set = random_dem(sets, 50, 2);
    set.capture_initial();
    apply(set, Select{.type = "sphere"});
    EXPECT_EQ(selected(set.group(dem::kSpheres)).size(), 50u);
    set.reset_to_initial();
    EXPECT_TRUE(selected(set.group(dem::kSpheres)).empty());
}

TEST(Select, FiltersAgreeWithBruteForceForEveryComparisonAndComponent) {
    DataSets sets;
    auto& set = random_dem(sets, 2000, 3);
    auto& spheres = set.group(dem::kSpheres);
    struct Case {
        Target target;
        const char* name;
        int component;
        double value;
        bool is_float;
    };
    // Between the second and third smallest of the 4 materials' values: both sides used.
    const auto material_split = [&set](const char* name) {
        std::vector<float> v(set.materials().attribute(name).values<float>().begin(),
                             set.materials().attribute(name).values<float>().end());
        std::sort(v.begin(), v.end());
        return (double(v[1]) + double(v[2])) / 2;
    };
    const Case cases[] = {
        {Target::Attribute, "radius", -1, 0.35, true},
        {Target::Attribute, "velocity", -1, 5.0, true},  // magnitude
        {Target::Attribute, "velocity", 0, 1.0, true},
        {Target::Attribute, "velocity", 1, -2.0, true},
        {Target::Attribute, "velocity", 2, 0.0, true},
        {Target::Attribute, "angular_velocity", -1, 0.5, true},
        {Target::Attribute, "material", -1, 1.5, false},  // UInt, exact
        {Target::MaterialAttribute, "density", -1, material_split("density"), true},
        {Target::MaterialAttribute, "friction", -1, material_split("friction"), true},
    };
    for (const Case& c : cases) {
        for (Comparison comparison : {Comparison::Smaller, Comparison::Larger, Comparison::Equal}) {
            Filter f{c.target, c.name, c.component, comparison, c.value};
            if (comparison == Comparison::Equal)  // a value that occurs: sphere 0's
                f.value = brute_scalar(set, spheres, f, 0);
            apply(set, Select{.type = "sphere", .filter = f});
            std::vector<std::size_t> expected;
            for (std::size_t i = 0; i < spheres.size(); ++i)
                if (brute_match(brute_scalar(set, spheres, f, i), f, c.is_float))
                    expected.push_back(i);
            EXPECT_EQ(selected(spheres), expected)
                << c.name << "." << c.component << " comparison " << int(comparison);
            // The data hit both sides (a filter that selects all or nothing proves little).
            EXPECT_FALSE(expected.empty()) << c.name << " " << int(comparison);
            EXPECT_LT(expected.size(), spheres.size()) << c.name << " " << int(comparison);
        }
    }
}

TEST(Select, EqualComparesTheStoredFloatWithTheNumberRoundedToFloat) {
    DataSets sets;
    auto& set = random_dem(sets, 10, 4);
    auto& radius = set.group(dem::kSpheres).attribute("radius");
    for (std::size_t i : {2u, 5u, 7u})
        radius.set(i, float(0.1));  // what "set radius to 0.1" stores
    apply(set, Select{.type = "sphere",
                      .filter = Filter{Target::Attribute, "radius", -1, Comparison::Equal, 0.1}});
    EXPECT_EQ(selected(set.group(dem::kSpheres)), (std::vector<std::size_t>{2, 5, 7}));
    // float(0.1) = 0.10000000149 is not larger than 0.1 in the user's sense.
    apply(set,
          Select{.type = "sphere",
                 .filter = Filter{Target::Attribute, "radius", -1, Comparison::Smaller, 0.11}});
    EXPECT_EQ(selected(set.group(dem::kSpheres)), (std::vector<std::size_t>{2, 5, 7}));
    const auto larger = apply(
        set, Select{.type = "sphere",
                    .filter = Filter{Target::Attribute, "radius", -1, Comparison::Larger, 0.1}});
    EXPECT_EQ(selected(set.group(dem::kSpheres)).size(), 7u) << larger.reply;
}

TEST(Select, ViewNamesSelectTheirComponent) {
    DataSets sets;
    auto& set = random_dem(sets, 500, 5);
    apply(set, Select{.type = "sphere",
                      .filter = Filter{Target::Attribute, "velocity", 1, Comparison::Larger, 1}});
    const auto by_component = selected(set.group(dem::kSpheres));
    apply(set,
          Select{.type = "sphere",
                 .filter = Filter{Target::Attribute, "velocity.y", -1, Comparison::Larger, 1}});
    EXPECT_EQ(selected(set.group(dem::kSpheres)), by_component);
}

TEST(Select, CountTakesTheFirstMatching) {
    DataSets sets;
    auto& set = random_dem(sets, 1000, 6);
    const Filter f{Target::Attribute, "radius", -1, Comparison::Larger, 0.4};
    apply(set, Select{.type = "sphere", .filter = f});
    auto all = selected(set.group(dem::kSpheres));
    ASSERT_GT(all.size(), 16u);
    const auto applied = apply(set, Select{.type = "sphere", .count = 16, .filter = f});
    EXPECT_EQ(selected(set.group(dem::kSpheres)),
              std::vector<std::size_t>(all.begin(), all.begin() + 16));
    EXPECT_EQ(applied.reply,
              "selected 16 of 1000 spheres (" + std::to_string(all.size()) + " with radius > 0.4)");
    EXPECT_EQ(apply(set, Select{.type = "sphere", .count = 16}).reply,
              "selected 16 of 1000 spheres");
    EXPECT_EQ(selected(set.group(dem::kSpheres)).front(), 0u);
    EXPECT_EQ(selected(set.group(dem::kSpheres)).back(), 15u);
    // More than match: all matching.
    apply(set, Select{.type = "sphere", .count = 100000, .filter = f});
    EXPECT_EQ(selected(set.group(dem::kSpheres)), all);
}

TEST(Select, RandomDrawsDeterministicallyFromTheMatching) {
    DataSets sets;
    auto& set = random_dem(sets, 1000, 7);
    const Filter f{Target::Attribute, "velocity", -1, Comparison::Smaller, 6};
    apply(set, Select{.type = "sphere", .filter = f});
    const auto matching = selected(set.group(dem::kSpheres));
    const std::set<std::size_t> allowed(matching.begin(), matching.end());
    const auto draw = [&](std::uint64_t seed) {
        apply(set,
              Select{.type = "sphere", .count = 16, .random = true, .seed = seed, .filter = f});
        return selected(set.group(dem::kSpheres));
    };
    const auto a = draw(11), b = draw(11), c = draw(12);
    EXPECT_EQ(a.size(), 16u);
    for (std::size_t i : a)
        EXPECT_TRUE(allowed.contains(i)) << i;
    EXPECT_EQ(a, b);  // the same seed: the same objects, in every replay
    // Another seed: another draw (16 of ~800: the chance of the same set is ~1e-35).
    EXPECT_NE(a, c);
    // Not the first 16: random means random.
    EXPECT_NE(a, std::vector<std::size_t>(matching.begin(), matching.begin() + 16));
}

// A set with two selectable types: 10 spheres and 6 SPH particles.
DataSet& two_types(DataSets& sets) {
    auto& set = random_dem(sets, 10, 8);
    auto& fluid = sph::add_fluid_group(set, "fluid");
    fluid.add_objects(6);
    for (std::size_t i = 0; i < 6; ++i)
        fluid.attribute("position").set(i, Float3{float(i), 0, 0});
    return set;
}

TEST(Select, ObjectsSpreadTheCountOverTheTypesInGroupOrder) {
    DataSets sets;
    auto& set = two_types(sets);
    // 5 over 2 types: 3 spheres (the first type takes the remainder), 2 particles.
    auto applied = apply(set, Select{.count = 5});
    EXPECT_EQ(selected(set.group(dem::kSpheres)), (std::vector<std::size_t>{0, 1, 2}));
    EXPECT_EQ(selected(set.group("fluid")), (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(applied.reply, "selected 3 of 10 spheres, 2 of 6 sph_particles");
    // A type with too few matching passes its share on: only particle 5 has position.x > 4.5
    // (most spheres have: they lie in [1, 99]).
    applied = apply(
        set, Select{.count = 8,
                    .filter = Filter{Target::Attribute, "position", 0, Comparison::Larger, 4.5}});
    EXPECT_EQ(selected(set.group("fluid")), (std::vector<std::size_t>{5}));
    EXPECT_EQ(selected(set.group(dem::kSpheres)).size(), 7u) << applied.reply;
    // All objects without a count; a filter only some types have applies to those.
    apply(set, Select{});
    EXPECT_EQ(selected(set.group(dem::kSpheres)).size(), 10u);
    EXPECT_EQ(selected(set.group("fluid")).size(), 6u);
    apply(set, Select{.filter = Filter{Target::Attribute, "angular_velocity", -1,
                                       Comparison::Larger, -1}});
    EXPECT_EQ(selected(set.group(dem::kSpheres)).size(), 10u);
    EXPECT_TRUE(selected(set.group("fluid")).empty());  // particles have no angular velocity
}

TEST(Select, ANewSelectionReplacesThePreviousOneInEveryGroup) {
    DataSets sets;
    auto& set = two_types(sets);
    apply(set, Select{.type = "sphere"});
    apply(set, Select{.type = "sph_particle", .count = 2});
    EXPECT_TRUE(selected(set.group(dem::kSpheres)).empty());
    EXPECT_EQ(selected(set.group("fluid")).size(), 2u);
    // The group's name and the plural work as the type too.
    apply(set, Select{.type = "spheres", .count = 1});
    EXPECT_EQ(selected(set.group(dem::kSpheres)).size(), 1u);
    EXPECT_TRUE(selected(set.group("fluid")).empty());
    apply(set, Select{.type = "fluid"});
    EXPECT_EQ(selected(set.group("fluid")).size(), 6u);
    const auto none = apply(set, SelectNone{});
    EXPECT_TRUE(selected(set.group(dem::kSpheres)).empty());
    EXPECT_TRUE(selected(set.group("fluid")).empty());
    EXPECT_THAT(none.reply, HasSubstr("6 were selected"));
}

TEST(Select, ErrorsNameTheWordAndChangeNothing) {
    DataSets sets;
    auto& set = two_types(sets);
    apply(set, Select{.type = "sphere", .count = 3});
    const auto before = selected(set.group(dem::kSpheres));
    const auto fails = [&](const Select& s, const std::string& words) {
        try {
            apply(set, s);
            ADD_FAILURE() << "no error for " << words;
        } catch (const Error& e) {
            EXPECT_THAT(e.what(), HasSubstr(words));
        }
        EXPECT_EQ(selected(set.group(dem::kSpheres)), before);
    };
    fails(Select{.type = "capsule"}, "no type 'capsule' here (sphere, sph_particle)");
    fails(Select{.type = "sphere",
                 .filter = Filter{Target::Attribute, "radus", -1, Comparison::Larger, 1}},
          "no attribute 'radus' on spheres (spheres: position, ");
    fails(Select{.type = "sphere",
                 .filter = Filter{Target::Attribute, "radius", 1, Comparison::Larger, 1}},
          "'radius' of spheres is a scalar: it has no component y");
    fails(Select{.type = "sphere",
                 .filter = Filter{Target::MaterialAttribute, "densty", -1, Comparison::Larger, 1}},
          "no material attribute 'densty' (material attributes: density, stiffness");
    fails(Select{.type = "sphere",
                 .filter = Filter{Target::Parameter, "dt", -1, Comparison::Larger, 1}},
          "not the parameter 'dt'");
    fails(
        Select{.type = "sphere",
               .filter = Filter{Target::Attribute, "radius", -1, Comparison::Larger, std::nan("")}},
        "finite");
}

}  // namespace
}  // namespace viper::steering

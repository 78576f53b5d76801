#include "viewer/body_groups.hpp"

#include "libcompute/runtime/error.hpp"

namespace viper::viewer {

ObjectGroup& add_elongated_group(DataSet& set, std::string name, ObjectType type) {
    if (type != ObjectType::Capsule && type != ObjectType::Cylinder)
        throw Error("group '" + name + "': capsule or cylinder expected, got " +
                    std::string(to_string(type)));
    auto& group = set.add_group(std::move(name), type);
    group.add_attribute("position", ElementType::Float3, Float3{});
    group.add_attribute("orientation", ElementType::Quaternion, Quaternion{});
    group.add_attribute("radius", ElementType::Float, 0.5f);
    group.add_attribute("half_length", ElementType::Float, 0.5f);
    return group;
}

std::size_t add_elongated_body(ObjectGroup& group, const glm::vec3& centre, const glm::vec3& axis,
                               float radius, float half_length) {
    if (!(glm::length(axis) > 0.f) || !(radius > 0.f) || !(half_length >= 0.f))
        throw Error("group '" + group.name() +
                    "': a body needs an axis, radius > 0 and half_length >= 0");
    // The shortest rotation taking y onto the axis: q = normalise(y × a, 1 + y·a); the opposite
    // axis is half a turn about x.
    const glm::vec3 a = glm::normalize(axis);
    glm::vec4 q{1.f, 0.f, 0.f, 0.f};
    if (a.y > -0.999999f) {
        const glm::vec3 c = glm::cross(glm::vec3(0.f, 1.f, 0.f), a);
        q = glm::normalize(glm::vec4(c, 1.f + a.y));
    }
    const auto i = group.add_objects(1);
    group.attribute("position").set(i, Float3{centre.x, centre.y, centre.z});
    group.attribute("orientation").set(i, Quaternion{q.x, q.y, q.z, q.w});
    group.attribute("radius").set(i, radius);
    group.attribute("half_length").set(i, half_length);
    return i;
}

ObjectGroup& add_box_group(DataSet& set, std::string name) {
    auto& group = set.add_group(std::move(name), ObjectType::Box);
    group.add_attribute("position", ElementType::Float3, Float3{});
    group.add_attribute("orientation", ElementType::Quaternion, Quaternion{});
    group.add_attribute("half_extents", ElementType::Float3, Float3{0.5f, 0.5f, 0.5f});
    return group;
}

std::size_t add_box(ObjectGroup& group, const glm::vec3& centre, const glm::vec3& half_extents,
                    const glm::vec4& orientation) {
    if (!(half_extents.x > 0.f && half_extents.y > 0.f && half_extents.z > 0.f))
        throw Error("group '" + group.name() + "': a box needs half extents > 0");
    const glm::vec4 q = glm::normalize(orientation);
    const auto i = group.add_objects(1);
    group.attribute("position").set(i, Float3{centre.x, centre.y, centre.z});
    group.attribute("orientation").set(i, Quaternion{q.x, q.y, q.z, q.w});
    group.attribute("half_extents").set(i, Float3{half_extents.x, half_extents.y, half_extents.z});
    return i;
}

}  // namespace viper::viewer

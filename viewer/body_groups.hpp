// body_groups.hpp — the attribute layout the viewer draws capsules and cylinders from, until the
// data model's simulators define them (the object types exist: ObjectType::Capsule, ::Cylinder).
//
// A group of type capsule or cylinder (thesis §4.3.3), one element per body:
//
// | attribute | type | meaning |
// |---|---|---|
// | `position` | Float3 | centre C |
// | `orientation` | Quaternion | body → world; the body's y axis is the main axis N |
// | `radius` | Float | r |
// | `half_length` | Float | h, half the length of the cylindrical part (total length 2h + 2r for a
// capsule, 2h for a cylinder) |
//
// Attribute colouring works as for spheres (any further attribute).
//
// A group of type box (thesis §4.3.2): `position` (Float3, centre), `orientation` (Quaternion),
// `half_extents` (Float3, half the edge lengths along the body's x, y, z).
#pragma once

#include <cstddef>
#include <string>

#include <glm/glm.hpp>

#include "libcompute/runtime/data/data_set.hpp"

namespace viper::viewer {

// Adds an empty group of `type` (Capsule or Cylinder, else Error) with the attributes above.
ObjectGroup& add_elongated_group(DataSet& set, std::string name, ObjectType type);

// Appends one body with its main axis along `axis` (any length > 0); returns its index.
std::size_t add_elongated_body(ObjectGroup& group, const glm::vec3& centre, const glm::vec3& axis,
                               float radius, float half_length);

// Adds an empty group of type box with the attributes above.
ObjectGroup& add_box_group(DataSet& set, std::string name);
// Appends one box (orientation as a unit quaternion x, y, z, w); returns its index.
std::size_t add_box(ObjectGroup& group, const glm::vec3& centre, const glm::vec3& half_extents,
                    const glm::vec4& orientation = {0.f, 0.f, 0.f, 1.f});

}  // namespace viper::viewer

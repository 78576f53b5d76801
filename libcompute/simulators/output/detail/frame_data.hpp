// frame_data.hpp — shared pieces of the frame writers: number formatting and sphere data.
// Private to libcompute/simulators/output (not installed).
#pragma once

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"

namespace viper::output::detail {

using Double3 = std::array<double, 3>;

// Shortest decimal form that reads back to the same value (std::to_chars round-trip).
template <class T>
void append_number(std::string& out, T value) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr);
}

template <class T>
std::string number_text(T value) {
    std::string out;
    append_number(out, value);
    return out;
}

// Component `c` (0-based, 4-byte components) of element `i` of a base attribute.
template <class T>
T component(const Attribute& attribute, std::size_t i, std::size_t c) {
    T value;
    std::memcpy(&value, attribute.bytes() + i * attribute.stride() + c * sizeof(T), sizeof(T));
    return value;
}

// Appends component c of element i as text, in the attribute's component type.
inline void append_component(std::string& out, const Attribute& attribute, std::size_t i,
                             std::size_t c) {
    switch (component_type(attribute.type())) {
        case ElementType::Int:
            append_number(out, component<std::int32_t>(attribute, i, c));
            break;
        case ElementType::UInt:
            append_number(out, component<std::uint32_t>(attribute, i, c));
            break;
        default:
            append_number(out, component<float>(attribute, i, c));
            break;
    }
}

// The base attribute `name` of `group`, which must have type `type` (Error naming both).
inline const Attribute& typed_attribute(const ObjectGroup& group, std::string_view name,
                                        ElementType type) {
    const Attribute& attribute = group.attribute(name);
    if (attribute.type() != type || attribute.is_view()) {
        throw Error("group '" + group.name() + "': attribute '" + std::string(name) + "' is " +
                    std::string(to_string(attribute.type())) + ", the writers need " +
                    std::string(to_string(type)) + " (docs/dem.md)");
    }
    return attribute;
}

inline const Attribute* optional_attribute(const ObjectGroup& group, std::string_view name,
                                           ElementType type) {
    return group.has_attribute(name) ? &typed_attribute(group, name, type) : nullptr;
}

// Exact centres: position + position_low in double (docs/dem.md), or position alone when the
// group has no position_low.
inline std::vector<Double3> centres(const ObjectGroup& spheres) {
    const Attribute& hi = typed_attribute(spheres, "position", ElementType::Float3);
    const Attribute* lo = optional_attribute(spheres, "position_low", ElementType::Float3);
    std::vector<Double3> result(spheres.size());
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        for (std::size_t c = 0; c < 3; ++c) {
            result[i][c] = static_cast<double>(component<float>(hi, i, c)) +
                           (lo ? static_cast<double>(component<float>(*lo, i, c)) : 0.0);
        }
    }
    return result;
}

struct Box {
    Double3 min{};
    Double3 max{};
};

// The data set's domain when finite (|x| < 1e29), else the bounding box of the spheres
// (centre ± radius), else the unit cube.
inline Box frame_box(const DataSet& data_set, const ObjectGroup& spheres,
                     const std::vector<Double3>& centre) {
    const Parameters& parameters = data_set.parameters();
    if (parameters.has("domain_min") && parameters.has("domain_max") &&
        parameters.get("domain_min").type() == ElementType::Float3 &&
        parameters.get("domain_max").type() == ElementType::Float3) {
        const Float3 lo = parameters.as<Float3>("domain_min");
        const Float3 hi = parameters.as<Float3>("domain_max");
        const double values[6] = {lo.x, lo.y, lo.z, hi.x, hi.y, hi.z};
        bool finite = true;
        for (const double v : values) {
            finite = finite && std::abs(v) < 1e29;
        }
        if (finite) {
            return {{values[0], values[1], values[2]}, {values[3], values[4], values[5]}};
        }
    }
    if (centre.empty()) {
        return {{0, 0, 0}, {1, 1, 1}};
    }
    const Attribute* radius = optional_attribute(spheres, "radius", ElementType::Float);
    Box box{centre[0], centre[0]};
    for (std::size_t i = 0; i < centre.size(); ++i) {
        const double r = radius ? static_cast<double>(component<float>(*radius, i, 0)) : 0.0;
        for (std::size_t c = 0; c < 3; ++c) {
            box.min[c] = std::min(box.min[c], centre[i][c] - r);
            box.max[c] = std::max(box.max[c], centre[i][c] + r);
        }
    }
    return box;
}

// Attributes written as per-sphere data: every base attribute but the position pair and the
// steering selection (a state of the user's session, not of the physics: frames stay as they
// were before steering existed).
inline std::vector<const Attribute*> data_attributes(const ObjectGroup& spheres) {
    std::vector<const Attribute*> result;
    for (const Attribute& attribute : spheres.attributes()) {
        if (attribute.name() != "position" && attribute.name() != "position_low" &&
            attribute.name() != dem::kSelected) {
            result.push_back(&attribute);
        }
    }
    return result;
}

}  // namespace viper::output::detail

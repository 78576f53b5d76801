// value.hpp — element types of the data model and a type-tagged value of one element.
//
// Attributes (thesis §2.3) are type-erased linear buffers; ElementType says how to read their
// bytes. The vector types have the layout of the matching OpenCL types so an attribute's bytes
// can be copied to a device buffer unchanged: Float3 is 16 bytes like cl_float3 (the fourth
// float is padding), Quaternion is (x, y, z, w) with w the scalar part.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

namespace viper {

struct Float2 {
    float x = 0, y = 0;
    friend bool operator==(const Float2&, const Float2&) = default;
};
struct alignas(16) Float3 {
    float x = 0, y = 0, z = 0;
    float padding = 0;  // cl_float3 occupies 16 bytes; kept 0 and ignored by every operation
    friend bool operator==(const Float3& a, const Float3& b) {
        return a.x == b.x && a.y == b.y && a.z == b.z;
    }
};
struct alignas(16) Float4 {
    float x = 0, y = 0, z = 0, w = 0;
    friend bool operator==(const Float4&, const Float4&) = default;
};
struct alignas(16) Quaternion {
    float x = 0, y = 0, z = 0, w = 1;  // identity rotation by default
    friend bool operator==(const Quaternion&, const Quaternion&) = default;
};
static_assert(sizeof(Float2) == 8 && sizeof(Float3) == 16 && sizeof(Float4) == 16 &&
              sizeof(Quaternion) == 16);

enum class ElementType : std::uint8_t { Int, UInt, Float, Float2, Float3, Float4, Quaternion };

// Bytes one element occupies in host and device buffers.
std::size_t element_size(ElementType type);
// Number of float/int components (Float3: 3, not 4).
std::size_t component_count(ElementType type);
// The scalar type of one component (Int, UInt or Float).
ElementType component_type(ElementType type);
bool is_vector(ElementType type);
std::string_view to_string(ElementType type);

// One element of any ElementType. The variant index order matches ElementType.
using Value = std::variant<std::int32_t, std::uint32_t, float, Float2, Float3, Float4, Quaternion>;

ElementType type_of(const Value& value);

// The ElementType of a C++ element type: element_type_of<Float3>() == ElementType::Float3.
// Used by the typed accessors of Attribute to check the requested type against the stored one.
template <class T>
constexpr ElementType element_type_of() {
    static_assert(std::variant_size_v<Value> == 7);
    if constexpr (std::is_same_v<T, std::int32_t>) {
        return ElementType::Int;
    } else if constexpr (std::is_same_v<T, std::uint32_t>) {
        return ElementType::UInt;
    } else if constexpr (std::is_same_v<T, float>) {
        return ElementType::Float;
    } else if constexpr (std::is_same_v<T, Float2>) {
        return ElementType::Float2;
    } else if constexpr (std::is_same_v<T, Float3>) {
        return ElementType::Float3;
    } else if constexpr (std::is_same_v<T, Float4>) {
        return ElementType::Float4;
    } else {
        static_assert(std::is_same_v<T, Quaternion>, "not an element type of the data model");
        return ElementType::Quaternion;
    }
}
// "1.5", "(1, 2, 3)", "(0, 0, 0, 1)" — used by print and by error messages.
std::string to_string(const Value& value);

// Modification operations of thesis §6.5: v = v (op) m. For vector types Mul/Div scale the
// vector by the scalar modifier; Assign/Add/Sub apply the modifier to every component.
enum class Op : std::uint8_t { Assign, Add, Sub, Mul, Div };
std::string_view to_string(Op op);

}  // namespace viper

// element_samples.hpp — hand-computed sample values of every ElementType for the typed tests.
//
// For each type: a default, two samples a and b, and the results of a (op) m worked out by hand
// for the modifiers used in the tests (+2, -2, *3, /2, =5), with a's length and printed text.
// The samples are chosen so every result is exact in float.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <ostream>

#include "libcompute/runtime/data/value.hpp"

namespace viper {

// GoogleTest printers, so failures show values instead of bytes.
inline void PrintTo(const Float2& v, std::ostream* os) {
    *os << to_string(Value{v});
}
inline void PrintTo(const Float3& v, std::ostream* os) {
    *os << to_string(Value{v});
}
inline void PrintTo(const Float4& v, std::ostream* os) {
    *os << to_string(Value{v});
}
inline void PrintTo(const Quaternion& v, std::ostream* os) {
    *os << to_string(Value{v});
}
inline void PrintTo(const Value& v, std::ostream* os) {
    *os << to_string(type_of(v)) << " " << to_string(v);
}

}  // namespace viper

namespace viper::test {

inline const Value kAddModifier{std::int32_t{2}};
inline const Value kSubModifier{std::int32_t{2}};
inline const Value kMulModifier{std::int32_t{3}};
inline const Value kDivModifier{std::int32_t{2}};
inline const Value kAssignModifier{std::int32_t{5}};

template <class T>
struct Samples;

template <>
struct Samples<std::int32_t> {
    static constexpr std::size_t kSize = 4, kComponents = 1;
    static constexpr std::int32_t kDefault = -1, kA = -7, kB = 11;
    static constexpr std::int32_t kAPlus2 = -5, kAMinus2 = -9, kATimes3 = -21;
    static constexpr std::int32_t kAOver2 = -3;  // truncation toward zero
    static constexpr std::int32_t kAssigned5 = 5;
    static constexpr double kScalarA = -7;
    static constexpr const char* kPrintA = "-7";
};

template <>
struct Samples<std::uint32_t> {
    static constexpr std::size_t kSize = 4, kComponents = 1;
    static constexpr std::uint32_t kDefault = 3, kA = 7, kB = 11;
    static constexpr std::uint32_t kAPlus2 = 9, kAMinus2 = 5, kATimes3 = 21, kAOver2 = 3;
    static constexpr std::uint32_t kAssigned5 = 5;
    static constexpr double kScalarA = 7;
    static constexpr const char* kPrintA = "7";
};

template <>
struct Samples<float> {
    static constexpr std::size_t kSize = 4, kComponents = 1;
    static constexpr float kDefault = 0.25f, kA = -1.5f, kB = 4.0f;
    static constexpr float kAPlus2 = 0.5f, kAMinus2 = -3.5f, kATimes3 = -4.5f, kAOver2 = -0.75f;
    static constexpr float kAssigned5 = 5.0f;
    static constexpr double kScalarA = -1.5;
    static constexpr const char* kPrintA = "-1.5";
};

template <>
struct Samples<Float2> {
    static constexpr std::size_t kSize = 8, kComponents = 2;
    static inline const Float2 kDefault{1, 2}, kA{1.5f, -2}, kB{5, 6};
    static inline const Float2 kAPlus2{3.5f, 0}, kAMinus2{-0.5f, -4}, kATimes3{4.5f, -6};
    static inline const Float2 kAOver2{0.75f, -1}, kAssigned5{5, 5};
    static constexpr double kScalarA = 2.5;  // sqrt(2.25 + 4)
    static constexpr const char* kPrintA = "(1.5, -2)";
};

template <>
struct Samples<Float3> {
    static constexpr std::size_t kSize = 16, kComponents = 3;
    static inline const Float3 kDefault{1, 2, 3}, kA{2, -3, 6}, kB{5, 6, 7};
    static inline const Float3 kAPlus2{4, -1, 8}, kAMinus2{0, -5, 4}, kATimes3{6, -9, 18};
    static inline const Float3 kAOver2{1, -1.5f, 3}, kAssigned5{5, 5, 5};
    static constexpr double kScalarA = 7;  // sqrt(4 + 9 + 36)
    static constexpr const char* kPrintA = "(2, -3, 6)";
};

template <>
struct Samples<Float4> {
    static constexpr std::size_t kSize = 16, kComponents = 4;
    static inline const Float4 kDefault{1, 2, 3, 4}, kA{2, -4, 4, 8}, kB{5, 6, 7, 8};
    static inline const Float4 kAPlus2{4, -2, 6, 10}, kAMinus2{0, -6, 2, 6};
    static inline const Float4 kATimes3{6, -12, 12, 24}, kAOver2{1, -2, 2, 4};
    static inline const Float4 kAssigned5{5, 5, 5, 5};
    static constexpr double kScalarA = 10;  // sqrt(4 + 16 + 16 + 64)
    static constexpr const char* kPrintA = "(2, -4, 4, 8)";
};

template <>
struct Samples<Quaternion> {
    static constexpr std::size_t kSize = 16, kComponents = 4;
    static inline const Quaternion kDefault{0, 0, 0, 1}, kA{0.5f, -0.5f, 0.5f, -0.5f};
    static inline const Quaternion kB{0, 0, 1, 0};
    static inline const Quaternion kAPlus2{2.5f, 1.5f, 2.5f, 1.5f};
    static inline const Quaternion kAMinus2{-1.5f, -2.5f, -1.5f, -2.5f};
    static inline const Quaternion kATimes3{1.5f, -1.5f, 1.5f, -1.5f};
    static inline const Quaternion kAOver2{0.25f, -0.25f, 0.25f, -0.25f};
    static inline const Quaternion kAssigned5{5, 5, 5, 5};
    static constexpr double kScalarA = 1;  // unit quaternion
    static constexpr const char* kPrintA = "(0.5, -0.5, 0.5, -0.5)";
};

using AllElementTypes =
    ::testing::Types<std::int32_t, std::uint32_t, float, Float2, Float3, Float4, Quaternion>;
using VectorElementTypes = ::testing::Types<Float2, Float3, Float4, Quaternion>;

// Component k of a float vector, read from its bytes (components are consecutive floats).
template <class T>
float component(const T& vector, std::size_t k) {
    float result;
    std::memcpy(&result, reinterpret_cast<const std::byte*>(&vector) + k * sizeof(float),
                sizeof(float));
    return result;
}

}  // namespace viper::test

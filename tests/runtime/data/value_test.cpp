// value_test.cpp — element types: sizes with OpenCL layout, names and printing (thesis §2.3).
#include "libcompute/runtime/data/value.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace viper {
namespace {

TEST(ElementType, SizesMatchTheOpenClTypes) {
    EXPECT_EQ(element_size(ElementType::Int), 4u);
    EXPECT_EQ(element_size(ElementType::UInt), 4u);
    EXPECT_EQ(element_size(ElementType::Float), 4u);
    EXPECT_EQ(element_size(ElementType::Float2), 8u);
    EXPECT_EQ(element_size(ElementType::Float3), 16u);  // cl_float3 is padded to 16 bytes
    EXPECT_EQ(element_size(ElementType::Float4), 16u);
    EXPECT_EQ(element_size(ElementType::Quaternion), 16u);
}

TEST(ElementType, ComponentCountIgnoresFloat3Padding) {
    EXPECT_EQ(component_count(ElementType::Int), 1u);
    EXPECT_EQ(component_count(ElementType::UInt), 1u);
    EXPECT_EQ(component_count(ElementType::Float), 1u);
    EXPECT_EQ(component_count(ElementType::Float2), 2u);
    EXPECT_EQ(component_count(ElementType::Float3), 3u);
    EXPECT_EQ(component_count(ElementType::Float4), 4u);
    EXPECT_EQ(component_count(ElementType::Quaternion), 4u);
}

TEST(ElementType, ComponentTypeIsFloatForVectorsAndUnchangedForScalars) {
    EXPECT_EQ(component_type(ElementType::Int), ElementType::Int);
    EXPECT_EQ(component_type(ElementType::UInt), ElementType::UInt);
    EXPECT_EQ(component_type(ElementType::Float), ElementType::Float);
    EXPECT_EQ(component_type(ElementType::Float2), ElementType::Float);
    EXPECT_EQ(component_type(ElementType::Float3), ElementType::Float);
    EXPECT_EQ(component_type(ElementType::Float4), ElementType::Float);
    EXPECT_EQ(component_type(ElementType::Quaternion), ElementType::Float);
}

TEST(ElementType, OnlyMultiComponentTypesAreVectors) {
    EXPECT_FALSE(is_vector(ElementType::Int));
    EXPECT_FALSE(is_vector(ElementType::UInt));
    EXPECT_FALSE(is_vector(ElementType::Float));
    EXPECT_TRUE(is_vector(ElementType::Float2));
    EXPECT_TRUE(is_vector(ElementType::Float3));
    EXPECT_TRUE(is_vector(ElementType::Float4));
    EXPECT_TRUE(is_vector(ElementType::Quaternion));
}

TEST(ElementType, NamesAreTheEnumeratorNames) {
    EXPECT_EQ(to_string(ElementType::Int), "Int");
    EXPECT_EQ(to_string(ElementType::UInt), "UInt");
    EXPECT_EQ(to_string(ElementType::Float), "Float");
    EXPECT_EQ(to_string(ElementType::Float2), "Float2");
    EXPECT_EQ(to_string(ElementType::Float3), "Float3");
    EXPECT_EQ(to_string(ElementType::Float4), "Float4");
    EXPECT_EQ(to_string(ElementType::Quaternion), "Quaternion");
}

TEST(ElementType, ElementTypeOfMapsCppTypes) {
    static_assert(element_type_of<std::int32_t>() == ElementType::Int);
    static_assert(element_type_of<std::uint32_t>() == ElementType::UInt);
    static_assert(element_type_of<float>() == ElementType::Float);
    static_assert(element_type_of<Float2>() == ElementType::Float2);
    static_assert(element_type_of<Float3>() == ElementType::Float3);
    static_assert(element_type_of<Float4>() == ElementType::Float4);
    static_assert(element_type_of<Quaternion>() == ElementType::Quaternion);
    EXPECT_EQ(element_type_of<Float3>(), ElementType::Float3);
}

TEST(Value, TypeOfFollowsTheHeldAlternative) {
    EXPECT_EQ(type_of(Value{std::int32_t{-3}}), ElementType::Int);
    EXPECT_EQ(type_of(Value{std::uint32_t{3}}), ElementType::UInt);
    EXPECT_EQ(type_of(Value{1.5f}), ElementType::Float);
    EXPECT_EQ(type_of(Value{Float2{}}), ElementType::Float2);
    EXPECT_EQ(type_of(Value{Float3{}}), ElementType::Float3);
    EXPECT_EQ(type_of(Value{Float4{}}), ElementType::Float4);
    EXPECT_EQ(type_of(Value{Quaternion{}}), ElementType::Quaternion);
}

TEST(Value, PrintsScalarsPlainAndVectorsInParentheses) {
    EXPECT_EQ(to_string(Value{std::int32_t{-3}}), "-3");
    EXPECT_EQ(to_string(Value{std::uint32_t{4000000000u}}), "4000000000");
    EXPECT_EQ(to_string(Value{1.5f}), "1.5");
    EXPECT_EQ(to_string(Value{0.1f}), "0.1");  // shortest text that reads back the same float
    EXPECT_EQ(to_string(Value{Float2{1, -2}}), "(1, -2)");
    EXPECT_EQ(to_string(Value{Float3{1, 2, 3.25f, 99}}), "(1, 2, 3.25)");  // no padding
    EXPECT_EQ(to_string(Value{Float4{1, 2, 3, 4}}), "(1, 2, 3, 4)");
    EXPECT_EQ(to_string(Value{Quaternion{}}), "(0, 0, 0, 1)");
}

TEST(Op, NamesAreVerbs) {
    EXPECT_EQ(to_string(Op::Assign), "assign");
    EXPECT_EQ(to_string(Op::Add), "add");
    EXPECT_EQ(to_string(Op::Sub), "subtract");
    EXPECT_EQ(to_string(Op::Mul), "multiply");
    EXPECT_EQ(to_string(Op::Div), "divide");
}

}  // namespace
}  // namespace viper

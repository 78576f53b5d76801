// value.cpp — sizes, names and printing of the element types (thesis §2.3).
#include "libcompute/runtime/data/value.hpp"

#include <charconv>
#include <initializer_list>

#include "libcompute/runtime/error.hpp"

namespace viper {

std::size_t element_size(ElementType type) {
    switch (type) {
        case ElementType::Int:
            return sizeof(std::int32_t);
        case ElementType::UInt:
            return sizeof(std::uint32_t);
        case ElementType::Float:
            return sizeof(float);
        case ElementType::Float2:
            return sizeof(Float2);
        case ElementType::Float3:
            return sizeof(Float3);
        case ElementType::Float4:
            return sizeof(Float4);
        case ElementType::Quaternion:
            return sizeof(Quaternion);
    }
    throw Error("element_size: invalid ElementType " + std::to_string(static_cast<int>(type)));
}

std::size_t component_count(ElementType type) {
    switch (type) {
        case ElementType::Int:
        case ElementType::UInt:
        case ElementType::Float:
            return 1;
        case ElementType::Float2:
            return 2;
        case ElementType::Float3:
            return 3;
        case ElementType::Float4:
        case ElementType::Quaternion:
            return 4;
    }
    throw Error("component_count: invalid ElementType " + std::to_string(static_cast<int>(type)));
}

ElementType component_type(ElementType type) {
    switch (type) {
        case ElementType::Int:
        case ElementType::UInt:
            return type;
        case ElementType::Float:
        case ElementType::Float2:
        case ElementType::Float3:
        case ElementType::Float4:
        case ElementType::Quaternion:
            return ElementType::Float;
    }
    throw Error("component_type: invalid ElementType " + std::to_string(static_cast<int>(type)));
}

bool is_vector(ElementType type) {
    return component_count(type) > 1;
}

std::string_view to_string(ElementType type) {
    switch (type) {
        case ElementType::Int:
            return "Int";
        case ElementType::UInt:
            return "UInt";
        case ElementType::Float:
            return "Float";
        case ElementType::Float2:
            return "Float2";
        case ElementType::Float3:
            return "Float3";
        case ElementType::Float4:
            return "Float4";
        case ElementType::Quaternion:
            return "Quaternion";
    }
    return "invalid ElementType";
}

ElementType type_of(const Value& value) {
    return static_cast<ElementType>(value.index());
}

namespace {

// Shortest text that reads back to the same float ("1.5", "0.1", "1e+20"); locale independent.
std::string format_float(float value) {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof(text), value);
    return std::string(text, result.ptr);
}

std::string format_components(std::initializer_list<float> components) {
    std::string text = "(";
    bool first = true;
    for (float component : components) {
        if (!first) {
            text += ", ";
        }
        text += format_float(component);
        first = false;
    }
    return text + ")";
}

}  // namespace

std::string to_string(const Value& value) {
    switch (type_of(value)) {
        case ElementType::Int:
            return std::to_string(std::get<std::int32_t>(value));
        case ElementType::UInt:
            return std::to_string(std::get<std::uint32_t>(value));
        case ElementType::Float:
            return format_float(std::get<float>(value));
        case ElementType::Float2: {
            const auto& v = std::get<Float2>(value);
            return format_components({v.x, v.y});
        }
        case ElementType::Float3: {
            const auto& v = std::get<Float3>(value);
            return format_components({v.x, v.y, v.z});
        }
        case ElementType::Float4: {
            const auto& v = std::get<Float4>(value);
            return format_components({v.x, v.y, v.z, v.w});
        }
        case ElementType::Quaternion: {
            const auto& v = std::get<Quaternion>(value);
            return format_components({v.x, v.y, v.z, v.w});
        }
    }
    return "invalid value";
}

std::string_view to_string(Op op) {
    switch (op) {
        case Op::Assign:
            return "assign";
        case Op::Add:
            return "add";
        case Op::Sub:
            return "subtract";
        case Op::Mul:
            return "multiply";
        case Op::Div:
            return "divide";
    }
    return "invalid Op";
}

}  // namespace viper

// attribute.cpp — storage, type dispatch and element operations of Attribute (thesis §2.3, §6.5,
// §6.6).
//
// Every element is handled as raw bytes or as a run of 4-byte components (all vector types are
// float vectors), so one code path serves all seven ElementTypes and views alike: a view is an
// attribute whose elements are single components at byte_offset within the base's elements.
#include "libcompute/runtime/data/attribute.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <new>
#include <type_traits>
#include <utility>

#include "libcompute/runtime/error.hpp"

namespace viper {

namespace {

// 16-byte aligned bytes, so typed access to Float3/Float4/Quaternion elements is aligned.
template <class T>
struct AlignedAllocator {
    using value_type = T;
    static constexpr std::align_val_t kAlignment{16};

    AlignedAllocator() = default;
    template <class U>
    explicit AlignedAllocator(const AlignedAllocator<U>&) {}

    T* allocate(std::size_t n) {
        return static_cast<T*>(::operator new(n * sizeof(T), kAlignment));
    }
    void deallocate(T* pointer, std::size_t) { ::operator delete(pointer, kAlignment); }
    friend bool operator==(const AlignedAllocator&, const AlignedAllocator&) { return true; }
};

using Bytes = std::vector<std::byte, AlignedAllocator<std::byte>>;

}  // namespace

struct AttributeStorage {
    Bytes bytes;            // count * element size of the base type
    std::size_t count = 0;  // number of elements
    DirtyRange dirty;
    std::shared_ptr<std::recursive_mutex> mutex;
};

struct AttributeSnapshot {
    Bytes bytes;
    std::size_t count = 0;
};

// ---- DirtyRange and component names ----

void DirtyRange::merge(std::size_t first, std::size_t n) {
    if (n == 0) {
        return;
    }
    if (empty()) {
        begin = first;
        end = first + n;
        return;
    }
    begin = std::min(begin, first);
    end = std::max(end, first + n);
}

void DirtyRange::clamp(std::size_t size) {
    end = std::min(end, size);
    if (begin >= end) {
        *this = DirtyRange{};
    }
}

std::optional<std::size_t> component_index(std::string_view component_name) {
    static constexpr std::string_view kLetters = "xyzw";
    static constexpr std::string_view kDigits = "0123";
    if (component_name.size() != 1) {
        return std::nullopt;
    }
    if (auto at = kLetters.find(component_name[0]); at != std::string_view::npos) {
        return at;
    }
    if (auto at = kDigits.find(component_name[0]); at != std::string_view::npos) {
        return at;
    }
    return std::nullopt;
}

char component_letter(std::size_t component) {
    if (component >= 4) {
        throw Error("component index " + std::to_string(component) + " out of range (0..3)");
    }
    return "xyzw"[component];
}

std::optional<ViewName> split_view_name(std::string_view name) {
    const std::size_t dot = name.rfind('.');
    if (dot == std::string_view::npos) {
        return std::nullopt;
    }
    const auto component = component_index(name.substr(dot + 1));
    if (!component) {
        return std::nullopt;
    }
    return ViewName{name.substr(0, dot), *component};
}

namespace {

Error attribute_error(const std::string& name, const std::string& message) {
    return Error("attribute '" + name + "': " + message);
}

template <class C>
C load(const std::byte* from) {
    C value;
    std::memcpy(&value, from, sizeof(C));
    return value;
}

template <class C>
void store(std::byte* to, C value) {
    std::memcpy(to, &value, sizeof(C));
}

// Writes one element of the value's type; Float3 padding is always stored as 0.
void write_value(std::byte* to, const Value& value) {
    std::visit(
        [to](const auto& element) {
            auto copy = element;
            if constexpr (std::is_same_v<std::decay_t<decltype(element)>, Float3>) {
                copy.padding = 0;
            }
            std::memcpy(to, &copy, sizeof(copy));
        },
        value);
}

Value read_value(const std::byte* from, ElementType type) {
    switch (type) {
        case ElementType::Int:
            return load<std::int32_t>(from);
        case ElementType::UInt:
            return load<std::uint32_t>(from);
        case ElementType::Float:
            return load<float>(from);
        case ElementType::Float2:
            return load<Float2>(from);
        case ElementType::Float3:
            return load<Float3>(from);
        case ElementType::Float4:
            return load<Float4>(from);
        case ElementType::Quaternion:
            return load<Quaternion>(from);
    }
    throw Error("read_value: invalid ElementType");
}

Value normalized(const Value& value) {
    alignas(16) std::byte buffer[16];
    write_value(buffer, value);
    return read_value(buffer, type_of(value));
}

// Calls f(std::type_identity<C>{}) with C the C++ type of a component type (Int, UInt, Float).
template <class F>
decltype(auto) visit_component_type(ElementType component, F&& f) {
    switch (component) {
        case ElementType::Int:
            return f(std::type_identity<std::int32_t>{});
        case ElementType::UInt:
            return f(std::type_identity<std::uint32_t>{});
        default:
            return f(std::type_identity<float>{});
    }
}

// The scalar modifier of thesis §6.5 converted to the component type C; throws where the value
// cannot be represented (the conversion would be undefined behaviour).
template <class C>
C convert_modifier(const std::string& name, Op op, const Value& modifier) {
    auto reject = [&](const char* why) {
        return attribute_error(name, "modifier " + to_string(modifier) + " of " +
                                         std::string(to_string(op)) + " " + why);
    };
    const ElementType from = type_of(modifier);
    if (is_vector(from)) {
        throw reject("must be a scalar (Int, UInt or Float)");
    }
    if constexpr (std::is_same_v<C, float>) {
        switch (from) {
            case ElementType::Int:
                return static_cast<float>(std::get<std::int32_t>(modifier));
            case ElementType::UInt:
                return static_cast<float>(std::get<std::uint32_t>(modifier));
            default:
                return std::get<float>(modifier);
        }
    } else {
        constexpr double kLowest = static_cast<double>(std::numeric_limits<C>::lowest());
        constexpr double kMax = static_cast<double>(std::numeric_limits<C>::max());
        double value = 0;
        switch (from) {
            case ElementType::Int:
                value = std::get<std::int32_t>(modifier);
                break;
            case ElementType::UInt:
                value = std::get<std::uint32_t>(modifier);
                break;
            default:
                value = std::trunc(static_cast<double>(std::get<float>(modifier)));
                break;
        }
        if (!(value >= kLowest && value <= kMax)) {
            throw reject(std::is_same_v<C, std::int32_t> ? "does not fit Int"
                                                         : "does not fit UInt");
        }
        return static_cast<C>(value);
    }
}

// v (op) m for one component. Integers wrap modulo 2^32 (computed on unsigned values).
template <class C>
C combine(C value, Op op, C modifier) {
    if constexpr (std::is_same_v<C, float>) {
        switch (op) {
            case Op::Assign:
                return modifier;
            case Op::Add:
                return value + modifier;
            case Op::Sub:
                return value - modifier;
            case Op::Mul:
                return value * modifier;
            case Op::Div:
                return value / modifier;
        }
    } else {
        using U = std::uint32_t;
        switch (op) {
            case Op::Assign:
                return modifier;
            case Op::Add:
                return static_cast<C>(static_cast<U>(value) + static_cast<U>(modifier));
            case Op::Sub:
                return static_cast<C>(static_cast<U>(value) - static_cast<U>(modifier));
            case Op::Mul:
                return static_cast<C>(static_cast<U>(value) * static_cast<U>(modifier));
            case Op::Div:
                if constexpr (std::is_same_v<C, std::int32_t>) {
                    if (value == INT32_MIN && modifier == -1) {
                        return INT32_MIN;  // the one quotient that overflows wraps to itself
                    }
                }
                return value / modifier;
        }
    }
    return value;
}

// Where the elements of an attribute (or view) lie: element i at data + i * stride + offset.
struct Layout {
    std::byte* data;
    std::size_t stride;
    std::size_t offset;
    ElementType type;

    std::byte* element(std::size_t index) const { return data + index * stride + offset; }
};

// The indices [first, last). Hand-written rather than std::views::iota, which clang 14 (the fuzz
// build, clang-tidy) cannot compile with libstdc++ 12.
struct IndexRange {
    struct iterator {
        std::size_t index;
        std::size_t operator*() const { return index; }
        iterator& operator++() {
            ++index;
            return *this;
        }
        friend bool operator==(iterator, iterator) = default;
    };
    std::size_t first, last;
    iterator begin() const { return {first}; }
    iterator end() const { return {last}; }
};

template <class Indices>
void apply_op(const std::string& name, const Layout& layout, Op op, const Value& modifier,
              const Indices& indices) {
    visit_component_type(component_type(layout.type), [&]<class C>(std::type_identity<C>) {
        const C m = convert_modifier<C>(name, op, modifier);
        if constexpr (!std::is_same_v<C, float>) {
            if (op == Op::Div && m == 0) {
                throw attribute_error(name, "integer division by zero");
            }
        }
        const std::size_t components = component_count(layout.type);
        for (std::size_t index : indices) {
            std::byte* element = layout.element(index);
            for (std::size_t k = 0; k < components; ++k) {
                std::byte* component = element + k * sizeof(C);
                store<C>(component, combine<C>(load<C>(component), op, m));
            }
        }
    });
}

std::string format_index(std::size_t index, std::size_t size) {
    return "index " + std::to_string(index) + " out of range (size " + std::to_string(size) + ")";
}

}  // namespace

// ---- construction ----

Attribute::Attribute(std::string name, ElementType type, std::size_t size,
                     const Value& default_value, BufferFlags flags)
    : name_(std::move(name)),
      type_(type),
      flags_(flags),
      element_size_of_type_(viper::element_size(type)),
      stride_(element_size_of_type_) {
    if (type_of(default_value) != type) {
        throw attribute_error(name_, "default value " + to_string(default_value) + " is " +
                                         std::string(to_string(type_of(default_value))) +
                                         ", expected " + std::string(to_string(type)));
    }
    default_ = normalized(default_value);
    storage_ = std::make_shared<AttributeStorage>();
    storage_->mutex = std::make_shared<std::recursive_mutex>();
    add_elements(size);
}

Attribute::~Attribute() = default;
Attribute::Attribute(Attribute&&) noexcept = default;
Attribute& Attribute::operator=(Attribute&&) noexcept = default;

Attribute Attribute::deep_copy() const {
    Attribute copy;
    copy.name_ = name_;
    copy.type_ = type_;
    copy.default_ = default_;
    copy.element_size_of_type_ = element_size_of_type_;
    copy.stride_ = element_size_of_type_;
    copy.storage_ = std::make_shared<AttributeStorage>();
    copy.storage_->mutex = std::make_shared<std::recursive_mutex>();
    copy.storage_->count = storage_->count;
    copy.storage_->dirty = storage_->dirty;
    if (!is_view_) {
        copy.flags_ = flags_;
        copy.simulation_buffer_ = simulation_buffer_;
        copy.visualization_buffer_ = visualization_buffer_;
        copy.storage_->bytes = storage_->bytes;
        copy.initial_ = initial_;
        return copy;
    }
    copy.storage_->bytes.resize(storage_->count * element_size_of_type_);
    for (std::size_t i = 0; i < storage_->count; ++i) {
        std::memcpy(copy.storage_->bytes.data() + i * element_size_of_type_, element_unchecked(i),
                    element_size_of_type_);
    }
    return copy;
}

Attribute Attribute::view(std::size_t component) {
    if (is_view_) {
        throw attribute_error(name_, "views of views are not supported");
    }
    if (component >= component_count(type_)) {
        throw attribute_error(name_, "component " + std::to_string(component) +
                                         " out of range: " + std::string(to_string(type_)) +
                                         " has " + std::to_string(component_count(type_)));
    }
    const ElementType component_t = component_type(type_);
    const std::size_t offset = component * viper::element_size(component_t);

    alignas(16) std::byte default_bytes[16];
    write_value(default_bytes, default_);

    Attribute result;
    result.name_ = name_ + "." + component_letter(component);
    result.type_ = component_t;
    result.default_ = read_value(default_bytes + offset, component_t);
    result.element_size_of_type_ = viper::element_size(component_t);
    result.stride_ = stride_;
    result.byte_offset_ = offset;
    result.storage_ = storage_;
    result.is_view_ = true;
    return result;
}

// ---- description and raw access ----

std::size_t Attribute::size() const {
    return storage_->count;
}
std::byte* Attribute::bytes() {
    return storage_->bytes.data();
}
const std::byte* Attribute::bytes() const {
    return storage_->bytes.data();
}

void Attribute::require_base(std::string_view what) const {
    if (is_view_) {
        throw attribute_error(
            name_, std::string(what) + " is not possible through a view (use the base attribute)");
    }
}

void Attribute::require_index(std::size_t index, std::string_view what) const {
    if (index >= storage_->count) {
        throw attribute_error(name_, std::string(what) + ": " + format_index(index, size()));
    }
}

std::byte* Attribute::element_unchecked(std::size_t index) const {
    return storage_->bytes.data() + index * stride_ + byte_offset_;
}

std::byte* Attribute::element(std::size_t index, ElementType requested, std::string_view what) {
    return const_cast<std::byte*>(std::as_const(*this).element(index, requested, what));
}

const std::byte* Attribute::element(std::size_t index, ElementType requested,
                                    std::string_view what) const {
    if (requested != type_) {
        throw attribute_error(name_, std::string(what) + ": stored type " +
                                         std::string(to_string(type_)) + ", requested " +
                                         std::string(to_string(requested)));
    }
    require_index(index, what);
    return element_unchecked(index);
}

std::byte* Attribute::contiguous(ElementType requested) {
    return const_cast<std::byte*>(std::as_const(*this).contiguous(requested));
}

const std::byte* Attribute::contiguous(ElementType requested) const {
    if (requested != type_) {
        throw attribute_error(name_, "values: stored type " + std::string(to_string(type_)) +
                                         ", requested " + std::string(to_string(requested)));
    }
    require_base("values (contiguous access)");
    return storage_->bytes.data();
}

// ---- type-erased element access ----

Value Attribute::get(std::size_t index) const {
    require_index(index, "get");
    return read_value(element_unchecked(index), type_);
}

void Attribute::set(std::size_t index, const Value& value) {
    if (type_of(value) != type_) {
        throw attribute_error(name_, "set: value " + to_string(value) + " is " +
                                         std::string(to_string(type_of(value))) + ", expected " +
                                         std::string(to_string(type_)));
    }
    require_index(index, "set");
    write_value(element_unchecked(index), value);
    storage_->dirty.merge(index, 1);
}

std::string Attribute::print(std::size_t index) const {
    return to_string(get(index));
}

double Attribute::to_scalar(std::size_t index) const {
    require_index(index, "to_scalar");
    const std::byte* element = element_unchecked(index);
    const std::size_t components = component_count(type_);
    return visit_component_type(component_type(type_), [&]<class C>(std::type_identity<C>) {
        if (components == 1) {
            return static_cast<double>(load<C>(element));
        }
        double squares = 0;
        for (std::size_t k = 0; k < components; ++k) {
            const auto component = static_cast<double>(load<C>(element + k * sizeof(C)));
            squares += component * component;
        }
        return std::sqrt(squares);
    });
}

// ---- modification (thesis §6.5) ----

void Attribute::apply(Op op, const Value& modifier, std::size_t first, std::size_t count) {
    if (first > size() || count > size() - first) {
        throw attribute_error(name_, std::string(to_string(op)) + ": range [" +
                                         std::to_string(first) + ", " +
                                         std::to_string(first + count) + ") out of range (size " +
                                         std::to_string(size()) + ")");
    }
    const Layout layout{storage_->bytes.data(), stride_, byte_offset_, type_};
    apply_op(name_, layout, op, modifier, IndexRange{first, first + count});
    storage_->dirty.merge(first, count);
}

void Attribute::apply(Op op, const Value& modifier, const std::vector<std::size_t>& indices) {
    if (indices.empty()) {
        return;
    }
    for (std::size_t index : indices) {
        require_index(index, to_string(op));
    }
    const Layout layout{storage_->bytes.data(), stride_, byte_offset_, type_};
    apply_op(name_, layout, op, modifier, indices);
    const auto [lowest, highest] = std::minmax_element(indices.begin(), indices.end());
    storage_->dirty.merge(*lowest, *highest - *lowest + 1);
}

void Attribute::assign(std::size_t first, std::size_t count, const Value& value) {
    if (first > size() || count > size() - first) {
        throw attribute_error(name_, "assign: range [" + std::to_string(first) + ", " +
                                         std::to_string(first + count) + ") out of range (size " +
                                         std::to_string(size()) + ")");
    }
    if (count == 0) {
        return;
    }
    set(first, value);  // checks the type
    for (std::size_t i = first + 1; i < first + count; ++i) {
        write_value(element_unchecked(i), value);
    }
    storage_->dirty.merge(first, count);
}

void Attribute::assign(const std::vector<std::size_t>& indices, const Value& value) {
    if (indices.empty()) {
        return;
    }
    for (std::size_t index : indices) {
        require_index(index, "assign");
    }
    for (std::size_t index : indices) {
        set(index, value);
    }
}

// ---- element operations (thesis §6.6) ----

void Attribute::write_default(std::size_t first, std::size_t count) {
    for (std::size_t i = first; i < first + count; ++i) {
        write_value(element_unchecked(i), default_);
    }
}

std::size_t Attribute::add_elements(std::size_t n) {
    require_base("add_elements");
    const std::size_t first = storage_->count;
    storage_->bytes.resize((first + n) * stride_);
    storage_->count = first + n;
    write_default(first, n);
    storage_->dirty.merge(first, n);
    return first;
}

void Attribute::remove(std::size_t index) {
    require_base("remove");
    require_index(index, "remove");
    const std::size_t last = storage_->count - 1;
    if (index != last) {
        std::memcpy(element_unchecked(index), element_unchecked(last), stride_);
    }
    storage_->count = last;
    storage_->bytes.resize(last * stride_);
    storage_->dirty.clamp(last);
    if (index < last) {
        storage_->dirty.merge(index, last - index);
    }
}

void Attribute::remove(std::vector<std::size_t> indices) {
    require_base("remove");
    std::sort(indices.begin(), indices.end(), std::greater<>());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    if (!indices.empty()) {
        require_index(indices.front(), "remove");
    }
    for (std::size_t index : indices) {
        remove(index);
    }
}

std::size_t Attribute::clone(std::size_t index) {
    require_base("clone");
    require_index(index, "clone");
    const std::size_t copy = storage_->count;
    storage_->bytes.resize((copy + 1) * stride_);
    storage_->count = copy + 1;
    std::memcpy(element_unchecked(copy), element_unchecked(index), stride_);
    storage_->dirty.merge(copy, 1);
    return copy;
}

void Attribute::resize(std::size_t new_size) {
    require_base("resize");
    if (new_size >= storage_->count) {
        add_elements(new_size - storage_->count);
        return;
    }
    storage_->count = new_size;
    storage_->bytes.resize(new_size * stride_);
    storage_->dirty.clamp(new_size);
}

void Attribute::swap(std::size_t a, std::size_t b) {
    require_index(a, "swap");
    require_index(b, "swap");
    alignas(16) std::byte temporary[16];
    std::memcpy(temporary, element_unchecked(a), element_size_of_type_);
    std::memcpy(element_unchecked(a), element_unchecked(b), element_size_of_type_);
    std::memcpy(element_unchecked(b), temporary, element_size_of_type_);
    const auto [lower, upper] = std::minmax(a, b);
    storage_->dirty.merge(lower, upper - lower + 1);
}

// ---- resets ----

void Attribute::reset_to_default() {
    write_default(0, storage_->count);
    mark_all_dirty();
}

void Attribute::capture_initial() {
    require_base("capture_initial");
    initial_ = std::make_shared<const AttributeSnapshot>(
        AttributeSnapshot{storage_->bytes, storage_->count});
}

void Attribute::reset_to_initial() {
    require_base("reset_to_initial");
    if (!initial_) {
        throw attribute_error(name_, "reset_to_initial without capture_initial");
    }
    storage_->bytes = initial_->bytes;
    storage_->count = initial_->count;
    storage_->dirty = DirtyRange{};
    mark_all_dirty();
}

// ---- dirty range ----

DirtyRange Attribute::dirty() const {
    return storage_->dirty;
}

void Attribute::mark_dirty(std::size_t first, std::size_t count) {
    if (first > size() || count > size() - first) {
        throw attribute_error(name_, "mark_dirty: range [" + std::to_string(first) + ", " +
                                         std::to_string(first + count) + ") out of range (size " +
                                         std::to_string(size()) + ")");
    }
    storage_->dirty.merge(first, count);
}

void Attribute::mark_all_dirty() {
    storage_->dirty.merge(0, storage_->count);
}
void Attribute::clear_dirty() {
    storage_->dirty = DirtyRange{};
}

// ---- locking ----

const std::shared_ptr<std::recursive_mutex>& Attribute::mutex() const {
    return storage_->mutex;
}

void Attribute::set_mutex(std::shared_ptr<std::recursive_mutex> mutex) {
    require_base("set_mutex");
    if (!mutex) {
        throw attribute_error(name_, "set_mutex: null mutex");
    }
    storage_->mutex = std::move(mutex);
}

std::unique_lock<std::recursive_mutex> Attribute::lock() const {
    return std::unique_lock<std::recursive_mutex>(*storage_->mutex);
}

}  // namespace viper

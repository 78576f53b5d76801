// attribute.hpp — a named, type-erased linear buffer of elements of one ElementType.
//
// Attributes are the leaves of the data model (thesis §2.3): an object group of spheres has the
// attributes radius, position, velocity, ... each one linear buffer whose bytes can be copied to
// a device buffer unchanged (Float3 is 16 bytes like cl_float3). An attribute carries
//   - a default value for new elements and for resets (forces, torques),
//   - flags saying which device buffers it needs, and the ids of those buffers,
//   - one merged dirty range of elements changed since the last upload,
//   - a shareable recursive ("incremental") mutex, so attributes can form logical lock groups,
//   - an optional snapshot of its initial state for resetting a data set.
// Operations switch on the stored type internally (thesis §2.3, §6.5), so callers can modify any
// attribute without knowing its type.
//
// Views: view(1) of a Float3 attribute "velocity" is an Attribute "velocity.y" of type Float that
// reads every 16 bytes starting at byte 4 of the same storage. A view shares the base's storage,
// size, dirty range and mutex; writing through it marks the base dirty; it cannot change the
// number of elements. Views have no buffer flags or ids of their own: devices hold base attributes.
//
// Locking: no operation locks implicitly. A caller that shares an attribute between threads holds
// lock() around its accesses; the mutex is recursive, so nested locking in one thread is fine.
//
// Dirty tracking: set, assign, apply, swap, resets and element operations mark exactly the
// elements they touch. Writes through at() and values() cannot be tracked: mark_dirty afterwards.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "libcompute/runtime/data/value.hpp"
#include "libcompute/runtime/ids.hpp"

namespace viper {

// Which device buffers an attribute needs (thesis §2.3); combine with |.
enum class BufferFlags : std::uint8_t {
    None = 0,
    Simulation = 1 << 0,     // the simulator keeps a device buffer of this attribute
    Visualization = 1 << 1,  // the renderer keeps a device buffer of this attribute
};
constexpr BufferFlags operator|(BufferFlags a, BufferFlags b) {
    return static_cast<BufferFlags>(static_cast<std::uint8_t>(a) | static_cast<std::uint8_t>(b));
}
constexpr BufferFlags operator&(BufferFlags a, BufferFlags b) {
    return static_cast<BufferFlags>(static_cast<std::uint8_t>(a) & static_cast<std::uint8_t>(b));
}
constexpr bool has_flag(BufferFlags flags, BufferFlags flag) {
    return (flags & flag) == flag;
}

// Elements [begin, end) changed since the last upload. One interval per attribute: merging two
// changes gives their union hull, which keeps uploads to one contiguous transfer (thesis §2.3).
struct DirtyRange {
    std::size_t begin = 0;
    std::size_t end = 0;

    bool empty() const { return begin >= end; }
    std::size_t count() const { return empty() ? 0 : end - begin; }
    // Grows to the hull of this range and [first, first + n); n == 0 changes nothing.
    void merge(std::size_t first, std::size_t n);
    // Drops elements at or beyond `size` (after elements were removed).
    void clamp(std::size_t size);
    friend bool operator==(const DirtyRange&, const DirtyRange&) = default;
};

// Component index of a view name: "x"/"0" → 0, "y"/"1" → 1, "z"/"2" → 2, "w"/"3" → 3, else none.
std::optional<std::size_t> component_index(std::string_view component_name);
// The letter used in view names: 0 → 'x', 1 → 'y', 2 → 'z', 3 → 'w'.
char component_letter(std::size_t component);

// A view name split at its last '.': "velocity.y" → {"velocity", 1}. None when there is no '.'
// or the part after it is no component name ("velocity", "velocity.q").
struct ViewName {
    std::string_view base;
    std::size_t component;
};
std::optional<ViewName> split_view_name(std::string_view name);

struct AttributeStorage;   // bytes, element count, dirty range, mutex; shared by views
struct AttributeSnapshot;  // bytes and element count captured by capture_initial

class Attribute {
  public:
    // `default_value` must have type `type` (else Error). New attributes are fully dirty.
    Attribute(std::string name, ElementType type, std::size_t size, const Value& default_value,
              BufferFlags flags = BufferFlags::None);
    ~Attribute();
    Attribute(Attribute&&) noexcept;
    Attribute& operator=(Attribute&&) noexcept;
    Attribute(const Attribute&) = delete;  // copies would silently share or duplicate storage
    Attribute& operator=(const Attribute&) = delete;

    // An independent copy: own storage and own (fresh) mutex; data, default, flags, buffer ids,
    // dirty range and initial snapshot are copied. The copy of a view is a base attribute that
    // holds the viewed components.
    Attribute deep_copy() const;

    // A view of one component (0..component_count-1) over the same storage; see the file comment.
    // Named "<name>.<x|y|z|w>". Views of views are not supported (Error).
    Attribute view(std::size_t component);

    // ---- description ----
    const std::string& name() const { return name_; }
    ElementType type() const { return type_; }
    const Value& default_value() const { return default_; }
    BufferFlags flags() const { return flags_; }
    bool is_view() const { return is_view_; }
    std::size_t size() const;

    // ---- raw access for device upload ----
    // Start of the underlying storage (element 0 of the base, also for views).
    std::byte* bytes();
    const std::byte* bytes() const;
    std::size_t element_size() const { return element_size_of_type_; }  // bytes of one element
    std::size_t stride() const { return stride_; }  // bytes between elements in bytes()
    std::size_t byte_size() const { return size() * stride_; }
    std::size_t byte_offset() const { return byte_offset_; }  // a view's component offset

    // ---- typed access (T must match type(), else Error; index checked) ----
    // Writes through these references are not tracked: call mark_dirty for what you changed.
    template <class T>
    T& at(std::size_t index);
    template <class T>
    const T& at(std::size_t index) const;
    // All elements as one contiguous span; base attributes only (views are strided).
    template <class T>
    std::span<T> values();
    template <class T>
    std::span<const T> values() const;

    // ---- type-erased element access (marks dirty) ----
    Value get(std::size_t index) const;
    void set(std::size_t index, const Value& value);  // value must have type(); marks [i, i+1)
    std::string print(std::size_t index) const;       // "(1, 2, 3)"
    // Scalars cast to double; vectors give their Euclidean length (Float3 of x, y, z only,
    // Float4 and Quaternion of all four components).
    double to_scalar(std::size_t index) const;

    // ---- type-dispatching modification v = v (op) m (thesis §6.5) ----
    // `modifier` is a scalar (Int, UInt or Float) converted to the component type: floats to
    // integers truncate toward zero; a modifier that does not fit (negative for UInt, NaN) throws.
    // Every op works per component: for vectors Mul/Div are scalar multiplication/division and
    // Assign/Add/Sub apply the modifier to each component. Float3 padding stays 0; Quaternion
    // components are treated like Float4 (all four, no renormalisation). Integer arithmetic wraps
    // modulo 2^32 like OpenCL C; integer division by zero throws; float division by zero gives
    // IEEE infinities. Marks [first, first + count) or the hull of `indices`.
    void apply(Op op, const Value& modifier, std::size_t first, std::size_t count);
    void apply(Op op, const Value& modifier, const std::vector<std::size_t>& indices);
    // Stores a same-typed (vector) value into a range or a selection; single elements use set().
    void assign(std::size_t first, std::size_t count, const Value& value);
    void assign(const std::vector<std::size_t>& indices, const Value& value);

    // ---- element operations (base attributes only; views throw) ----
    // Appends n default elements, returns the index of the first; marks them dirty.
    std::size_t add_elements(std::size_t n);
    // Moves the last element into the hole and shrinks, so the buffer stays without holes and the
    // last element's index changes (thesis §6.6). Marks [index, new size).
    void remove(std::size_t index);
    // Removes several (duplicates allowed) by repeating remove() in descending index order.
    void remove(std::vector<std::size_t> indices);
    // Appends a copy of element `index`, returns the new index; marks it dirty.
    std::size_t clone(std::size_t index);
    // Grows with default elements (marked dirty) or truncates (dirty range clamped).
    void resize(std::size_t size);
    // Swaps two elements (allowed through views: swaps that component); marks [min, max + 1).
    void swap(std::size_t a, std::size_t b);

    // ---- resets (thesis §2.3) ----
    void reset_to_default();  // every element (of a view: every component) = default; all dirty
    void capture_initial();   // snapshot of bytes and size; base attributes only
    bool has_initial() const { return initial_ != nullptr; }
    void reset_to_initial();  // restores bytes and size of the snapshot; Error if none; all dirty

    // ---- device buffers (thesis §2.3) ----
    bool needs_simulation_buffer() const { return has_flag(flags_, BufferFlags::Simulation); }
    bool needs_visualization_buffer() const { return has_flag(flags_, BufferFlags::Visualization); }
    BufferId simulation_buffer() const { return simulation_buffer_; }
    void set_simulation_buffer(BufferId id) { simulation_buffer_ = id; }
    BufferId visualization_buffer() const { return visualization_buffer_; }
    void set_visualization_buffer(BufferId id) { visualization_buffer_ = id; }

    // ---- dirty range (shared with views) ----
    DirtyRange dirty() const;
    void mark_dirty(std::size_t first, std::size_t count);  // Error if beyond size()
    void mark_all_dirty();
    void clear_dirty();

    // ---- locking (shared with views; see the file comment) ----
    const std::shared_ptr<std::recursive_mutex>& mutex() const;
    // Lets attributes share one lock (a logical attribute group, thesis §2.3). Set it up before
    // other threads use the attribute. Base attributes only; views follow their base.
    void set_mutex(std::shared_ptr<std::recursive_mutex> mutex);
    std::unique_lock<std::recursive_mutex> lock() const;

  private:
    Attribute() = default;  // for view() and deep_copy()

    // Checked address of element `index` (at byte_offset within the element); `requested` must be
    // type(). `what` names the operation in error messages.
    std::byte* element(std::size_t index, ElementType requested, std::string_view what);
    const std::byte* element(std::size_t index, ElementType requested, std::string_view what) const;
    std::byte* contiguous(ElementType requested);
    const std::byte* contiguous(ElementType requested) const;
    void require_base(std::string_view what) const;
    void require_index(std::size_t index, std::string_view what) const;
    std::byte* element_unchecked(std::size_t index) const;
    void write_default(std::size_t first, std::size_t count);

    std::string name_;
    ElementType type_ = ElementType::Float;
    Value default_;
    BufferFlags flags_ = BufferFlags::None;
    BufferId simulation_buffer_ = kNoBuffer;
    BufferId visualization_buffer_ = kNoBuffer;
    std::shared_ptr<AttributeStorage> storage_;
    std::shared_ptr<const AttributeSnapshot> initial_;
    std::size_t element_size_of_type_ = 0;
    std::size_t stride_ = 0;
    std::size_t byte_offset_ = 0;
    bool is_view_ = false;
};

// ---- template definitions ----

template <class T>
T& Attribute::at(std::size_t index) {
    return *reinterpret_cast<T*>(element(index, element_type_of<T>(), "at"));
}

template <class T>
const T& Attribute::at(std::size_t index) const {
    return *reinterpret_cast<const T*>(element(index, element_type_of<T>(), "at"));
}

template <class T>
std::span<T> Attribute::values() {
    return {reinterpret_cast<T*>(contiguous(element_type_of<T>())), size()};
}

template <class T>
std::span<const T> Attribute::values() const {
    return {reinterpret_cast<const T*>(contiguous(element_type_of<T>())), size()};
}

}  // namespace viper

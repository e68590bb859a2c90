#include "examples/scene_host/gltf_accessor.hpp"

#include <tiny_gltf.h>

#include <cstring>
#include <initializer_list>

namespace lucid::scene {
namespace {

const char* type_name(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        case TINYGLTF_TYPE_VEC4: return "VEC4";
        case TINYGLTF_TYPE_MAT2: return "MAT2";
        case TINYGLTF_TYPE_MAT3: return "MAT3";
        case TINYGLTF_TYPE_MAT4: return "MAT4";
        default: return "an unknown type";
    }
}

const char* component_name(int component) {
    switch (component) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
        case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
        default: return "an unknown component type";
    }
}

std::size_t component_size(int component) {
    switch (component) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

Error broken(const std::string& label, const std::string& what) {
    return make_error(ErrorCode::invalid_argument, label + ": " + what);
}

// A run of `count` elements of `element_size` bytes, `stride` apart, proven
// to lie inside its buffer. An absent buffer view reads as zeros (glTF 2.0).
struct Span {
    const std::uint8_t* data = nullptr;
    std::size_t stride = 0, count = 0;
};

Result<Span> checked_span(const tinygltf::Model& model, int view_index, std::size_t offset, std::size_t count,
                          std::size_t element_size, bool stride_allowed, const std::string& label,
                          const std::string& what) {
    if (view_index < 0 || static_cast<std::size_t>(view_index) >= model.bufferViews.size())
        return broken(label, what + " refers to bufferViews[" + std::to_string(view_index) + "], but the file has " +
                                 std::to_string(model.bufferViews.size()));
    const auto& view = model.bufferViews[static_cast<std::size_t>(view_index)];
    const std::string view_label = "bufferViews[" + std::to_string(view_index) + "]";
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
        return broken(label, view_label + " refers to buffers[" + std::to_string(view.buffer) + "], but the file has " +
                                 std::to_string(model.buffers.size()));
    const auto& buffer = model.buffers[static_cast<std::size_t>(view.buffer)].data;
    if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset)
        return broken(label, view_label + " spans bytes " + std::to_string(view.byteOffset) + ".." +
                                 std::to_string(view.byteOffset + view.byteLength) + ", beyond the " +
                                 std::to_string(buffer.size()) + " bytes of buffers[" + std::to_string(view.buffer) +
                                 "]");
    std::size_t stride = element_size;
    if (view.byteStride != 0 && stride_allowed) {
        if (view.byteStride < element_size)
            return broken(label, view_label + " byteStride " + std::to_string(view.byteStride) +
                                     " is smaller than the " + std::to_string(element_size) + "-byte elements");
        stride = view.byteStride;
    }
    // count * stride could overflow: compare through division first.
    const std::size_t length = view.byteLength;
    const bool fits = offset <= length && element_size <= length - offset &&
                      (count - 1) <= (length - offset - element_size) / stride;
    if (!fits)
        return broken(label, what + ": " + std::to_string(count) + " elements of " + std::to_string(element_size) +
                                 " bytes (stride " + std::to_string(stride) + ") at byteOffset " +
                                 std::to_string(offset) + " do not fit the " + std::to_string(length) +
                                 " bytes of " + view_label);
    return Span{buffer.data() + view.byteOffset + offset, stride, count};
}

double read_component(const std::uint8_t* p, int component, bool normalized) {
    switch (component) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); return f; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            auto v = static_cast<std::int8_t>(p[0]);
            return normalized ? std::max(v / 127.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v; std::memcpy(&v, p, 2); return normalized ? v / 65535.0 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t v; std::memcpy(&v, p, 2); return normalized ? std::max(v / 32767.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
        default: return 0.0;
    }
}

// Every element of an accessor as doubles, `components` per element, with
// sparse substitution applied.
Result<std::vector<double>> read_accessor(const tinygltf::Model& model, int index, int expected_type,
                                          std::initializer_list<int> components_allowed, bool must_normalize,
                                          const std::string& label) {
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
        return broken(label, "accessor " + std::to_string(index) + " does not exist (the file has " +
                                 std::to_string(model.accessors.size()) + ")");
    const auto& acc = model.accessors[static_cast<std::size_t>(index)];
    const std::string name = "accessors[" + std::to_string(index) + "]";
    if (acc.type != expected_type)
        return broken(label, name + " is " + type_name(acc.type) + ", but must be " + type_name(expected_type));
    bool allowed = false;
    for (int c : components_allowed) allowed = allowed || c == acc.componentType;
    if (!allowed)
        return broken(label, name + " has componentType " + component_name(acc.componentType) + " (" +
                                 std::to_string(acc.componentType) + "), which is not allowed here");
    const bool is_float = acc.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
    if (is_float && acc.normalized) return broken(label, name + " is FLOAT and cannot be normalized");
    if (!is_float && must_normalize && !acc.normalized)
        return broken(label, name + " is " + component_name(acc.componentType) + " but not normalized");
    if (!must_normalize && acc.normalized)
        return broken(label, name + " is normalized, which is not allowed here");
    if (acc.count == 0) return broken(label, name + " has count 0");
    const std::size_t n = static_cast<std::size_t>(tinygltf::GetNumComponentsInType(static_cast<uint32_t>(acc.type)));
    const std::size_t csize = component_size(acc.componentType);
    // An accessor with a buffer view is bounded by its bytes (checked before
    // allocating); one made of sparse values alone only by this limit.
    constexpr std::size_t max_elements = std::size_t{1} << 24;
    const std::size_t limit = acc.bufferView >= 0 ? max_elements : max_elements / 16;
    if (acc.count > limit)
        return broken(label, name + " has count " + std::to_string(acc.count) + ", more than the host accepts (" +
                                 std::to_string(limit) + ")");

    std::vector<double> out;
    if (acc.bufferView >= 0) {
        auto span = checked_span(model, acc.bufferView, acc.byteOffset, acc.count, n * csize, true, label, name);
        if (!span) return span.error();
        out.resize(acc.count * n);
        for (std::size_t i = 0; i < acc.count; ++i)
            for (std::size_t c = 0; c < n; ++c)
                out[i * n + c] = read_component(span->data + i * span->stride + c * csize, acc.componentType,
                                                acc.normalized);
    } else if (!acc.sparse.isSparse) {
        return broken(label, name + " has neither a bufferView nor sparse values");
    } else {
        out.assign(acc.count * n, 0.0);
    }

    if (acc.sparse.isSparse) {
        const std::string sparse = name + ".sparse";
        if (acc.sparse.count < 1 || static_cast<std::size_t>(acc.sparse.count) > acc.count)
            return broken(label, sparse + " count " + std::to_string(acc.sparse.count) + " is not in 1.." +
                                     std::to_string(acc.count));
        const auto count = static_cast<std::size_t>(acc.sparse.count);
        const int itype = acc.sparse.indices.componentType;
        if (itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            return broken(label, sparse + ".indices has componentType " + std::to_string(itype) +
                                     ", which is not an unsigned integer type");
        if (acc.sparse.indices.byteOffset < 0 || acc.sparse.values.byteOffset < 0)
            return broken(label, sparse + " has a negative byteOffset");
        auto ispan = checked_span(model, acc.sparse.indices.bufferView,
                                  static_cast<std::size_t>(acc.sparse.indices.byteOffset), count,
                                  component_size(itype), false, label, sparse + ".indices");
        if (!ispan) return ispan.error();
        auto vspan = checked_span(model, acc.sparse.values.bufferView,
                                  static_cast<std::size_t>(acc.sparse.values.byteOffset), count, n * csize, false,
                                  label, sparse + ".values");
        if (!vspan) return vspan.error();
        for (std::size_t k = 0; k < count; ++k) {
            const double target = read_component(ispan->data + k * ispan->stride, itype, false);
            if (target >= static_cast<double>(acc.count))
                return broken(label, sparse + ".indices: index " + std::to_string(static_cast<std::uint64_t>(target)) +
                                         " is beyond the accessor's " + std::to_string(acc.count) + " elements");
            const auto t = static_cast<std::size_t>(target);
            for (std::size_t c = 0; c < n; ++c)
                out[t * n + c] = read_component(vspan->data + k * vspan->stride + c * csize, acc.componentType,
                                                acc.normalized);
        }
    }
    return out;
}

}  // namespace

Result<std::vector<glm::vec3>> read_vec3_float(const tinygltf::Model& model, int accessor,
                                               const std::string& label) {
    auto raw = read_accessor(model, accessor, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false, label);
    if (!raw) return raw.error();
    std::vector<glm::vec3> out(raw->size() / 3);
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = glm::vec3(static_cast<float>((*raw)[3 * i]), static_cast<float>((*raw)[3 * i + 1]),
                           static_cast<float>((*raw)[3 * i + 2]));
    return out;
}

Result<std::vector<glm::vec2>> read_texcoords(const tinygltf::Model& model, int accessor,
                                              const std::string& label) {
    // Normalization is required for the integer types only; check FLOAT apart.
    const bool is_float = accessor >= 0 && static_cast<std::size_t>(accessor) < model.accessors.size() &&
                          model.accessors[static_cast<std::size_t>(accessor)].componentType ==
                              TINYGLTF_COMPONENT_TYPE_FLOAT;
    auto raw = read_accessor(model, accessor, TINYGLTF_TYPE_VEC2,
                             {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                             !is_float, label);
    if (!raw) return raw.error();
    std::vector<glm::vec2> out(raw->size() / 2);
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = glm::vec2(static_cast<float>((*raw)[2 * i]), static_cast<float>((*raw)[2 * i + 1]));
    return out;
}

Result<std::vector<std::uint32_t>> read_indices(const tinygltf::Model& model, int accessor,
                                                const std::string& label) {
    auto raw = read_accessor(model, accessor, TINYGLTF_TYPE_SCALAR,
                             {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                             false, label);
    if (!raw) return raw.error();
    std::vector<std::uint32_t> out(raw->size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<std::uint32_t>((*raw)[i]);
    return out;
}

}  // namespace lucid::scene

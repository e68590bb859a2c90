#include "examples/scene_host/primitive_builder.hpp"

#include <tiny_gltf.h>

#include <cmath>

#include "examples/scene_host/gltf_accessor.hpp"

namespace lucid::scene {
namespace {

Error broken(const std::string& label, const std::string& what) {
    return make_error(ErrorCode::invalid_argument, label + ": " + what);
}

const char* mode_name(int mode) {
    switch (mode) {
        case TINYGLTF_MODE_POINTS: return "POINTS";
        case TINYGLTF_MODE_LINE: return "LINES";
        case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
        case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
        default: return "?";
    }
}

int attribute(const tinygltf::Primitive& p, const char* name) {
    auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -2 : it->second;  // -2: absent (-1 is a broken reference)
}

// Strips and fans as a triangle list; strips alternate their winding back.
std::vector<std::uint32_t> to_triangle_list(const std::vector<std::uint32_t>& in, int mode) {
    std::vector<std::uint32_t> out;
    if (in.size() < 3) return out;
    out.reserve((in.size() - 2) * 3);
    for (std::size_t i = 2; i < in.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
            out.insert(out.end(), {in[0], in[i - 1], in[i]});
        } else if (i % 2 == 0) {
            out.insert(out.end(), {in[i - 2], in[i - 1], in[i]});
        } else {
            out.insert(out.end(), {in[i - 1], in[i - 2], in[i]});
        }
    }
    return out;
}

// One vertex per triangle corner, each with its face's normal. A zero-area
// triangle gets +Z (it covers no pixel, so any unit normal is right).
void flat_shade(ScenePrimitive& p) {
    const bool textured = !p.texcoords.empty();
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> texcoords;
    positions.reserve(p.indices.size());
    normals.reserve(p.indices.size());
    for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
        const glm::vec3 a = p.positions[p.indices[t]], b = p.positions[p.indices[t + 1]],
                        c = p.positions[p.indices[t + 2]];
        glm::dvec3 n = glm::cross(glm::dvec3(b - a), glm::dvec3(c - a));
        const double len = glm::length(n);
        const glm::vec3 normal = len > 0.0 && std::isfinite(len) ? glm::vec3(n / len) : glm::vec3(0, 0, 1);
        for (int k = 0; k < 3; ++k) {
            positions.push_back(p.positions[p.indices[t + k]]);
            normals.push_back(normal);
            if (textured) texcoords.push_back(p.texcoords[p.indices[t + k]]);
        }
    }
    p.positions = std::move(positions);
    p.normals = std::move(normals);
    p.texcoords = std::move(texcoords);
    for (std::size_t i = 0; i < p.indices.size(); ++i) p.indices[i] = static_cast<std::uint32_t>(i);
}

}  // namespace

Result<BuiltPrimitive> build_primitive(const tinygltf::Model& model, int mesh_index, int primitive_index) {
    const auto& prim = model.meshes[static_cast<std::size_t>(mesh_index)].primitives[static_cast<std::size_t>(
        primitive_index)];
    const std::string label =
        "meshes[" + std::to_string(mesh_index) + "].primitives[" + std::to_string(primitive_index) + "]";
    BuiltPrimitive built;

    if (prim.extensions.count("KHR_draco_mesh_compression")) {
        built.unmodelled = "KHR_draco_mesh_compression";
        return built;
    }
    switch (prim.mode) {
        case TINYGLTF_MODE_TRIANGLES: case TINYGLTF_MODE_TRIANGLE_STRIP: case TINYGLTF_MODE_TRIANGLE_FAN: break;
        case TINYGLTF_MODE_POINTS: case TINYGLTF_MODE_LINE: case TINYGLTF_MODE_LINE_LOOP: case TINYGLTF_MODE_LINE_STRIP:
            built.unmodelled = std::string("primitive mode ") + mode_name(prim.mode);
            return built;
        default:
            return broken(label, "mode " + std::to_string(prim.mode) + " is not a glTF primitive mode");
    }
    if (prim.material < -1 || prim.material >= static_cast<int>(model.materials.size()))
        return broken(label, "material " + std::to_string(prim.material) + " does not exist (the file has " +
                                 std::to_string(model.materials.size()) + ")");
    const int position = attribute(prim, "POSITION");
    if (position == -2) {
        built.unmodelled = "primitives without POSITION";  // the spec says: skip them
        return built;
    }
    if (!prim.targets.empty()) built.partly_modelled = "morph targets (base shape drawn)";

    ScenePrimitive out;
    out.label = label;
    out.material = prim.material;
    auto positions = read_vec3_float(model, position, label + ".attributes.POSITION");
    if (!positions) return positions.error();
    out.positions = std::move(positions).value();
    const std::size_t vertices = out.positions.size();
    for (std::size_t i = 0; i < vertices; ++i) {
        const glm::vec3& v = out.positions[i];
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
            return broken(label + ".attributes.POSITION", "vertex " + std::to_string(i) + " is not finite (" +
                                                              std::to_string(v.x) + ", " + std::to_string(v.y) +
                                                              ", " + std::to_string(v.z) + ")");
    }

    bool normals_usable = false;
    if (const int normal = attribute(prim, "NORMAL"); normal != -2) {
        auto normals = read_vec3_float(model, normal, label + ".attributes.NORMAL");
        if (!normals) return normals.error();
        if (normals->size() != vertices)
            return broken(label + ".attributes.NORMAL", std::to_string(normals->size()) + " normals for the " +
                                                            std::to_string(vertices) + " vertices of POSITION");
        // A non-finite or zero normal cannot be lit; such a primitive is drawn
        // with flat normals instead (reported, never lit wrong in silence).
        normals_usable = true;
        for (const glm::vec3& n : *normals) {
            const float len = glm::length(n);
            if (!std::isfinite(len) || len < 1e-6f) normals_usable = false;
        }
        if (normals_usable)
            out.normals = std::move(normals).value();
        else
            built.partly_modelled = "invalid normals (flat normals drawn)";
    }
    if (const int uv = attribute(prim, "TEXCOORD_0"); uv != -2) {
        auto texcoords = read_texcoords(model, uv, label + ".attributes.TEXCOORD_0");
        if (!texcoords) return texcoords.error();
        if (texcoords->size() != vertices)
            return broken(label + ".attributes.TEXCOORD_0", std::to_string(texcoords->size()) +
                                                                " texcoords for the " + std::to_string(vertices) +
                                                                " vertices of POSITION");
        for (const glm::vec2& t : *texcoords)
            if (!std::isfinite(t.x) || !std::isfinite(t.y))
                return broken(label + ".attributes.TEXCOORD_0", "a texcoord is not finite");
        out.texcoords = std::move(texcoords).value();
    }

    std::vector<std::uint32_t> indices;
    if (prim.indices >= 0 || prim.indices < -1) {
        auto read = read_indices(model, prim.indices, label + ".indices");
        if (!read) return read.error();
        indices = std::move(read).value();
        for (std::uint32_t i : indices)
            if (i >= vertices)
                return broken(label + ".indices", "index " + std::to_string(i) + " is beyond the " +
                                                      std::to_string(vertices) + " vertices of POSITION");
    } else {
        indices.resize(vertices);
        for (std::size_t i = 0; i < vertices; ++i) indices[i] = static_cast<std::uint32_t>(i);
    }
    if (prim.mode == TINYGLTF_MODE_TRIANGLES) {
        if (indices.size() % 3 != 0)
            return broken(label, std::to_string(indices.size()) + " vertices drawn as TRIANGLES, not a multiple of 3");
        out.indices = std::move(indices);
    } else {
        out.indices = to_triangle_list(indices, prim.mode);
    }
    if (out.normals.empty()) flat_shade(out);

    if (!out.indices.empty()) out.local_min = out.local_max = out.positions[out.indices[0]];
    for (std::uint32_t i : out.indices) {
        out.local_min = glm::min(out.local_min, out.positions[i]);
        out.local_max = glm::max(out.local_max, out.positions[i]);
    }
    built.primitive = std::move(out);
    return built;
}

}  // namespace lucid::scene

#include "tools/make_harbour/gltf_builder.hpp"

#include <cmath>
#include <cstring>

#include <glm/gtc/quaternion.hpp>

#include "examples/scene_host/image_decode.hpp"

namespace lucid::harbour {

GltfBuilder::GltfBuilder() {
    model_.asset.version = "2.0";
    model_.asset.generator = "lucid-make-harbour";
    model_.buffers.emplace_back();
}

int GltfBuilder::add_view(const void* data, std::size_t bytes, int target) {
    auto& buffer = model_.buffers[0].data;
    while (buffer.size() % 4) buffer.push_back(0);  // every accessor 4-byte aligned
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), p, p + bytes);
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size()) - 1;
}

int GltfBuilder::add_accessor(int view, int component, int type, std::size_t count) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.byteOffset = 0;
    a.componentType = component;
    a.type = type;
    a.count = count;
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
}

int GltfBuilder::add_mesh(const std::string& name, const MeshData& d, int material) {
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material = material;
    const int pos = add_accessor(add_view(d.positions.data(), d.positions.size() * 12, TINYGLTF_TARGET_ARRAY_BUFFER),
                                 TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, d.positions.size());
    glm::vec3 lo = d.positions.at(0), hi = d.positions.at(0);
    for (const auto& p : d.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    model_.accessors[static_cast<std::size_t>(pos)].minValues = {lo.x, lo.y, lo.z};
    model_.accessors[static_cast<std::size_t>(pos)].maxValues = {hi.x, hi.y, hi.z};
    prim.attributes["POSITION"] = pos;
    prim.attributes["NORMAL"] =
        add_accessor(add_view(d.normals.data(), d.normals.size() * 12, TINYGLTF_TARGET_ARRAY_BUFFER),
                     TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, d.normals.size());
    prim.attributes["TEXCOORD_0"] =
        add_accessor(add_view(d.texcoords.data(), d.texcoords.size() * 8, TINYGLTF_TARGET_ARRAY_BUFFER),
                     TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, d.texcoords.size());
    // Harbour meshes are small: 16-bit indices.
    std::vector<std::uint16_t> idx(d.indices.begin(), d.indices.end());
    prim.indices = add_accessor(add_view(idx.data(), idx.size() * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                                TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, idx.size());
    tinygltf::Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(prim);
    model_.meshes.push_back(mesh);
    return static_cast<int>(model_.meshes.size()) - 1;
}

int GltfBuilder::add_texture(const std::string& name, const scene::SceneImage& image) {
    const auto png = scene::encode_png_rgba8(image);
    tinygltf::Image img;
    img.name = name;
    img.mimeType = "image/png";
    img.bufferView = add_view(png.data(), png.size(), 0);
    model_.images.push_back(img);
    if (model_.samplers.empty()) {
        tinygltf::Sampler s;
        s.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
        s.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
        s.wrapS = s.wrapT = TINYGLTF_TEXTURE_WRAP_REPEAT;
        model_.samplers.push_back(s);
    }
    tinygltf::Texture tex;
    tex.name = name;
    tex.source = static_cast<int>(model_.images.size()) - 1;
    tex.sampler = 0;
    model_.textures.push_back(tex);
    return static_cast<int>(model_.textures.size()) - 1;
}

int GltfBuilder::add_material(const std::string& name, glm::vec4 c, int texture) {
    tinygltf::Material m;
    m.name = name;
    m.pbrMetallicRoughness.baseColorFactor = {c.r, c.g, c.b, c.a};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = 0.9;
    m.pbrMetallicRoughness.baseColorTexture.index = texture;
    model_.materials.push_back(m);
    return static_cast<int>(model_.materials.size()) - 1;
}

int GltfBuilder::add_node(const std::string& name, int mesh, glm::vec3 t, float yaw, std::vector<int> children) {
    tinygltf::Node n;
    n.name = name;
    n.mesh = mesh;
    n.translation = {t.x, t.y, t.z};
    if (yaw != 0.0f) {
        const glm::dquat q = glm::angleAxis(static_cast<double>(yaw), glm::dvec3(0, 1, 0));
        n.rotation = {q.x, q.y, q.z, q.w};
    }
    n.children = std::move(children);
    model_.nodes.push_back(n);
    return static_cast<int>(model_.nodes.size()) - 1;
}

int GltfBuilder::add_camera_node(const std::string& name, glm::vec3 position, glm::vec3 target, double yfov) {
    tinygltf::Camera cam;
    cam.name = name;
    cam.type = "perspective";
    cam.perspective.yfov = yfov;
    cam.perspective.znear = 0.1;
    cam.perspective.zfar = 500.0;
    model_.cameras.push_back(cam);
    // A camera looks down its local -Z: rotate -Z onto (target - position).
    const glm::dvec3 dir = glm::normalize(glm::dvec3(target - position));
    const glm::dquat q = glm::quatLookAtRH(dir, glm::dvec3(0, 1, 0));
    tinygltf::Node n;
    n.name = name;
    n.camera = static_cast<int>(model_.cameras.size()) - 1;
    n.translation = {position.x, position.y, position.z};
    n.rotation = {q.x, q.y, q.z, q.w};
    model_.nodes.push_back(n);
    return static_cast<int>(model_.nodes.size()) - 1;
}

void GltfBuilder::set_scene(const std::string& name, std::vector<int> roots) {
    tinygltf::Scene s;
    s.name = name;
    s.nodes = std::move(roots);
    model_.scenes.push_back(s);
    model_.defaultScene = 0;
}

MeshData box(glm::vec3 size, float uv_scale) {
    MeshData d;
    const glm::vec3 h = size * 0.5f;
    // Each face: normal n, and two in-plane axes u, v with u x v = n.
    const glm::vec3 faces[6][3] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                   {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                                   {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
    for (const auto& f : faces) {
        const auto base = static_cast<std::uint32_t>(d.positions.size());
        const glm::vec3 n = f[0], u = f[1], v = f[2];
        const float uw = glm::dot(glm::abs(u), size), vh = glm::dot(glm::abs(v), size);
        for (int k = 0; k < 4; ++k) {
            const float su = (k == 1 || k == 2) ? 1.0f : -1.0f, sv = k >= 2 ? 1.0f : -1.0f;
            d.positions.push_back(h * n + su * h * u + sv * h * v);
            d.normals.push_back(n);
            d.texcoords.push_back(glm::vec2((su * 0.5f + 0.5f) * uw, (0.5f - sv * 0.5f) * vh) * uv_scale);
        }
        d.indices.insert(d.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return d;
}

MeshData cylinder(float radius, float height, int segments) {
    MeshData d;
    const float pi = 3.14159265358979f;
    for (int i = 0; i <= segments; ++i) {  // the side, with a seam column for the texture
        const float a = 2.0f * pi * static_cast<float>(i) / static_cast<float>(segments);
        const glm::vec3 n(std::sin(a), 0.0f, std::cos(a));
        const float u = static_cast<float>(i) / static_cast<float>(segments);
        d.positions.push_back(n * radius);
        d.positions.push_back(n * radius + glm::vec3(0, height, 0));
        d.normals.insert(d.normals.end(), {n, n});
        d.texcoords.insert(d.texcoords.end(), {glm::vec2(u, 1), glm::vec2(u, 0)});
    }
    for (int i = 0; i < segments; ++i) {
        const auto b = static_cast<std::uint32_t>(2 * i);
        d.indices.insert(d.indices.end(), {b, b + 2, b + 1, b + 1, b + 2, b + 3});
    }
    for (int cap = 0; cap < 2; ++cap) {
        const float y = cap ? height : 0.0f;
        const glm::vec3 n(0, cap ? 1.0f : -1.0f, 0);
        const auto center = static_cast<std::uint32_t>(d.positions.size());
        d.positions.push_back({0, y, 0});
        d.normals.push_back(n);
        d.texcoords.push_back({0.5f, 0.5f});
        for (int i = 0; i < segments; ++i) {
            const float a = 2.0f * pi * static_cast<float>(i) / static_cast<float>(segments);
            d.positions.push_back({std::sin(a) * radius, y, std::cos(a) * radius});
            d.normals.push_back(n);
            d.texcoords.push_back({0.5f + 0.5f * std::sin(a), 0.5f + 0.5f * std::cos(a)});
        }
        for (int i = 0; i < segments; ++i) {
            const auto a = center + 1 + static_cast<std::uint32_t>(i);
            const auto b = center + 1 + static_cast<std::uint32_t>((i + 1) % segments);
            if (cap) d.indices.insert(d.indices.end(), {center, a, b});
            else d.indices.insert(d.indices.end(), {center, b, a});
        }
    }
    return d;
}

MeshData plane(float width, float depth, float uv_scale) {
    MeshData d;
    const float w = width * 0.5f, z = depth * 0.5f;
    d.positions = {{-w, 0, z}, {w, 0, z}, {w, 0, -z}, {-w, 0, -z}};
    d.normals.assign(4, glm::vec3(0, 1, 0));
    d.texcoords = {{0, width * uv_scale}, {width * uv_scale, width * uv_scale}, {width * uv_scale, 0}, {0, 0}};
    d.indices = {0, 1, 2, 0, 2, 3};
    return d;
}

}  // namespace lucid::harbour

#include "examples/scene_host/scene_loader.hpp"

#include <tiny_gltf.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string_view>

#include "examples/scene_host/image_decode.hpp"
#include "examples/scene_host/node_walk.hpp"
#include "examples/scene_host/primitive_builder.hpp"

namespace lucid::scene {
namespace {

Error broken(std::string message) { return make_error(ErrorCode::invalid_argument, std::move(message)); }

// tinygltf's messages end in newlines and may hold several lines: one line here.
std::string one_line(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    for (std::size_t i = 0; (i = text.find('\n', i)) != std::string::npos;) text.replace(i, 1, "; ");
    return text;
}

// Keeps each image's encoded bytes: only images the scene reaches are decoded, later.
// `user` is the model being loaded: tinygltf hands over an image's
// bufferView bytes without checking that the view lies inside its buffer
// (found by fuzz_scene_loader: a view past the end was read out of bounds),
// so those bytes are kept only when they do.
bool keep_encoded(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                  const unsigned char* bytes, int size, void* user) {
    const auto* model = static_cast<const tinygltf::Model*>(user);
    const auto at = reinterpret_cast<std::uintptr_t>(bytes);
    bool inside = image->bufferView < 0;  // a file or data URI: tinygltf read exactly its bytes
    for (const tinygltf::Buffer& b : model->buffers) {
        const auto begin = reinterpret_cast<std::uintptr_t>(b.data.data());
        if (size >= 0 && at >= begin && at <= begin + b.data.size() &&
            static_cast<std::size_t>(size) <= begin + b.data.size() - at) {
            inside = true;
        }
    }
    if (!inside) {
        if (err) *err += "image[" + std::to_string(index) + "]'s bufferView reaches past the end of its buffer\n";
        return false;
    }
    image->image.assign(bytes, bytes + size);
    image->width = image->height = 0;
    return true;
}

std::string indexed(const char* array, int index, const std::string& name) {
    std::string label = std::string(array) + "[" + std::to_string(index) + "]";
    if (!name.empty()) label += " ('" + name + "')";
    return label;
}

bool finite(double v) { return std::isfinite(v); }

// What the host skips, in the order met, each named once.
class Unmodelled {
public:
    void add(const std::string& what) {
        if (what.empty()) return;
        for (const auto& w : names_)
            if (w == what) return;
        names_.push_back(what);
    }
    std::string line() const {
        if (names_.empty()) return {};
        std::string out = "skipped what the scene host does not model: ";
        for (std::size_t i = 0; i < names_.size(); ++i) out += (i ? ", " : "") + names_[i];
        return out;
    }

private:
    std::vector<std::string> names_;
};

class Builder {
public:
    Builder(const tinygltf::Model& model, SceneDescription& out) : model_(model), out_(out) {}

    Status add_node(const WalkedNode& walked) {
        const auto& node = model_.nodes[static_cast<std::size_t>(walked.node)];
        out_.nodes.push_back({node.name, walked.node, walked.world});
        if (node.skin >= 0) unmodelled_.add("skins (bind pose drawn)");
        if (node.camera >= 0) {
            auto s = add_camera(walked);
            if (!s) return s;
        }
        if (node.mesh < 0) return Ok{};
        if (static_cast<std::size_t>(node.mesh) >= model_.meshes.size())
            return broken(node_label(model_, walked.node) + ": mesh " + std::to_string(node.mesh) +
                          " does not exist (the file has " + std::to_string(model_.meshes.size()) + ")");
        auto primitives = mesh_primitives(node.mesh);
        if (!primitives) return primitives.error();
        for (int p : *primitives) out_.draw_items.push_back({node.name, walked.node, p, walked.world});
        return Ok{};
    }

    void finish() {
        if (!model_.animations.empty()) unmodelled_.add("animations (the rest pose drawn)");
        for (const auto& ext : model_.extensionsUsed) unmodelled_.add(ext);
        out_.warning = unmodelled_.line();
        auto& s = out_.stats;
        s.nodes_in_file = static_cast<int>(model_.nodes.size());
        s.nodes_reached = static_cast<int>(out_.nodes.size());
        s.meshes_in_file = static_cast<int>(model_.meshes.size());
        s.meshes_loaded = static_cast<int>(mesh_map_.size());
        s.primitives_loaded = static_cast<int>(out_.primitives.size());
        s.materials_in_file = static_cast<int>(model_.materials.size());
        s.materials_loaded = static_cast<int>(out_.materials.size());
        s.textures_in_file = static_cast<int>(model_.textures.size());
        s.textures_loaded = static_cast<int>(out_.textures.size());
        s.images_in_file = static_cast<int>(model_.images.size());
        s.images_loaded = static_cast<int>(out_.images.size());
        for (const auto& p : out_.primitives) {
            s.vertex_bytes += p.positions.size() * sizeof(glm::vec3) + p.normals.size() * sizeof(glm::vec3) +
                              p.texcoords.size() * sizeof(glm::vec2);
            s.index_bytes += p.indices.size() * sizeof(std::uint32_t);
        }
        for (const auto& item : out_.draw_items) {
            const auto& p = out_.primitives[static_cast<std::size_t>(item.primitive)];
            if (p.indices.empty()) continue;
            for (int corner = 0; corner < 8; ++corner) {
                const glm::dvec3 local((corner & 1) ? p.local_max.x : p.local_min.x,
                                       (corner & 2) ? p.local_max.y : p.local_min.y,
                                       (corner & 4) ? p.local_max.z : p.local_min.z);
                const glm::dvec3 world(item.world * glm::dvec4(local, 1.0));
                if (out_.bounds.empty) {
                    out_.bounds.min = out_.bounds.max = world;
                    out_.bounds.empty = false;
                }
                out_.bounds.min = glm::min(out_.bounds.min, world);
                out_.bounds.max = glm::max(out_.bounds.max, world);
            }
        }
    }

private:
    Result<std::vector<int>> mesh_primitives(int mesh) {
        if (auto it = mesh_map_.find(mesh); it != mesh_map_.end()) return it->second;
        std::vector<int> indices;
        const auto& m = model_.meshes[static_cast<std::size_t>(mesh)];
        if (m.primitives.empty())
            return broken(indexed("meshes", mesh, m.name) + " has no primitives (glTF requires at least one)");
        for (std::size_t p = 0; p < m.primitives.size(); ++p) {
            auto built = build_primitive(model_, mesh, static_cast<int>(p));
            if (!built) return built.error();
            unmodelled_.add(built->partly_modelled);
            if (!built->primitive) {
                unmodelled_.add(built->unmodelled);
                ++out_.stats.primitives_skipped;
                continue;
            }
            ScenePrimitive prim = std::move(*built->primitive);
            if (prim.material >= 0) {
                auto material = material_index(prim.material);
                if (!material) return material.error();
                prim.material = *material;
            }
            indices.push_back(static_cast<int>(out_.primitives.size()));
            out_.primitives.push_back(std::move(prim));
        }
        mesh_map_[mesh] = indices;
        return indices;
    }

    Result<int> material_index(int file_index) {
        if (auto it = material_map_.find(file_index); it != material_map_.end()) return it->second;
        const auto& m = model_.materials[static_cast<std::size_t>(file_index)];
        const std::string label = indexed("materials", file_index, m.name);
        SceneMaterial out;
        out.name = m.name;
        out.double_sided = m.doubleSided;
        const auto& factor = m.pbrMetallicRoughness.baseColorFactor;
        if (factor.size() != 4) return broken(label + ": baseColorFactor has " + std::to_string(factor.size()) +
                                              " numbers, not 4");
        for (double f : factor)
            if (!finite(f)) return broken(label + ": baseColorFactor holds NaN or infinity");
        out.base_color_factor = glm::vec4(glm::dvec4(factor[0], factor[1], factor[2], factor[3]));
        for (const auto& [ext, value] : m.extensions) {
            (void)value;
            unmodelled_.add(ext);
        }
        if (!m.alphaMode.empty() && m.alphaMode != "OPAQUE") unmodelled_.add("alphaMode " + m.alphaMode + " (drawn opaque)");
        const auto& info = m.pbrMetallicRoughness.baseColorTexture;
        if (info.index >= 0) {
            if (info.texCoord != 0) {
                unmodelled_.add("baseColorTexture on TEXCOORD_" + std::to_string(info.texCoord) + " (not drawn)");
            } else {
                for (const auto& [ext, value] : info.extensions) {
                    (void)value;
                    unmodelled_.add(ext);
                }
                auto texture = texture_index(info.index, label + ".baseColorTexture");
                if (!texture) return texture.error();
                out.base_color_texture = *texture;
            }
        }
        const int index = static_cast<int>(out_.materials.size());
        out_.materials.push_back(std::move(out));
        material_map_[file_index] = index;
        return index;
    }

    // -1 when the texture's image is in a format the host does not decode.
    Result<int> texture_index(int file_index, const std::string& from) {
        if (file_index < 0 || static_cast<std::size_t>(file_index) >= model_.textures.size())
            return broken(from + ": texture " + std::to_string(file_index) + " does not exist (the file has " +
                          std::to_string(model_.textures.size()) + ")");
        if (auto it = texture_map_.find(file_index); it != texture_map_.end()) return it->second;
        const auto& t = model_.textures[static_cast<std::size_t>(file_index)];
        const std::string label = indexed("textures", file_index, t.name);
        SceneTexture out;
        for (const auto& [ext, value] : t.extensions) {
            (void)value;
            unmodelled_.add(ext);
        }
        if (t.source < 0) {
            texture_map_[file_index] = -1;  // only an extension's image (KTX2, WebP): named above
            return -1;
        }
        if (static_cast<std::size_t>(t.source) >= model_.images.size())
            return broken(label + ": image " + std::to_string(t.source) + " does not exist (the file has " +
                          std::to_string(model_.images.size()) + ")");
        if (t.sampler >= 0) {
            if (static_cast<std::size_t>(t.sampler) >= model_.samplers.size())
                return broken(label + ": sampler " + std::to_string(t.sampler) + " does not exist (the file has " +
                              std::to_string(model_.samplers.size()) + ")");
            const auto& s = model_.samplers[static_cast<std::size_t>(t.sampler)];
            out.sampler.mag_filter = s.magFilter > 0 ? s.magFilter : 0;
            out.sampler.min_filter = s.minFilter > 0 ? s.minFilter : 0;
            out.sampler.wrap_s = s.wrapS;
            out.sampler.wrap_t = s.wrapT;
        }
        auto image = image_index(t.source);
        if (!image) return image.error();
        if (*image < 0) {
            texture_map_[file_index] = -1;
            return -1;
        }
        out.image = *image;
        const int index = static_cast<int>(out_.textures.size());
        out_.textures.push_back(out);
        texture_map_[file_index] = index;
        return index;
    }

    Result<int> image_index(int file_index) {
        if (auto it = image_map_.find(file_index); it != image_map_.end()) return it->second;
        const auto& image = model_.images[static_cast<std::size_t>(file_index)];
        const std::string label = indexed("images", file_index, image.name);
        if (image.mimeType == "image/ktx2") {
            unmodelled_.add("KHR_texture_basisu");
            image_map_[file_index] = -1;
            return -1;
        }
        if (image.image.empty())
            return broken(label + ": no image data" +
                          (image.uri.empty() || image.uri.rfind("data:", 0) == 0 ? std::string()
                                                                                 : " (is '" + image.uri + "' missing?)"));
        auto decoded = decode_image_rgba8(image.image, label);
        if (!decoded) return decoded.error();
        decoded->name = image.name;
        const int index = static_cast<int>(out_.images.size());
        out_.images.push_back(std::move(decoded).value());
        image_map_[file_index] = index;
        return index;
    }

    Status add_camera(const WalkedNode& walked) {
        const int index = model_.nodes[static_cast<std::size_t>(walked.node)].camera;
        if (static_cast<std::size_t>(index) >= model_.cameras.size())
            return broken(node_label(model_, walked.node) + ": camera " + std::to_string(index) +
                          " does not exist (the file has " + std::to_string(model_.cameras.size()) + ")");
        const auto& c = model_.cameras[static_cast<std::size_t>(index)];
        const std::string label = indexed("cameras", index, c.name);
        SceneCamera out;
        out.name = c.name.empty() ? model_.nodes[static_cast<std::size_t>(walked.node)].name : c.name;
        out.world = walked.world;
        if (c.type == "perspective") {
            const auto& p = c.perspective;
            if (!finite(p.yfov) || !(p.yfov > 0.0) || !(p.yfov < 3.14159))
                return broken(label + ": yfov " + std::to_string(p.yfov) + " is not in (0, pi)");
            if (!finite(p.znear) || !(p.znear > 0.0)) return broken(label + ": znear must be positive");
            if (!finite(p.zfar) || (p.zfar != 0.0 && !(p.zfar > p.znear)))
                return broken(label + ": zfar must be greater than znear");
            if (!finite(p.aspectRatio) || p.aspectRatio < 0.0)
                return broken(label + ": aspectRatio must be positive");
            out.kind = SceneCamera::Kind::perspective;
            out.yfov = p.yfov;
            out.aspect = p.aspectRatio;
            out.znear = p.znear;
            out.zfar = p.zfar;
        } else if (c.type == "orthographic") {
            const auto& o = c.orthographic;
            if (!finite(o.xmag) || !finite(o.ymag) || o.xmag == 0.0 || o.ymag == 0.0)
                return broken(label + ": xmag and ymag must be finite and non-zero");
            if (!finite(o.znear) || !finite(o.zfar) || o.znear < 0.0 || !(o.zfar > o.znear))
                return broken(label + ": needs 0 <= znear < zfar");
            out.kind = SceneCamera::Kind::orthographic;
            out.xmag = o.xmag;
            out.ymag = o.ymag;
            out.znear = o.znear;
            out.zfar = o.zfar;
        } else {
            return broken(label + ": type '" + c.type + "' is neither perspective nor orthographic");
        }
        out_.cameras.push_back(std::move(out));
        return Ok{};
    }

    const tinygltf::Model& model_;
    SceneDescription& out_;
    Unmodelled unmodelled_;
    std::map<int, std::vector<int>> mesh_map_;
    std::map<int, int> material_map_, texture_map_, image_map_;
};

// The roots to walk and the label naming where they come from.
Result<std::pair<std::vector<int>, std::string>> pick_roots(const tinygltf::Model& model, const LoadOptions& options,
                                                            std::string& scene_name) {
    const int scenes = static_cast<int>(model.scenes.size());
    int scene = options.scene >= 0 ? options.scene : model.defaultScene;
    if (options.scene < -1) return broken("scene " + std::to_string(options.scene) + " is not a scene index");
    if (scene >= scenes)
        return broken("scene " + std::to_string(scene) + (options.scene >= 0 ? "" : " (the file's default)") +
                      " does not exist (the file has " + std::to_string(scenes) + " scenes)");
    if (scene < 0 && scenes > 0) scene = 0;
    if (scene >= 0) {
        const auto& s = model.scenes[static_cast<std::size_t>(scene)];
        scene_name = s.name;
        return std::pair{s.nodes, indexed("scenes", scene, s.name)};
    }
    // No scenes: every node that is nobody's child.
    std::vector<char> is_child(model.nodes.size(), 0);
    for (const auto& node : model.nodes)
        for (int c : node.children)
            if (c >= 0 && static_cast<std::size_t>(c) < model.nodes.size()) is_child[static_cast<std::size_t>(c)] = 1;
    std::vector<int> roots;
    for (std::size_t i = 0; i < model.nodes.size(); ++i)
        if (!is_child[i]) roots.push_back(static_cast<int>(i));
    if (roots.empty() && !model.nodes.empty())
        return broken("the file has no scenes and every node is some node's child: the node hierarchy has a cycle");
    return std::pair{roots, std::string("the root nodes (the file has no scenes)")};
}

}  // namespace

Status parse_gltf_memory(const std::uint8_t* bytes, std::size_t size, const std::string& base_dir,
                         tinygltf::Model& model, std::string* warnings) {
    if (bytes == nullptr || size == 0) return broken("the glTF data is empty");
    if (size > 0xFFFFFFFFu) return broken("the glTF data is larger than 4 GiB");
    tinygltf::TinyGLTF gltf;
    gltf.SetImageLoader(keep_encoded, &model);
    std::string err, warn;
    const bool binary = size >= 4 && bytes[0] == 'g' && bytes[1] == 'l' && bytes[2] == 'T' && bytes[3] == 'F';
    const bool parsed =
        binary ? gltf.LoadBinaryFromMemory(&model, &err, &warn, bytes, static_cast<unsigned>(size), base_dir)
               : gltf.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes),
                                          static_cast<unsigned>(size), base_dir);
    if (warnings) *warnings = one_line(warn);
    if (!parsed) {
        // tinygltf rejects Draco-compressed files (accessors without buffer
        // views) before the host sees them: say why in the host's words.
        const std::string_view text(reinterpret_cast<const char*>(bytes), size);
        const bool draco = text.find("KHR_draco_mesh_compression") != std::string_view::npos;
        return broken(std::string(binary ? "glb" : "glTF") + " rejected by tinygltf: " +
                      (err.empty() ? std::string("no reason given") : one_line(err)) +
                      (draco ? " (the file uses KHR_draco_mesh_compression, which the scene host does not decode)"
                             : ""));
    }
    return Ok{};
}

Result<SceneDescription> describe_scene(const tinygltf::Model& model, const LoadOptions& options) {
    SceneDescription out;
    auto roots = pick_roots(model, options, out.scene_name);
    if (!roots) return roots.error();
    auto walked = walk_nodes(model, roots->first, roots->second);
    if (!walked) return walked.error();
    Builder builder(model, out);
    for (const auto& node : *walked)
        if (auto s = builder.add_node(node); !s) return s.error();
    builder.finish();
    return out;
}

Result<std::vector<int>> scene_roots(const tinygltf::Model& model, const LoadOptions& options) {
    std::string name;
    auto roots = pick_roots(model, options, name);
    if (!roots) return roots.error();
    return std::move(roots->first);
}

Result<SceneDescription> load_scene_memory(const std::uint8_t* bytes, std::size_t size,
                                           const std::string& base_dir, const LoadOptions& options) {
    tinygltf::Model model;
    if (auto parsed = parse_gltf_memory(bytes, size, base_dir, model, nullptr); !parsed) return parsed.error();
    return describe_scene(model, options);
}

Status parse_gltf_file(const std::string& path, tinygltf::Model& model, std::string* warnings) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        return make_error(ErrorCode::file_not_found, "scene file '" + path + "' does not exist");
    std::ifstream in(path, std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof())
        return make_error(ErrorCode::file_unreadable, "scene file '" + path + "' could not be read");
    const std::string base_dir = std::filesystem::path(path).parent_path().string();
    auto parsed = parse_gltf_memory(bytes.data(), bytes.size(), base_dir, model, warnings);
    if (!parsed) return make_error(parsed.error().code, path + ": " + parsed.error().message);
    return Ok{};
}

Result<SceneDescription> load_scene_file(const std::string& path, const LoadOptions& options) {
    tinygltf::Model model;
    if (auto parsed = parse_gltf_file(path, model, nullptr); !parsed) return parsed.error();
    auto scene = describe_scene(model, options);
    if (!scene) return make_error(scene.error().code, path + ": " + scene.error().message);
    return scene;
}

}  // namespace lucid::scene

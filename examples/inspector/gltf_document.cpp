#include "examples/inspector/gltf_document.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/matrix_decompose.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "examples/scene_host/gltf_writer.hpp"
#include "examples/scene_host/node_walk.hpp"
#include "examples/scene_host/scene_loader.hpp"

namespace lucid::inspector {
namespace {

constexpr std::size_t unreachable = static_cast<std::size_t>(-1);

Error bad(std::string message) { return make_error(ErrorCode::invalid_argument, std::move(message)); }

bool finite(const glm::dvec4& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w); }

const char* property_name(Property p) {
    switch (p) {
        case Property::name: return "name";
        case Property::translation: return "translation";
        case Property::rotation: return "rotation";
        case Property::scale: return "scale";
        case Property::base_color: return "baseColorFactor";
        case Property::material_name: return "name";
    }
    return "property";
}

}  // namespace

GltfDocument::~GltfDocument() = default;

Result<std::unique_ptr<GltfDocument>> GltfDocument::open(const std::string& path) {
    tinygltf::Model model;
    std::string warning;
    if (auto parsed = scene::parse_gltf_file(path, model, &warning); !parsed) return parsed.error();
    auto doc = from_model(std::move(model), path);
    if (!doc) return make_error(doc.error().code, path + ": " + doc.error().message);
    if (!warning.empty()) (*doc)->warnings_.insert((*doc)->warnings_.begin(), "tinygltf: " + warning);
    return doc;
}

Result<std::unique_ptr<GltfDocument>> GltfDocument::from_model(tinygltf::Model model, std::string path) {
    auto doc = std::unique_ptr<GltfDocument>(new GltfDocument());
    doc->model_ = std::make_unique<tinygltf::Model>(std::move(model));
    doc->path_ = std::move(path);
    auto described = scene::describe_scene(*doc->model_);
    if (!described) return described.error();
    doc->scene_ = std::move(described).value();
    if (!doc->scene_.warning.empty()) doc->warnings_.push_back(doc->scene_.warning);
    if (auto ok = doc->index_model(); !ok) return ok.error();
    return doc;
}

Status GltfDocument::index_model() {
    const std::size_t n = model_->nodes.size();
    parent_.assign(n, -1);
    world_.assign(n, glm::dmat4(1.0));
    reached_.assign(n, 0);
    draw_items_.assign(n, {});
    scene_node_.assign(n, -1);
    auto roots = scene::scene_roots(*model_);
    if (!roots) return roots.error();
    roots_ = *roots;
    auto walked = scene::walk_nodes(*model_, roots_, "the active scene");
    if (!walked) return walked.error();
    for (const auto& w : *walked) {
        const auto i = static_cast<std::size_t>(w.node);
        parent_[i] = w.parent;
        world_[i] = w.world;
        reached_[i] = 1;
    }
    for (std::size_t d = 0; d < scene_.draw_items.size(); ++d)
        draw_items_[static_cast<std::size_t>(scene_.draw_items[d].node)].push_back(d);
    // The description numbers the materials the scene reaches in the order
    // met; its primitives' labels ("meshes[2].primitives[0]") lead back to the file's.
    scene_material_.assign(model_->materials.size(), -1);
    for (const auto& p : scene_.primitives) {
        int mesh = -1, prim = -1;
        if (std::sscanf(p.label.c_str(), "meshes[%d].primitives[%d]", &mesh, &prim) != 2 || p.material < 0) continue;
        if (mesh < 0 || static_cast<std::size_t>(mesh) >= model_->meshes.size()) continue;
        const auto& primitives = model_->meshes[static_cast<std::size_t>(mesh)].primitives;
        if (prim < 0 || static_cast<std::size_t>(prim) >= primitives.size()) continue;
        const int file = primitives[static_cast<std::size_t>(prim)].material;
        if (file >= 0 && static_cast<std::size_t>(file) < scene_material_.size()) scene_material_[static_cast<std::size_t>(file)] = p.material;
    }
    for (std::size_t s = 0; s < scene_.nodes.size(); ++s) scene_node_[static_cast<std::size_t>(scene_.nodes[s].node)] = static_cast<int>(s);
    return Ok{};
}

Status GltfDocument::save_as(const std::string& path) {
    if (auto ok = scene::write_gltf_file(*model_, path); !ok) return ok;
    path_ = path;
    saved_depth_ = undo_.size();
    sealed_ = true;
    return Ok{};
}

const std::vector<int>& GltfDocument::children_of(int node) const {
    return model_->nodes[static_cast<std::size_t>(node)].children;
}

NodeKind GltfDocument::kind_of(int node) const {
    const auto& n = model_->nodes[static_cast<std::size_t>(node)];
    if (n.mesh >= 0) return NodeKind::mesh;
    if (n.camera >= 0) return NodeKind::camera;
    return NodeKind::empty;
}

std::string GltfDocument::display_name(int node) const {
    const auto& name = model_->nodes[static_cast<std::size_t>(node)].name;
    return name.empty() ? "Node " + std::to_string(node) : name;
}

NodeTransform GltfDocument::transform_of(int node) const {
    const auto& n = model_->nodes[static_cast<std::size_t>(node)];
    NodeTransform t;
    if (n.matrix.size() == 16) {
        glm::dvec3 skew;
        glm::dvec4 perspective;
        glm::decompose(glm::make_mat4(n.matrix.data()), t.scale, t.rotation, t.translation, skew, perspective);
        return t;
    }
    if (n.translation.size() == 3) t.translation = {n.translation[0], n.translation[1], n.translation[2]};
    if (n.rotation.size() == 4) t.rotation = glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    if (n.scale.size() == 3) t.scale = {n.scale[0], n.scale[1], n.scale[2]};
    return t;
}

scene::SceneBounds GltfDocument::bounds_of(int node) const {
    scene::SceneBounds b;
    std::vector<int> stack{node};
    while (!stack.empty()) {
        const int at = stack.back();
        stack.pop_back();
        for (std::size_t d : draw_items_[static_cast<std::size_t>(at)]) {
            const auto& item = scene_.draw_items[d];
            const auto& p = scene_.primitives[static_cast<std::size_t>(item.primitive)];
            if (p.indices.empty()) continue;
            for (int corner = 0; corner < 8; ++corner) {
                const glm::dvec3 local((corner & 1) ? p.local_max.x : p.local_min.x,
                                       (corner & 2) ? p.local_max.y : p.local_min.y,
                                       (corner & 4) ? p.local_max.z : p.local_min.z);
                const glm::dvec3 world(world_[static_cast<std::size_t>(at)] * glm::dvec4(local, 1.0));
                if (b.empty) b.min = b.max = world, b.empty = false;
                b.min = glm::min(b.min, world);
                b.max = glm::max(b.max, world);
            }
        }
        for (int c : children_of(at)) stack.push_back(c);
    }
    return b;
}

std::vector<int> GltfDocument::materials_of(int node) const {
    std::vector<int> out;
    const int mesh = model_->nodes[static_cast<std::size_t>(node)].mesh;
    if (mesh < 0 || static_cast<std::size_t>(mesh) >= model_->meshes.size()) return out;
    for (const auto& p : model_->meshes[static_cast<std::size_t>(mesh)].primitives) out.push_back(p.material);
    return out;
}

Status GltfDocument::check_node(int node) const {
    if (node < 0 || static_cast<std::size_t>(node) >= model_->nodes.size())
        return bad("node " + std::to_string(node) + " does not exist (the file has " +
                   std::to_string(model_->nodes.size()) + ")");
    return Ok{};
}

GltfDocument::NodeFields GltfDocument::fields_of(int node) const {
    const auto& n = model_->nodes[static_cast<std::size_t>(node)];
    return {n.name, n.translation, n.rotation, n.scale, n.matrix};
}

Result<Change> GltfDocument::set_name(int node, const std::string& name) {
    if (auto ok = check_node(node); !ok) return ok.error();
    Edit e{Property::name, node, fields_of(node), fields_of(node), {}, {}};
    e.node_after.name = name;
    return record(std::move(e));
}

namespace {
// A matrix node stays a matrix node (the file keeps its own form): the
// edited TRS composed back into it.
void keep_form(std::vector<double>& m, const NodeTransform& t) {
    if (m.empty()) return;
    const glm::dmat4 composed = glm::translate(glm::dmat4(1.0), t.translation) * glm::mat4_cast(t.rotation) *
                                glm::scale(glm::dmat4(1.0), t.scale);
    const double* v = glm::value_ptr(composed);
    m.assign(v, v + 16);
}
}  // namespace

Result<Change> GltfDocument::set_translation(int node, const glm::dvec3& v) {
    if (auto ok = check_node(node); !ok) return ok.error();
    if (!finite(glm::dvec4(v, 0.0))) return bad("a translation must be finite");
    Edit e{Property::translation, node, fields_of(node), fields_of(node), {}, {}};
    auto& a = e.node_after;
    if (!a.matrix.empty()) {
        // Exact: a matrix's translation is its last column.
        for (int i = 0; i < 3; ++i) a.matrix[static_cast<std::size_t>(12 + i)] = v[i];
    } else {
        a.translation = {v.x, v.y, v.z};
    }
    return record(std::move(e));
}

Result<Change> GltfDocument::set_rotation(int node, const glm::dquat& q) {
    if (auto ok = check_node(node); !ok) return ok.error();
    const double len = glm::length(q);
    if (!std::isfinite(len) || !(len > 1e-12)) return bad("a rotation must be a finite, non-zero quaternion");
    const glm::dquat u = q / len;
    Edit e{Property::rotation, node, fields_of(node), fields_of(node), {}, {}};
    auto& a = e.node_after;
    NodeTransform t = transform_of(node);
    t.rotation = u;
    if (!a.matrix.empty()) keep_form(a.matrix, t);
    else a.rotation = {u.x, u.y, u.z, u.w};  // glTF's order
    return record(std::move(e));
}

Result<Change> GltfDocument::set_scale(int node, const glm::dvec3& v) {
    if (auto ok = check_node(node); !ok) return ok.error();
    if (!finite(glm::dvec4(v, 0.0))) return bad("a scale must be finite");
    Edit e{Property::scale, node, fields_of(node), fields_of(node), {}, {}};
    auto& a = e.node_after;
    NodeTransform t = transform_of(node);
    t.scale = v;
    if (!a.matrix.empty()) keep_form(a.matrix, t);
    else a.scale = {v.x, v.y, v.z};
    return record(std::move(e));
}

Result<Change> GltfDocument::set_base_color(int material, const glm::dvec4& rgba) {
    if (material < 0 || static_cast<std::size_t>(material) >= model_->materials.size())
        return bad("material " + std::to_string(material) + " does not exist (the file has " +
                   std::to_string(model_->materials.size()) + ")");
    if (!finite(rgba)) return bad("a base colour must be finite");
    const glm::dvec4 c = glm::clamp(rgba, 0.0, 1.0);
    Edit e{Property::base_color, material, {}, {}, model_->materials[static_cast<std::size_t>(material)].pbrMetallicRoughness.baseColorFactor, {c.r, c.g, c.b, c.a}};
    return record(std::move(e));
}

Result<Change> GltfDocument::set_material_name(int material, const std::string& name) {
    if (material < 0 || static_cast<std::size_t>(material) >= model_->materials.size())
        return bad("material " + std::to_string(material) + " does not exist (the file has " +
                   std::to_string(model_->materials.size()) + ")");
    Edit e{Property::material_name, material, {}, {}, {}, {}};
    e.material_name_before = model_->materials[static_cast<std::size_t>(material)].name;
    e.material_name_after = name;
    return record(std::move(e));
}

Result<Change> GltfDocument::record(Edit edit) {
    auto change = apply(edit, true);
    if (!change) return change.error();
    Edit* last = undo_.empty() ? nullptr : &undo_.back();
    if (!sealed_ && last && last->property == edit.property && last->index == edit.index) {
        last->node_after = std::move(edit.node_after);  // one step: the first old value, the last new one
        last->color_after = std::move(edit.color_after);
        last->material_name_after = std::move(edit.material_name_after);
    } else {
        if (saved_depth_ != unreachable && saved_depth_ > undo_.size()) saved_depth_ = unreachable;
        undo_.push_back(std::move(edit));
        sealed_ = false;
    }
    redo_.clear();
    return change;
}

Result<Change> GltfDocument::undo() {
    if (undo_.empty()) return bad("nothing to undo");
    auto change = apply(undo_.back(), false);
    if (!change) return change.error();
    redo_.push_back(std::move(undo_.back()));
    undo_.pop_back();
    sealed_ = true;
    return change;
}

Result<Change> GltfDocument::redo() {
    if (redo_.empty()) return bad("nothing to redo");
    auto change = apply(redo_.back(), true);
    if (!change) return change.error();
    undo_.push_back(std::move(redo_.back()));
    redo_.pop_back();
    sealed_ = true;
    return change;
}

Result<Change> GltfDocument::apply(const Edit& edit, bool forward) {
    Change change;
    change.property = edit.property;
    change.index = edit.index;
    if (edit.property == Property::material_name) {
        auto& m = model_->materials[static_cast<std::size_t>(edit.index)];
        m.name = forward ? edit.material_name_after : edit.material_name_before;
        change.scene_material = scene_material_[static_cast<std::size_t>(edit.index)];
        if (change.scene_material >= 0) scene_.materials[static_cast<std::size_t>(change.scene_material)].name = m.name;
        change.description = "name of materials[" + std::to_string(edit.index) + "]" +
                             (m.name.empty() ? "" : " ('" + m.name + "')");
        return change;
    }
    if (edit.property == Property::base_color) {
        auto& m = model_->materials[static_cast<std::size_t>(edit.index)];
        m.pbrMetallicRoughness.baseColorFactor = forward ? edit.color_after : edit.color_before;
        const auto& f = m.pbrMetallicRoughness.baseColorFactor;
        change.scene_material = scene_material_[static_cast<std::size_t>(edit.index)];
        if (change.scene_material >= 0 && f.size() == 4)
            scene_.materials[static_cast<std::size_t>(change.scene_material)].base_color_factor =
                glm::vec4(glm::dvec4(f[0], f[1], f[2], f[3]));
        change.description = std::string(property_name(edit.property)) + " of materials[" +
                             std::to_string(edit.index) + "]" + (m.name.empty() ? "" : " ('" + m.name + "')");
        return change;
    }
    const NodeFields& f = forward ? edit.node_after : edit.node_before;
    auto& n = model_->nodes[static_cast<std::size_t>(edit.index)];
    const NodeFields keep = fields_of(edit.index);
    n.name = f.name;
    n.translation = f.translation;
    n.rotation = f.rotation;
    n.scale = f.scale;
    n.matrix = f.matrix;
    if (edit.property != Property::name) {
        if (auto local = scene::local_transform(*model_, edit.index); !local) {
            n.name = keep.name, n.translation = keep.translation, n.rotation = keep.rotation;
            n.scale = keep.scale, n.matrix = keep.matrix;
            return local.error();
        }
        change.moved = refresh_worlds(edit.index);
    }
    if (const int s = scene_node_[static_cast<std::size_t>(edit.index)]; s >= 0)
        scene_.nodes[static_cast<std::size_t>(s)].name = n.name;
    change.description = std::string(property_name(edit.property)) + " of " + scene::node_label(*model_, edit.index);
    return change;
}

std::vector<std::size_t> GltfDocument::refresh_worlds(int node) {
    std::vector<std::size_t> moved;
    if (!in_scene(node)) return moved;
    std::vector<int> stack{node};
    while (!stack.empty()) {
        const int at = stack.back();
        stack.pop_back();
        const auto i = static_cast<std::size_t>(at);
        const int parent = parent_[i];
        auto local = scene::local_transform(*model_, at);  // checked for the edited node; others unchanged
        world_[i] = (parent >= 0 ? world_[static_cast<std::size_t>(parent)] : glm::dmat4(1.0)) *
                    (local ? *local : glm::dmat4(1.0));
        if (scene_node_[i] >= 0) scene_.nodes[static_cast<std::size_t>(scene_node_[i])].world = world_[i];
        for (std::size_t d : draw_items_[i]) {
            scene_.draw_items[d].world = world_[i];
            moved.push_back(d);
        }
        for (int c : children_of(at)) stack.push_back(c);
    }
    return moved;
}

}  // namespace lucid::inspector

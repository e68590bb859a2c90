// Draws a SceneDescription with OpenGL 4.5 (DSA) into whatever framebuffer is
// bound: depth test, back-face culling (except double-sided materials), one
// directional light plus ambient on baseColorFactor * baseColorTexture, the
// texture decoded from sRGB by the GL and the result encoded back to sRGB in
// the shader (for an ordinary RGBA8 framebuffer). The GL state it changes is
// restored after each draw, so Lucid's HUD can follow.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <lucid/text/error.hpp>

#include "examples/scene_host/scene.hpp"
#include "examples/scene_host/scene_shading.hpp"

namespace lucid::scene {

struct SceneFrame {
    // The view is double: view * model is formed in double and only then
    // converted to float, so coordinates far from the origin stay steady.
    glm::dmat4 view{1.0};
    glm::mat4 projection{1.0f};
    int x = 0, y = 0, width = 0, height = 0;  // the viewport
    SceneLight light;
    // Inspectors: the node whose primitives are tinted with `highlight`
    // (-1: none), and every edge drawn again in `wire_color` over the faces.
    int highlight_node = -1;
    glm::vec4 highlight{1.0f, 0.55f, 0.1f, 0.45f};  // rgb and how much of it
    bool wireframe = false;
    glm::vec3 wire_color{0.05f, 0.05f, 0.05f};
};

class SceneRenderer {
public:
    // Uploads the description. Needs a current GL 4.5 context.
    static Result<SceneRenderer> create(const SceneDescription& scene);

    SceneRenderer(SceneRenderer&& other) noexcept;
    SceneRenderer& operator=(SceneRenderer&&) = delete;
    SceneRenderer(const SceneRenderer&) = delete;
    ~SceneRenderer();

    // Draws every draw item; the framebuffer is not cleared (the caller
    // clears colour and depth, so that it owns the background).
    Status draw(const SceneFrame& frame);

    // Each drawn pixel's node index + 1 into an R32UI colour attachment
    // (0: background), for picking: the bound framebuffer is the caller's.
    Status draw_ids(const SceneFrame& frame);

    // Edits in place (an inspector): draw item `item` of the description
    // moves to `world`; material `material` takes a new base colour factor.
    Status set_world(std::size_t item, const glm::dmat4& world);
    Status set_material_factor(std::size_t material, const glm::vec4& factor);

    int last_draw_calls() const { return draw_calls_; }
    std::size_t uploaded_bytes() const { return uploaded_bytes_; }

private:
    SceneRenderer() = default;
    struct Item {
        glm::dmat4 world;
        bool mirrored;  // negative determinant: front faces wind the other way
        std::int32_t base_vertex;
        std::uint32_t first_index, index_count;
        int material;
        int node;
    };
    struct Material {
        glm::vec4 factor;
        std::uint32_t texture;  // a white texel when the material has none
        bool double_sided;
    };
    void release();
    void draw_items(const SceneFrame& frame, bool wire_pass);

    std::uint32_t id_program_ = 0;
    int u_id_model_view_ = -1, u_id_projection_ = -1, u_id_ = -1, u_highlight_ = -1;
    std::uint32_t program_ = 0, vao_ = 0, vertex_buffer_ = 0, index_buffer_ = 0, white_ = 0;
    std::vector<std::uint32_t> textures_;  // each with its glTF sampler's parameters
    std::vector<Material> materials_;  // the default material last
    std::vector<Item> items_;
    std::vector<int> item_of_draw_;  // description's draw item -> items_ index, -1: nothing to draw
    int draw_calls_ = 0;
    std::size_t uploaded_bytes_ = 0;
    int u_model_view_ = -1, u_normal_ = -1, u_projection_ = -1, u_factor_ = -1, u_light_dir_ = -1,
        u_light_color_ = -1, u_ambient_ = -1;
};

}  // namespace lucid::scene

// lucid-inspector on a generated glTF file of 10 or 100,000 nodes (Arg:
// the node count): groups at the top level (250 groups of 399 nodes at
// 100,000; 2 of 4 at 10), every fourth node of a group drawing one small
// shared mesh, every node with its own translation. The file is written
// once per size as a .glb into the temporary folder (removed at exit), then:
//
//   BM_InspectorOpen        InspectorApp::open(path), the real inspector
//                           path: parse, describe, index the document, the
//                           scene renderer's buffers, the tree's items (the
//                           groups expanded), the first frame drawn.
//   BM_InspectorDocumentOpen GltfDocument::open alone (no GL, no UI): parse,
//                           describe, index; the rest of BM_InspectorOpen
//                           is GL buffers, the tree and the first frame.
//   BM_InspectorScrollTree  one inspector frame (layout, paint, the UI's one
//                           draw call, glFinish) after the tree is scrolled
//                           by a page (wrapping at the end). Ten nodes fit
//                           in the tree without scrolling: their frame is
//                           forced, the same work without the rebinding
//                           (counter scrolled: the share of frames that
//                           scrolled).
//   BM_InspectorSelectNode  one inspector frame after a node is selected in
//                           the tree: the properties panel refilled, the
//                           highlight moved (so the 3D scene is drawn again).
//
// Counters: ui_bytes_uploaded, ui_instances (the renderer's, of the UI
// frame), scene_drawn (frames that also drew the 3D scene, per iteration),
// tree_rows (the visible rows the list scrolls through); for a selection,
// select_ms (InspectorUi::select_node: tree, properties) and frame_ms (the
// frame after it, to glFinish), wall times.
//
//   build/bench/bench_inspector --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// On machines without a GPU this is Mesa llvmpipe: the GL work (the UI's
// draw, the scene when it is drawn) is software rasterization on the CPU.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>

#include <epoxy/gl.h>
#include <tiny_gltf.h>

#include "examples/inspector/inspector_app.hpp"
#include "examples/scene_host/gltf_writer.hpp"
#include <lucid/gfx/offscreen_render.hpp>
#include <lucid/widgets/list_view.hpp>
#include <lucid/widgets/tree_view.hpp>

using namespace lucid;
using namespace lucid::inspector;

namespace {

constexpr int width = 1280, height = 800;

// A realistic hierarchy of `nodes` nodes; the path of its .glb.
// The generated files, removed when the program ends.
struct GeneratedFiles {
    std::map<int, std::string> paths;
    ~GeneratedFiles() {
        std::error_code ignored;
        for (const auto& [n, path] : paths) std::filesystem::remove(path, ignored);
    }
};

std::string generated_file(int nodes) {
    static GeneratedFiles files;
    auto& made = files.paths;
    if (auto it = made.find(nodes); it != made.end()) return it->second;
    tinygltf::Model m;
    m.asset.version = "2.0";
    m.asset.generator = "bench_inspector";
    // One triangle: three float positions.
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    tinygltf::Buffer buffer;
    buffer.data.resize(sizeof positions);
    std::memcpy(buffer.data.data(), positions, sizeof positions);
    m.buffers.push_back(buffer);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteLength = sizeof positions;
    view.target = TINYGLTF_TARGET_ARRAY_BUFFER;
    m.bufferViews.push_back(view);
    tinygltf::Accessor acc;
    acc.bufferView = 0;
    acc.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    acc.count = 3;
    acc.type = TINYGLTF_TYPE_VEC3;
    acc.minValues = {0, 0, 0};
    acc.maxValues = {1, 1, 0};
    m.accessors.push_back(acc);
    tinygltf::Material material;
    material.name = "Shared";
    m.materials.push_back(material);
    tinygltf::Primitive prim;
    prim.attributes["POSITION"] = 0;
    prim.material = 0;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.name = "Triangle";
    mesh.primitives.push_back(prim);
    m.meshes.push_back(mesh);

    const int groups = nodes >= 1000 ? 250 : 2;
    const int per_group = nodes / groups - 1;
    tinygltf::Scene scene;
    m.nodes.reserve(static_cast<std::size_t>(nodes));
    for (int g = 0; g < groups; ++g) {
        tinygltf::Node group;
        group.name = "Group " + std::to_string(g);
        group.translation = {double(g % 16) * 40.0, 0.0, double(g / 16) * 40.0};
        const int first = static_cast<int>(m.nodes.size()) + 1;
        for (int c = 0; c < per_group; ++c) group.children.push_back(first + c);
        scene.nodes.push_back(static_cast<int>(m.nodes.size()));
        m.nodes.push_back(group);
        for (int c = 0; c < per_group; ++c) {
            tinygltf::Node n;
            n.name = "Part " + std::to_string(g) + "." + std::to_string(c);
            n.translation = {double(c % 20), double(c / 20), 0.0};
            if (c % 4 == 0) n.mesh = 0;
            m.nodes.push_back(n);
        }
    }
    m.scenes.push_back(scene);
    m.defaultScene = 0;
    const std::string path =
        (std::filesystem::temp_directory_path() / ("lucid_bench_inspector_" + std::to_string(nodes) + ".glb")).string();
    if (auto ok = scene::write_gltf_file(m, path); !ok) {
        std::fprintf(stderr, "bench_inspector: %s\n", ok.error().message.c_str());
        return {};
    }
    made[nodes] = path;
    return path;
}

struct Bench {
    std::unique_ptr<HeadlessSession> gl;
    std::optional<RenderTarget> target;
    std::unique_ptr<InspectorApp> app;
    DrawList list;
    std::string error;

    explicit Bench(int nodes, bool open_now = true) {
        auto session = HeadlessSession::create();
        if (!session) { error = session.error().message; return; }
        gl = std::move(session).value();
        auto t = RenderTarget::create(width, height, BlendSpace::perceptual);
        if (!t) { error = t.error().message; return; }
        target.emplace(std::move(t).value());
        InspectorOptions options;
        options.width = width;
        options.height = height;
        options.file = generated_file(nodes);
        if (options.file.empty()) { error = "cannot write the generated file"; return; }
        if (!open_now) return;
        auto a = InspectorApp::create(options, nullptr);
        if (!a) { error = a.error().message; return; }
        app = std::move(a).value();
        target->bind();
        if (auto r = frame(true); !r) error = r.error().message;
    }
    Result<FrameResult> frame(bool force = false) {
        auto r = app->frame(list, gl->cache, gl->glyphs, gl->renderer, width, height, force);
        glFinish();
        return r;
    }
    widgets::ListView& tree_list() { return app->ui().scene_tree().list(); }
};

void BM_InspectorOpen(benchmark::State& state) {
    const int nodes = static_cast<int>(state.range(0));
    Bench b(nodes);
    if (!b.error.empty()) return state.SkipWithError(b.error.c_str());
    const std::string path = generated_file(nodes);
    for (auto _ : state) {
        if (auto ok = b.app->open(path); !ok) return state.SkipWithError(ok.error().message.c_str());
        if (auto r = b.frame(true); !r) return state.SkipWithError(r.error().message.c_str());
    }
    state.counters["nodes"] = static_cast<double>(b.app->document()->node_count());
    state.counters["draw_items"] = static_cast<double>(b.app->document()->scene().draw_items.size());
    state.counters["file_bytes"] = static_cast<double>(std::filesystem::file_size(path));
}

// The document alone (no GL, no UI): parse, describe, index.
void BM_InspectorDocumentOpen(benchmark::State& state) {
    const std::string path = generated_file(static_cast<int>(state.range(0)));
    if (path.empty()) return state.SkipWithError("cannot write the generated file");
    for (auto _ : state) {
        auto doc = GltfDocument::open(path);
        if (!doc) return state.SkipWithError(doc.error().message.c_str());
        benchmark::DoNotOptimize(doc);
    }
}

void BM_InspectorScrollTree(benchmark::State& state) {
    Bench b(static_cast<int>(state.range(0)));
    if (!b.error.empty()) return state.SkipWithError(b.error.c_str());
    widgets::ListView& list = b.tree_list();
    for (int warm = 0; warm < 3; ++warm) (void)b.frame();
    double bytes = 0, instances = 0, scenes = 0, scrolled = 0;
    for (auto _ : state) {
        const double page = std::max(1.0, static_cast<double>(list.slot_count() - 1) * list.row_height());
        double next = list.scroll() + page;
        if (next > list.max_scroll() + 0.5) next = 0;
        const bool moves = next != list.scroll();
        scrolled += moves;
        (void)list.set_scroll(next);
        // Ten nodes fit without scrolling: their frame is drawn all the same,
        // the same work as a scrolled one (layout, paint, upload, draw).
        auto r = b.frame(!moves);
        if (!r) return state.SkipWithError(r.error().message.c_str());
        if (!r->drawn) return state.SkipWithError("a scrolled frame drew nothing");
        scenes += r->scene_drawn;
        bytes += static_cast<double>(b.gl->renderer.last_frame().bytes_uploaded());
        instances += static_cast<double>(b.gl->renderer.last_frame().instances);
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["ui_bytes_uploaded"] = bytes / n;
    state.counters["ui_instances"] = instances / n;
    state.counters["scene_drawn"] = scenes / n;
    state.counters["scrolled"] = scrolled / n;
    state.counters["tree_rows"] = static_cast<double>(list.row_count());
}

void BM_InspectorSelectNode(benchmark::State& state) {
    const int nodes = static_cast<int>(state.range(0));
    Bench b(nodes);
    if (!b.error.empty()) return state.SkipWithError(b.error.c_str());
    for (int warm = 0; warm < 3; ++warm) (void)b.frame();
    InspectorUi& ui = b.app->ui();
    // Alternates between nodes of the first group (the top of the tree, on
    // screen): a mesh node and an empty one.
    const int candidates[2] = {1, 2};
    int k = 0;
    double bytes = 0, instances = 0, scenes = 0, select_ns = 0, frame_ns = 0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        ui.select_node(candidates[k++ & 1]);
        const auto t1 = std::chrono::steady_clock::now();
        auto r = b.frame();
        const auto t2 = std::chrono::steady_clock::now();
        select_ns += std::chrono::duration<double, std::nano>(t1 - t0).count();
        frame_ns += std::chrono::duration<double, std::nano>(t2 - t1).count();
        if (!r) return state.SkipWithError(r.error().message.c_str());
        scenes += r->scene_drawn;
        bytes += static_cast<double>(b.gl->renderer.last_frame().bytes_uploaded());
        instances += static_cast<double>(b.gl->renderer.last_frame().instances);
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["ui_bytes_uploaded"] = bytes / n;
    state.counters["ui_instances"] = instances / n;
    state.counters["scene_drawn"] = scenes / n;
    state.counters["draw_items"] = static_cast<double>(b.app->document()->scene().draw_items.size());
    state.counters["select_ms"] = select_ns / n / 1e6;
    state.counters["frame_ms"] = frame_ns / n / 1e6;
}

}  // namespace

BENCHMARK(BM_InspectorOpen)->Arg(10)->Arg(100000)->ArgName("nodes")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_InspectorDocumentOpen)->Arg(10)->Arg(100000)->ArgName("nodes")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_InspectorScrollTree)->Arg(10)->Arg(100000)->ArgName("nodes")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_InspectorSelectNode)->Arg(10)->Arg(100000)->ArgName("nodes")->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();

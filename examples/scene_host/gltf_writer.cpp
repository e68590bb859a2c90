#include "examples/scene_host/gltf_writer.hpp"

#include <tiny_gltf.h>

#include <filesystem>

namespace lucid::scene {
namespace {

std::string base64(const std::vector<unsigned char>& bytes) {
    static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t n = (std::uint32_t(bytes[i]) << 16) |
                                (i + 1 < bytes.size() ? std::uint32_t(bytes[i + 1]) << 8 : 0) |
                                (i + 2 < bytes.size() ? std::uint32_t(bytes[i + 2]) : 0);
        out += digits[(n >> 18) & 63];
        out += digits[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? digits[(n >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? digits[n & 63] : '=';
    }
    return out;
}

// The file's own mime type, else the one its bytes announce.
std::string mime_of(const tinygltf::Image& image) {
    if (!image.mimeType.empty()) return image.mimeType;
    const auto& b = image.image;
    if (b.size() >= 4 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G') return "image/png";
    if (b.size() >= 2 && b[0] == 0xFF && b[1] == 0xD8) return "image/jpeg";
    return "application/octet-stream";
}

// tinygltf asks this for every image not in a buffer view: the kept
// encoded bytes become a data URI. false: the image keeps its own URI.
bool embed_encoded(const std::string*, const std::string*, const tinygltf::Image* image, bool, std::string* out_uri,
                   void*) {
    if (image->image.empty()) return false;
    *out_uri = "data:" + mime_of(*image) + ";base64," + base64(image->image);
    return true;
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return s;
}

}  // namespace

Status write_gltf_file(const tinygltf::Model& model, const std::string& path) {
    const std::filesystem::path p(path);
    const std::string ext = lower(p.extension().string());
    if (ext != ".gltf" && ext != ".glb")
        return make_error(ErrorCode::invalid_argument, "cannot save '" + path + "': the name must end in .gltf or .glb");
    std::error_code ec;
    const auto folder = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
    if (!std::filesystem::is_directory(folder, ec))
        return make_error(ErrorCode::file_unwritable, "cannot save '" + path + "': the folder '" + folder.string() +
                                                          "' does not exist");
    tinygltf::TinyGLTF gltf;
    gltf.SetImageWriter(embed_encoded, nullptr);
    const bool binary = ext == ".glb";
    if (!gltf.WriteGltfSceneToFile(&model, path, /*embedImages=*/true, /*embedBuffers=*/true, /*prettyPrint=*/!binary,
                                   binary))
        return make_error(ErrorCode::file_unwritable, "cannot save '" + path + "': the file could not be written");
    return Ok{};
}

}  // namespace lucid::scene

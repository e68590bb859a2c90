// The GPU instance buffer and its two upload strategies (see
// InstanceUpload): sub-data into a driver-managed buffer, or memcpy into a
// persistently mapped coherent buffer guarded by a fence per frame.
#pragma once

#include <cstddef>
#include <cstdint>

#include <lucid/gfx/renderer.hpp>

namespace lucid {

class InstanceBuffer {
public:
    explicit InstanceBuffer(InstanceUpload mode);
    InstanceBuffer(const InstanceBuffer&) = delete;
    InstanceBuffer& operator=(const InstanceBuffer&) = delete;
    ~InstanceBuffer();

    // Makes room for `bytes`; true when the buffer was re-created (its old
    // contents are gone and everything must be written again).
    bool reserve(std::size_t bytes);
    // Before the first write of a frame: the GPU must be done reading.
    void begin_writes();
    void write(std::size_t offset, const void* data, std::size_t bytes);
    // After the draw that reads the buffer.
    void end_frame();

    std::uint32_t id() const { return buffer_; }

private:
    void release();
    InstanceUpload mode_;
    std::uint32_t buffer_ = 0;
    std::size_t capacity_ = 0;
    void* mapped_ = nullptr;
    void* fence_ = nullptr;  // GLsync of the last draw (persistent mode)
};

}  // namespace lucid

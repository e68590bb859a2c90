#include "gfx/instance_buffer.hpp"

#include <algorithm>
#include <cstring>

#include <epoxy/gl.h>

namespace lucid {

InstanceBuffer::InstanceBuffer(InstanceUpload mode) : mode_(mode) {}

InstanceBuffer::~InstanceBuffer() { release(); }

void InstanceBuffer::release() {
    if (fence_) glDeleteSync(static_cast<GLsync>(fence_));
    if (mapped_) glUnmapNamedBuffer(buffer_);
    if (buffer_) glDeleteBuffers(1, &buffer_);
    fence_ = mapped_ = nullptr;
    buffer_ = 0;
    capacity_ = 0;
}

bool InstanceBuffer::reserve(std::size_t bytes) {
    if (buffer_ && bytes <= capacity_) return false;
    release();
    // Grow by half again so that a slowly growing UI re-creates rarely.
    capacity_ = std::max<std::size_t>(bytes + bytes / 2, 64 * sizeof(Instance));
    glCreateBuffers(1, &buffer_);
    if (mode_ == InstanceUpload::persistent_map) {
        const GLbitfield flags = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
        glNamedBufferStorage(buffer_, static_cast<GLsizeiptr>(capacity_), nullptr, flags);
        mapped_ = glMapNamedBufferRange(buffer_, 0, static_cast<GLsizeiptr>(capacity_), flags);
    } else {
        glNamedBufferData(buffer_, static_cast<GLsizeiptr>(capacity_), nullptr, GL_DYNAMIC_DRAW);
    }
    return true;
}

void InstanceBuffer::begin_writes() {
    if (!fence_) return;
    // The previous draw may still read this memory: wait for it (1 s cap).
    glClientWaitSync(static_cast<GLsync>(fence_), GL_SYNC_FLUSH_COMMANDS_BIT, 1'000'000'000);
    glDeleteSync(static_cast<GLsync>(fence_));
    fence_ = nullptr;
}

void InstanceBuffer::write(std::size_t offset, const void* data, std::size_t bytes) {
    if (bytes == 0) return;
    if (mapped_) std::memcpy(static_cast<char*>(mapped_) + offset, data, bytes);
    else glNamedBufferSubData(buffer_, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
}

void InstanceBuffer::end_frame() {
    if (mode_ == InstanceUpload::persistent_map) fence_ = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
}

}  // namespace lucid

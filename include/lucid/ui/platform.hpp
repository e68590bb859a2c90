// What widgets need from the window system beyond events: the clipboard and
// the cursor shape. lucid/widgets/glfw_adapter.hpp implements it over GLFW;
// MemoryPlatform keeps the clipboard in memory, for headless runs and tests
// (a real clipboard within the process, not a stand-in).
#pragma once

#include <lucid/export.hpp>

#include <string>
#include <string_view>

#include <lucid/ui/event.hpp>

namespace lucid::ui {

class LUCID_API Platform {
public:
    virtual ~Platform() = default;
    virtual std::string clipboard_text() = 0;  // empty when the clipboard holds no text
    virtual void set_clipboard_text(std::string_view utf8) = 0;
    virtual void set_cursor(Cursor cursor) = 0;
};

class MemoryPlatform final : public Platform {
public:
    std::string clipboard_text() override { return clipboard_; }
    void set_clipboard_text(std::string_view utf8) override { clipboard_.assign(utf8); }
    void set_cursor(Cursor cursor) override { cursor_ = cursor; }
    Cursor cursor() const { return cursor_; }

private:
    std::string clipboard_;
    Cursor cursor_ = Cursor::arrow;
};

}  // namespace lucid::ui

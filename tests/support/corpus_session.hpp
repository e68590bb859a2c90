// A test suite that measures lines against the exact reference
// (tools/lucid_report/line_error.hpp): one headless GL session for the
// suite, and each corpus font opened once, by path.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <string>

#include <lucid/gfx/offscreen_render.hpp>
#include "tools/lucid_report/line_error.hpp"

namespace lucid::test {

class CorpusSessionTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        auto created = HeadlessSession::create();
        ASSERT_TRUE(created) << created.error().message;
        session_ = std::move(created).value();
    }
    static void TearDownTestSuite() {
        fonts_.clear();
        session_.reset();
    }
    void SetUp() override { ASSERT_NE(session_, nullptr); }

    static const report::CorpusFont& font(const std::string& path) {
        auto it = fonts_.find(path);
        if (it == fonts_.end()) {
            auto opened = report::CorpusFont::open(path, path);
            EXPECT_TRUE(opened) << opened.error().message;
            if (!opened) std::abort();
            it = fonts_.emplace(path, std::move(opened).value()).first;
        }
        return it->second;
    }

    // One line of `text` in the font at `font_path`, its pen at `pen` px.
    static report::LineCase line_case(const std::string& font_path, double size, double pen,
                                      const report::ColourCase& colours, const std::u32string& text) {
        report::LineCase c;
        c.font = &font(font_path);
        c.size_px = size;
        c.pen_x = pen;
        c.text = text;
        c.foreground = colours.foreground;
        c.background = colours.background;
        return c;
    }

    static inline std::unique_ptr<HeadlessSession> session_;
    static inline std::map<std::string, report::CorpusFont> fonts_;  // by path, opened once
};

}  // namespace lucid::test

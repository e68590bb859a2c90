// Double and triple clicks: presses in quick succession at one place count
// up to three; another button, a pause, a move, a clock running backwards or
// a non-finite value starts afresh.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <lucid/ui/click_counter.hpp>

using namespace lucid::ui;

namespace {
constexpr PointerButton left = PointerButton::left;
}

TEST(ClickCounter, CountsUpToATripleClickThenStartsAgain) {
    ClickCounter c;
    EXPECT_EQ(c.press(left, 10, 10, 1.0), 1);
    EXPECT_EQ(c.press(left, 10, 10, 1.2), 2);
    EXPECT_EQ(c.press(left, 11, 9, 1.4), 3);
    EXPECT_EQ(c.last(), 3);  // what the release reports
    EXPECT_EQ(c.press(left, 11, 9, 1.6), 1);
    EXPECT_EQ(c.press(left, 11, 9, 1.8), 2);
}

TEST(ClickCounter, TheIntervalAndDistanceLimitsAreInclusive) {
    ClickCounter c({.max_interval_s = 0.5, .max_distance = 4.0f, .max_clicks = 3});
    EXPECT_EQ(c.press(left, 0, 0, 2.0), 1);
    EXPECT_EQ(c.press(left, 0, 4, 2.5), 2);    // exactly 0.5 s and 4 units apart
    EXPECT_EQ(c.press(left, 0, 8.5f, 2.6), 1);  // 4.5 units from the last press
    EXPECT_EQ(c.press(left, 0, 8.5f, 3.11), 1);  // 0.51 s later
}

TEST(ClickCounter, AnotherButtonStartsANewSequence) {
    ClickCounter c;
    EXPECT_EQ(c.press(left, 5, 5, 0.0), 1);
    EXPECT_EQ(c.press(PointerButton::right, 5, 5, 0.1), 1);
    EXPECT_EQ(c.press(PointerButton::right, 5, 5, 0.2), 2);
    EXPECT_EQ(c.press(left, 5, 5, 0.3), 1);
}

TEST(ClickCounter, AClockRunningBackwardsStartsANewSequence) {
    ClickCounter c;
    EXPECT_EQ(c.press(left, 5, 5, 10.0), 1);
    EXPECT_EQ(c.press(left, 5, 5, 9.9), 1);
    EXPECT_EQ(c.press(left, 5, 5, 10.0), 2);
}

TEST(ClickCounter, NonFiniteValuesCountAsOneAndBreakTheSequence) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    ClickCounter c;
    EXPECT_EQ(c.press(left, 5, 5, 1.0), 1);
    EXPECT_EQ(c.press(left, 5, 5, nan), 1);
    EXPECT_EQ(c.last(), 1);
    EXPECT_EQ(c.press(left, 5, 5, 1.1), 1);  // nothing valid to continue from
    EXPECT_EQ(c.press(left, inf, 5, 1.2), 1);
    EXPECT_EQ(c.press(left, 5, static_cast<float>(nan), 1.3), 1);
    EXPECT_EQ(c.press(left, 5, 5, 1.4), 1);
    EXPECT_EQ(c.press(left, 5, 5, 1.5), 2);
}

TEST(ClickCounter, ResetMakesTheNextPressASingleClick) {
    ClickCounter c;
    EXPECT_EQ(c.press(left, 5, 5, 1.0), 1);
    c.reset();
    EXPECT_EQ(c.last(), 1);
    EXPECT_EQ(c.press(left, 5, 5, 1.1), 1);
    EXPECT_EQ(c.press(left, 5, 5, 1.2), 2);
}

TEST(ClickCounter, DoubleClickOnlySettingsNeverReportATriple) {
    ClickCounter c({.max_interval_s = 0.4, .max_distance = 2.0f, .max_clicks = 2});
    EXPECT_EQ(c.press(left, 0, 0, 0.0), 1);
    EXPECT_EQ(c.press(left, 0, 0, 0.1), 2);
    EXPECT_EQ(c.press(left, 0, 0, 0.2), 1);
}

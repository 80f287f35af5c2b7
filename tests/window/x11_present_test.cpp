// The X11 image presenter alone, without Vulkan: a GLFW window on Xvfb, a synthetic frame
// put, the window read back from the server. Every pixel must arrive exactly: rows flipped
// (frames are bottom-up, as in GL), channels in the visual's order.
#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>
#include <X11/Xutil.h>

#include <bit>
#include <stdexcept>
#include <vector>

#include "core/error.hpp"
#include "test_display.hpp"
#include "window/x11_image_present.hpp"

namespace {

class X11Present : public testing::Test {
  protected:
    static void SetUpTestSuite() {
        display_ = new crystals::test::TestDisplay();
        ASSERT_TRUE(glfwInit()) << "glfwInit failed on " << display_->name();
    }
    static void TearDownTestSuite() {
        glfwTerminate();
        delete display_;
    }
    void SetUp() override {
        glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
        window_ = glfwCreateWindow(kWidth, kHeight, "x11 present test", nullptr, nullptr);
        ASSERT_NE(window_, nullptr);
    }
    void TearDown() override { glfwDestroyWindow(window_); }

    // Pixel (x, y), y counted from the bottom as in a GL frame.
    static std::vector<uint8_t> pattern(int width, int height) {
        std::vector<uint8_t> rgba(size_t(width) * height * 4);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                uint8_t* p = &rgba[(size_t(y) * width + x) * 4];
                p[0] = uint8_t(x * 4);
                p[1] = uint8_t(y * 8);
                p[2] = uint8_t(255 - x * 2);
                p[3] = 128;  // not shown: X windows have no alpha
            }
        return rgba;
    }

    static constexpr int kWidth = 64, kHeight = 32;
    static crystals::test::TestDisplay* display_;
    GLFWwindow* window_ = nullptr;
};
crystals::test::TestDisplay* X11Present::display_ = nullptr;

TEST_F(X11Present, EveryPixelArrivesFlippedInTheVisualsOrder) {
    crystals::X11ImagePresenter presenter(window_);
    const std::vector<uint8_t> frame = pattern(kWidth, kHeight);
    presenter.present(frame, kWidth, kHeight);

    Display* display = glfwGetX11Display();
    XSync(display, False);
    XImage* shown =
        XGetImage(display, glfwGetX11Window(window_), 0, 0, kWidth, kHeight, AllPlanes, ZPixmap);
    ASSERT_NE(shown, nullptr);
    int wrong = 0;
    for (int row = 0; row < kHeight; ++row)
        for (int x = 0; x < kWidth; ++x) {
            const unsigned long p = XGetPixel(shown, x, row);
            const uint8_t* expected = &frame[(size_t(kHeight - 1 - row) * kWidth + x) * 4];
            auto channel = [&](unsigned long mask) {
                return uint8_t((p & mask) >> std::countr_zero(mask));
            };
            const uint8_t got[3] = {channel(shown->red_mask), channel(shown->green_mask),
                                    channel(shown->blue_mask)};
            for (int c = 0; c < 3; ++c)
                if (got[c] != expected[c] && ++wrong <= 5)
                    ADD_FAILURE() << "pixel " << x << "," << row << " channel " << c << ": "
                                  << int(got[c]) << ", expected " << int(expected[c]);
        }
    XDestroyImage(shown);
    EXPECT_EQ(wrong, 0);
}

TEST_F(X11Present, AFrameSmallerThanItsSizeIsRefused) {
    crystals::X11ImagePresenter presenter(window_);
    const std::vector<uint8_t> frame(16);
    EXPECT_THROW(presenter.present(frame, kWidth, kHeight), crystals::Error);
}

}  // namespace

// The X11 image presenter alone, without Vulkan: a GLFW window on Xvfb, a synthetic frame
// put, the window read back from the server. Every pixel must arrive exactly: rows flipped
// (frames are bottom-up, as in GL), channels in the visual's order, through MIT-SHM shared
// memory (what Xvfb offers) and through XPutImage (what the presenter is told to use).
#include <gtest/gtest.h>
#include <unistd.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>
#include <X11/Xutil.h>

#include <bit>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/log.hpp"
#include "present/x11_image_present.hpp"
#include "support/captured_log.hpp"
#include "test_display.hpp"
#include "x11_image_lines.hpp"

namespace {

// This process's System V shared-memory segments (/proc/sysvipc/shm): their mode bits, which
// hold SHM_DEST (01000) once removed, waiting for the last detach.
std::vector<unsigned> ownSegmentModes() {
    std::ifstream table("/proc/sysvipc/shm");
    std::string line;
    std::getline(table, line);  // the header
    std::vector<unsigned> modes;
    while (std::getline(table, line)) {
        std::istringstream fields(line);
        long key = 0, id = 0, size = 0, creator = 0;
        unsigned mode = 0;
        fields >> key >> id >> std::oct >> mode >> std::dec >> size >> creator;
        if (creator == getpid()) modes.push_back(mode);
    }
    return modes;
}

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

    // The first `width` x `height` pixels of the window, from the server, against `frame`.
    void expectShown(const std::vector<uint8_t>& frame, int width, int height) {
        Display* display = glfwGetX11Display();
        XImage* shown =
            XGetImage(display, glfwGetX11Window(window_), 0, 0, width, height, AllPlanes, ZPixmap);
        ASSERT_NE(shown, nullptr);
        int wrong = 0;
        for (int row = 0; row < height; ++row)
            for (int x = 0; x < width; ++x) {
                const unsigned long p = XGetPixel(shown, x, row);
                const uint8_t* expected = &frame[(size_t(height - 1 - row) * width + x) * 4];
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

    static constexpr int kWidth = 64, kHeight = 32;
    static crystals::test::TestDisplay* display_;
    GLFWwindow* window_ = nullptr;
    crystals::test::CapturedLog log_{crystals::LogLevel::Info};
};
crystals::test::TestDisplay* X11Present::display_ = nullptr;

// The parameter: shared memory (true) or XPutImage, forced.
class X11PresentPath : public X11Present, public testing::WithParamInterface<bool> {
  protected:
    std::string plainBecause() const { return GetParam() ? "" : "the test asks for XPutImage"; }
};

TEST_P(X11PresentPath, EveryPixelArrivesFlippedInTheVisualsOrder) {
    crystals::X11ImagePresenter presenter(window_, log_.log(), plainBecause());
    EXPECT_EQ(presenter.sharedMemory(), GetParam()) << log_.text();
    const std::vector<uint8_t> frame = pattern(kWidth, kHeight);
    presenter.present(frame, kWidth, kHeight);
    presenter.finish();
    expectShown(frame, kWidth, kHeight);
}

// Frames of another size, then back (the shared-memory segments made again each time), and
// more frames than segments: each one arrives whole.
TEST_P(X11PresentPath, FramesOfChangingSizesArriveWhole) {
    crystals::X11ImagePresenter presenter(window_, log_.log(), plainBecause());
    const std::pair<int, int> sizes[] = {{kWidth, kHeight}, {40, 20}, {kWidth, kHeight}};
    for (const auto& [w, h] : sizes) {
        std::vector<uint8_t> frame = pattern(w, h);
        for (int i = 0; i < 3; ++i) {
            frame[0] = uint8_t(i);  // a different frame each time
            presenter.present(frame, w, h);
        }
        presenter.finish();
        expectShown(frame, w, h);
    }
    EXPECT_EQ(presenter.sharedMemory(), GetParam()) << log_.text();
}

TEST_P(X11PresentPath, AFrameSmallerThanItsSizeIsRefused) {
    crystals::X11ImagePresenter presenter(window_, log_.log(), plainBecause());
    const std::vector<uint8_t> frame(16);
    EXPECT_THROW(presenter.present(frame, kWidth, kHeight), crystals::Error);
}

INSTANTIATE_TEST_SUITE_P(Path, X11PresentPath, testing::Values(true, false),
                         [](const testing::TestParamInfo<bool>& info) {
                             return info.param ? "shm" : "xputimage";
                         });

// Xvfb offers MIT-SHM: the presenter takes it and says so once; told not to, it says why.
TEST_F(X11Present, SharedMemoryOnXvfbAndXPutImageWhenAsked) {
    {
        crystals::X11ImagePresenter presenter(window_, log_.log());
        EXPECT_TRUE(presenter.sharedMemory()) << log_.text();
    }
    {
        crystals::X11ImagePresenter presenter(window_, log_.log(), "CRYSTALS_X11_SHM=0");
        EXPECT_FALSE(presenter.sharedMemory());
    }
    const std::string text = log_.text();
    EXPECT_NE(text.find(crystals::test::kShmLine), std::string::npos) << text;
    EXPECT_NE(text.find(crystals::test::kForcedPutImageLine), std::string::npos) << text;
}

// Two segments, removed as soon as the server attached them (a crash leaves none behind),
// two again after a resize (the old ones freed), none once the presenter is gone.
TEST_F(X11Present, SegmentsAreRemovedAtOnceAndFreedOnResizeAndExit) {
    const size_t before = ownSegmentModes().size();
    {
        crystals::X11ImagePresenter presenter(window_, log_.log());
        ASSERT_TRUE(presenter.sharedMemory()) << log_.text();
        presenter.present(pattern(kWidth, kHeight), kWidth, kHeight);
        presenter.finish();
        for (int size : {kWidth, kWidth / 2}) {
            presenter.present(pattern(size, kHeight), size, kHeight);
            presenter.finish();
            const std::vector<unsigned> modes = ownSegmentModes();
            EXPECT_EQ(modes.size(), before + 2) << "at width " << size;
            for (const unsigned mode : modes) EXPECT_TRUE(mode & 01000) << std::oct << mode;
        }
    }
    EXPECT_EQ(ownSegmentModes().size(), before);
}

}  // namespace

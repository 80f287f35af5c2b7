// The window's frames against headless renders of the same frames: the first frame, the
// animation and effect keys, the headless program's options, --frames/--out and --events, the
// camera under a held arrow key. Each test once per presentation (window_test.cpp).
#include "window_fixture.hpp"

namespace {

using namespace window_tests;

TEST_P(Window, FirstFrameMatchesHeadless) {
    const auto r = run("first_frame", {"--size", kSize, "--script", "P@0,Escape@1"});
    expectClean(r);
    ASSERT_EQ(r.shots.size(), 1u) << r.log;
    EXPECT_EQ(sizeOf(r.shots[0]), kSize);
    EXPECT_TRUE(std::regex_search(r.paths[0].filename().string(),
                                  std::regex(R"(^crystals-\d{8}-\d{6}-\d{3}\.png$)")))
        << r.paths[0];
    expectMatch(r.shots[0], headless("first_frame_headless", {"--size", kSize}), "first_frame");
}

// F, G and H as headless --events: the same frames, and each crystal changed where it stands.
TEST_P(Window, AnimationKeysMatchHeadlessEvents) {
    const auto r = run("animations", {"--size", kSize, "--script",
                                      "P@0,F@1,P@16,G@40,P@70,H@100,P@115,Escape@116"});
    expectClean(r);
    ASSERT_EQ(r.shots.size(), 4u) << r.log;
    const std::vector<std::string> events = {"--size", kSize, "--events", "F@1,G@40,H@100"};
    auto at = [&](uint32_t frame) {
        auto args = events;
        args.insert(args.end(), {"--frames", std::to_string(frame + 1)});
        return headless("animations_" + std::to_string(frame), args);
    };
    expectMatch(r.shots[1], at(16), "emerald_risen");
    expectMatch(r.shots[2], at(70), "polyhedron_half");
    expectMatch(r.shots[3], at(115), "torus_quarter");
    // Where each crystal is on the first frame (top-down fractions): emerald in the middle,
    // polyhedron upper left, torus knot lower right.
    EXPECT_GT(changedShare(r.shots[0], r.shots[1], 0.33, 0.25, 0.58, 0.72), 0.1) << "emerald";
    EXPECT_GT(changedShare(r.shots[0], r.shots[2], 0.26, 0.30, 0.46, 0.60), 0.1) << "polyhedron";
    EXPECT_GT(changedShare(r.shots[0], r.shots[3], 0.52, 0.70, 0.78, 1.00), 0.05) << "torus knot";
    // Each key moved only its own crystal: the torus knot's corner is as before F.
    EXPECT_LT(changedShare(r.shots[0], r.shots[1], 0.55, 0.80, 0.78, 1.00), 0.01);
}

// Keys 1, 2 toggle the --effects chain; the enabled ones still chain in order.
TEST_P(Window, EffectKeysToggleTheChain) {
    const auto r = run("effects", {"--size", kSize, "--effects", "invert,blur", "--script",
                                   "P@0,1@1,P@2,2@3,P@4,1@5,P@6,9@7,P@8,Escape@9"});
    expectClean(r);
    ASSERT_EQ(r.shots.size(), 5u) << r.log;
    const auto both = headless("effects_both", {"--size", kSize, "--effects", "invert,blur"});
    const auto blur = headless("effects_blur", {"--size", kSize, "--effects", "blur"});
    const auto none = headless("effects_none", {"--size", kSize});
    const auto invert = headless("effects_invert", {"--size", kSize, "--effects", "invert"});
    expectMatch(r.shots[0], both, "invert_blur");
    expectMatch(r.shots[1], blur, "invert_off");
    expectMatch(r.shots[2], none, "both_off");
    expectMatch(r.shots[3], invert, "invert_on_again");
    expectMatch(r.shots[4], invert, "key_9_without_effect");
    expectDiffer(r.shots[2], r.shots[3], "inverted after the effect key");
}

// The original's options keep their meaning in the window: -a (MSAA), -s, -l, and the long
// options of the headless program; --vsync off takes MAILBOX or IMMEDIATE on lavapipe.
TEST_P(Window, OptionsOfTheHeadlessProgramApply) {
    const std::vector<std::string> view = {"--size", kSize,      "--fov",
                                           "45",     "--camera", "2,0.5,2:-1,-0.2,-1"};
    auto args = view;
    args.insert(args.end(), {"-a", "4", "-s", "50", "-l", "0", "--vsync", "off", "--effects",
                             "invert", "--script", "P@0,Escape@1"});
    const auto r = run("options", args);
    expectClean(r);
    if (present() == "swapchain") {
        EXPECT_TRUE(r.log.find("MAILBOX") != std::string::npos ||
                    r.log.find("IMMEDIATE") != std::string::npos)
            << r.log;
    }
    ASSERT_EQ(r.shots.size(), 1u) << r.log;
    auto reference = view;
    reference.insert(reference.end(), {"--msaa", "4", "--effects", "invert"});
    expectMatch(r.shots[0], headless("options_headless", reference), "options");
}

// The headless program's --frames, --out and --events in the window: it closes by itself after
// --frames, writes the last frame to --out (or every frame to a pattern), and presses the
// --events keys by frame drawn.
TEST_P(Window, FramesOutAndEventsOfTheHeadlessProgram) {
    const auto r = run("frames_out", {"--size", kSize, "--events", "F@1", "--frames", "17", "--out",
                                      "last.png", "--script", "P@0"});
    expectClean(r);
    EXPECT_NE(r.log.find("window: 17 frames presented"), std::string::npos) << r.log;
    ASSERT_TRUE(fs::exists(r.dir / "last.png")) << r.log;
    expectMatch(
        t::loadPng(r.dir / "last.png"),
        headless("frames_out_headless", {"--size", kSize, "--events", "F@1", "--frames", "17"}),
        "frames_out_last");
    ASSERT_EQ(r.shots.size(), 1u) << r.log;
    expectDiffer(r.shots[0], t::loadPng(r.dir / "last.png"), "the emerald rose after F@1");

    const auto p = run("frames_pattern", {"--size", kSize, "--frames", "3", "--out", "f-%d.png"});
    expectClean(p);
    for (int k = 0; k < 3; ++k) {
        const fs::path frame = p.dir / ("f-" + std::to_string(k) + ".png");
        ASSERT_TRUE(fs::exists(frame)) << frame << "\n" << p.log;
        EXPECT_EQ(sizeOf(t::loadPng(frame)), kSize);
    }
    EXPECT_FALSE(fs::exists(p.dir / "f-3.png"));
}

TEST_P(Window, HeldArrowKeyMovesTheCamera) {
    const auto r = run("move", {"--size", kSize, "--script", "P@0,+Up@1,-Up@11,P@12,Escape@13"});
    expectClean(r);
    ASSERT_EQ(r.shots.size(), 2u) << r.log;
    // 10 frames of 1/60 s at 6 units/s: one unit forward, as headless --camera puts it.
    const auto moved = headless(
        "moved", {"--size", kSize, "--camera", "-0.796474,0.797481,-0.307481:0.7,-0.5,0.5"});
    expectMatch(r.shots[1], moved, "moved_forward");
}

}  // namespace

#include <inkwell/compositor/frames.h>

#include <gtest/gtest.h>

using namespace inkwell::compositor;

TEST(Frames, HashRunIsZeroPadded) {
  EXPECT_TRUE(has_frame_pattern("shot.####.exr"));
  EXPECT_EQ(expand_frame("shot.####.exr", 7), "shot.0007.exr");
  EXPECT_EQ(expand_frame("shot.#.exr", 123), "shot.123.exr");
}

TEST(Frames, PrintfPatternIsZeroPadded) {
  EXPECT_TRUE(has_frame_pattern("shot.%04d.exr"));
  EXPECT_EQ(expand_frame("shot.%04d.exr", 42), "shot.0042.exr");
  EXPECT_EQ(expand_frame("shot.%d.exr", 42), "shot.42.exr");
}

TEST(Frames, PlainPathIsUnchanged) {
  EXPECT_FALSE(has_frame_pattern("shot.exr"));
  EXPECT_EQ(expand_frame("shot.exr", 3), "shot.exr");
}

TEST(Frames, RangesAndListsParse) {
  auto f = parse_frame_list("1-3,7,9-10,2");
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(*f, (std::vector<int>{1, 2, 3, 7, 9, 10}));
}

TEST(Frames, BadRangesAreUsageErrors) {
  for (const char* bad : {"", "a", "5-x", "9-3", "1-", "-3"}) {
    auto f = parse_frame_list(bad);
    ASSERT_FALSE(f.ok()) << bad;
    EXPECT_EQ(f.status().kind(), inkwell::ErrorKind::Usage);
    EXPECT_NE(f.status().message().find("--frames"), std::string::npos);
  }
}

// A fixed 32-byte buffer once cut paddings of 32 and more to one name for every frame.
TEST(Frames, AnyPaddingKeepsFramesApart) {
  const std::string w40 = expand_frame("o.%040d.png", 7);
  EXPECT_EQ(w40, "o." + std::string(39, '0') + "7.png");
  EXPECT_EQ(expand_frame("o." + std::string(32, '#') + ".png", 123), "o." + std::string(29, '0') + "123.png");
  EXPECT_NE(expand_frame("o.%032d.png", 1), expand_frame("o.%032d.png", 2));
  EXPECT_TRUE(check_frame_paths("i.%032d.exr", "o.%032d.png", {1, 2, 3}).ok());
  EXPECT_TRUE(check_frame_paths("i.%0255d.exr", "o.%0255d.png", {1, 2}).ok());
}

TEST(Frames, PathsThatTwoFramesShareAreRefusedBeforeAnyWrite) {
  // Wider than a file name: refused, naming the pattern.
  const auto wide = check_frame_paths("i.%0256d.exr", "o.#.png", {1});
  ASSERT_FALSE(wide.ok());
  EXPECT_EQ(wide.kind(), inkwell::ErrorKind::Usage);
  EXPECT_NE(wide.message().find("i.%0256d.exr: frame padding wider than 255"), std::string::npos) << wide.message();
  const auto huge = check_frame_paths("i.#.exr", "o.%099999999999d.png", {1});
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.message().find("o.%099999999999d.png"), std::string::npos) << huge.message();
  const auto one = check_frame_paths("i.#.exr", "o.png", {1, 2});
  ASSERT_FALSE(one.ok());
  EXPECT_EQ(one.message(), "-o o.png: frames 1 and 2 would both write o.png");
  // Frame 0's output is frame 10's input.
  const auto clash = check_frame_paths("s.#.exr", "s.1#.exr", {0, 10});
  ASSERT_FALSE(clash.ok());
  EXPECT_EQ(clash.message(), "-o s.1#.exr: frame 0 would write s.10.exr, the input of frame 10");
  // One frame writing over its own input.
  const auto own = check_frame_paths("s.####.exr", "s.%04d.exr", {5});
  ASSERT_FALSE(own.ok());
  EXPECT_EQ(own.message(), "-o s.%04d.exr: frame 5 would write s.0005.exr, the input of frame 5");
}

TEST(Frames, FrameListsAreBoundedBeforeAnyFrameRuns) {
  for (const char* big : {"1-1000001", "0-999999999", "1-600000,700000-1300000"}) {
    auto f = parse_frame_list(big);
    ASSERT_FALSE(f.ok()) << big;
    EXPECT_EQ(f.status().message(), std::string("--frames ") + big + ": more than 1000000 frames");
  }
  auto most = parse_frame_list("1-1000000");
  ASSERT_TRUE(most.ok());
  EXPECT_EQ(most->size(), kMaxFrames);
}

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

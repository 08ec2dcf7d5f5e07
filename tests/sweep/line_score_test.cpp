// score_lines on hand-derived cases: each expected number follows from the
// definition (1-px skeletons, a match within 2 px), not from running the code.
#include <inkwell/filters/line_score.h>

#include <gtest/gtest.h>

#include <cmath>

using inkwell::Mask;
using inkwell::PlaneF;
using inkwell::filters::LineScore;
using inkwell::filters::LineScoreParams;
using inkwell::filters::score_lines;

namespace {

/// A horizontal run of ink, `thick` rows starting at row y, columns [x0, x1).
void hline(PlaneF& p, int y, int x0, int x1, int thick = 1, float v = 1.0f) {
  for (int r = y; r < y + thick; ++r)
    for (int x = x0; x < x1; ++x) p.at(x, r) = v;
}

LineScore score(const PlaneF& a, const PlaneF& b, const LineScoreParams& p = {}) {
  LineScore s;
  EXPECT_TRUE(score_lines(a, b, s, p).ok());
  return s;
}

}  // namespace

TEST(LineScore, IdenticalMasksScoreOne) {
  PlaneF a(80, 40);
  hline(a, 10, 5, 70, 3);
  hline(a, 25, 20, 60, 1);
  const LineScore s = score(a, a);
  EXPECT_EQ(s.f1, 1.0);
  EXPECT_EQ(s.precision, 1.0);
  EXPECT_EQ(s.recall, 1.0);
  EXPECT_EQ(s.ours_px, s.ref_px);
  EXPECT_GT(s.ours_px, 0u);
}

TEST(LineScore, OnePixelLineIsItsOwnSkeleton) {
  // A straight 1-px line: interior pixels have two 0->1 transitions, ends have one
  // neighbour (B = 1 < 2): Zhang-Suen removes nothing.
  PlaneF a(60, 20);
  hline(a, 10, 5, 55);
  const LineScore s = score(a, a);
  EXPECT_EQ(s.ours_px, 50u);
}

TEST(LineScore, ThickBarThinsToItsCentreLine) {
  PlaneF bar(80, 30), centre(80, 30);
  hline(bar, 9, 10, 70, 5);  // rows 9..13
  hline(centre, 11, 12, 68);  // Zhang-Suen shortens each end by up to half the thickness
  const LineScore s = score(bar, centre);
  EXPECT_EQ(s.precision, 1.0);  // every skeleton pixel lies within 2 px of row 11
  EXPECT_EQ(s.recall, 1.0);     // and the skeleton reaches within 2 px of both shortened ends
  Mask m(80, 30, 1, 0);
  for (size_t i = 0; i < m.data.size(); ++i) m.data[i] = bar.data[i] > 0.5f;
  inkwell::filters::thin_zhang_suen(m);
  for (int x = 0; x < 80; ++x) {  // 1 px wide: at most one pixel per column
    int n = 0;
    for (int y = 0; y < 30; ++y) n += m.at(x, y);
    EXPECT_LE(n, 1) << "column " << x;
  }
}

TEST(LineScore, FarApartLinesScoreZero) {
  PlaneF a(60, 60), b(60, 60);
  hline(a, 10, 5, 55);
  hline(b, 40, 5, 55);
  const LineScore s = score(a, b);
  EXPECT_EQ(s.f1, 0.0);
  EXPECT_EQ(s.precision, 0.0);
  EXPECT_EQ(s.recall, 0.0);
  EXPECT_EQ(s.ours_px, 50u);
  EXPECT_EQ(s.ref_px, 50u);
}

TEST(LineScore, ShiftOfTwoMatchesShiftOfThreeDoesNot) {
  PlaneF a(60, 30), two(60, 30), three(60, 30);
  hline(a, 10, 5, 55);
  hline(two, 12, 5, 55);
  hline(three, 13, 5, 55);
  EXPECT_EQ(score(a, two).f1, 1.0);    // distance exactly 2 <= tolerance 2
  EXPECT_EQ(score(a, three).f1, 0.0);  // distance 3 > 2
  LineScoreParams wide;
  wide.tolerance_px = 3;
  EXPECT_EQ(score(a, three, wide).f1, 1.0);
}

TEST(LineScore, HalfMatchedGivesHandComputedF1) {
  // ours: two 50-px lines, one on the reference line, one far away -> precision 1/2;
  // the reference is fully found -> recall 1; f1 = 2 * 0.5 * 1 / 1.5 = 2/3.
  PlaneF ours(60, 60), ref(60, 60);
  hline(ours, 10, 5, 55);
  hline(ours, 45, 5, 55);
  hline(ref, 11, 5, 55);
  const LineScore s = score(ours, ref);
  EXPECT_DOUBLE_EQ(s.precision, 0.5);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_DOUBLE_EQ(s.f1, 2.0 / 3.0);
}

TEST(LineScore, EmptyMasksScoreZeroWithoutNaN) {
  PlaneF empty(40, 30), line(40, 30);
  hline(line, 10, 5, 35);
  for (const auto& [a, b] : {std::pair{&empty, &empty}, std::pair{&empty, &line}, std::pair{&line, &empty}}) {
    const LineScore s = score(*a, *b);
    EXPECT_EQ(s.f1, 0.0);
    EXPECT_EQ(s.precision, 0.0);
    EXPECT_EQ(s.recall, 0.0);
    EXPECT_FALSE(std::isnan(s.f1));
  }
  EXPECT_EQ(score(PlaneF(), PlaneF()).f1, 0.0);  // 0x0 planes too
}

TEST(LineScore, LevelIsStrict) {
  PlaneF half(40, 30), ref(40, 30);
  hline(half, 10, 5, 35, 1, 0.5f);  // exactly the level: not ink
  hline(ref, 10, 5, 35);
  const LineScore s = score(half, ref);
  EXPECT_EQ(s.ours_px, 0u);
  EXPECT_EQ(s.ref_px, 30u);
}

// The reference is an input (a file of the wrong size is bad input, exit 3), not a usage slip.
TEST(LineScore, SizeMismatchIsAnInputErrorNamingBothSizes) {
  LineScore s;
  const inkwell::Status st = score_lines(PlaneF(40, 30), PlaneF(50, 30), s);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.kind(), inkwell::ErrorKind::Input);
  EXPECT_NE(st.message().find("40x30"), std::string::npos) << st.message();
  EXPECT_NE(st.message().find("50x30"), std::string::npos) << st.message();
}

TEST(LineScore, RejectsColourPlanesAndBadParams) {
  LineScore s;
  EXPECT_EQ(score_lines(PlaneF(4, 4, 4), PlaneF(4, 4, 4), s).kind(), inkwell::ErrorKind::Usage);
  LineScoreParams p;
  p.tolerance_px = -1;
  const inkwell::Status st = score_lines(PlaneF(4, 4), PlaneF(4, 4), s, p);
  EXPECT_EQ(st.kind(), inkwell::ErrorKind::Usage);
  EXPECT_NE(st.message().find("tolerance_px"), std::string::npos) << st.message();
}

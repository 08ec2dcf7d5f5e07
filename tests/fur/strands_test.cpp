// StrandParams / Strands checks (messages name the field) and the seeded strand draw.
#include <inkwell/fur/fur_textures.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace inkwell::fur {
namespace {

// SplitMix64 written from Vigna's public-domain splitmix64.c, independently of the library.
struct RefSplitMix {
  std::uint64_t x;
  std::uint64_t next() {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return std::ldexp(static_cast<double>(next() >> 40), -24); }
};

TEST(RefSplitMix, MatchesThePublishedFirstOutput) {
  RefSplitMix r{1234567};  // the sequence of Vigna's splitmix64.c seeded with 1234567
  EXPECT_EQ(r.next(), 6457827717110365317ull);
  EXPECT_EQ(r.next(), 3203168211198807973ull);
}

TEST(MakeStrands, DrawsFourUniformsPerStrandInTheDocumentedOrder) {
  StrandParams p;
  p.seed = 42;
  p.texture_size = 24;
  p.density = 0.5f;
  p.length_variation = 0.4f;
  p.color_variation = 0.3f;
  Strands s;
  ASSERT_TRUE(make_strands(p, s).ok());
  ASSERT_EQ(s.x.size(), 288u);  // round(0.5 * 24^2)
  EXPECT_EQ(s.texture_size, 24);
  EXPECT_EQ(s.thickness_texels, p.thickness_texels);
  RefSplitMix r{42};
  for (size_t i = 0; i < s.x.size(); ++i) {
    const double u0 = r.uniform(), u1 = r.uniform(), u2 = r.uniform(), u3 = r.uniform();
    // float products of exact 24-bit fractions: the double values rounded once.
    EXPECT_EQ(s.x[i], static_cast<float>(24 * u0)) << i;
    EXPECT_EQ(s.y[i], static_cast<float>(24 * u1)) << i;
    EXPECT_NEAR(s.length[i], 1 - 0.4 * u2, 1e-7) << i;
    EXPECT_NEAR(s.tint[i], 1 - 0.3 * u3, 1e-7) << i;
    EXPECT_GT(s.length[i], 0.6f - 1e-7f);
    EXPECT_LE(s.length[i], 1.f);
  }
}

TEST(MakeStrands, CountIsRoundedDensityTimesArea) {
  StrandParams p;
  p.texture_size = 10;
  p.density = 0.125f;  // 12.5 strands: rounds half away from zero
  Strands s;
  ASSERT_TRUE(make_strands(p, s).ok());
  EXPECT_EQ(s.x.size(), 13u);
  p.density = 4;
  ASSERT_TRUE(make_strands(p, s).ok());
  EXPECT_EQ(s.tint.size(), 400u);
}

void expect_usage_error(const Status& st, const char* field, const char* value) {
  ASSERT_FALSE(st.ok()) << field;
  EXPECT_EQ(st.kind(), ErrorKind::Usage);
  EXPECT_NE(st.message().find(field), std::string::npos) << st.message();
  EXPECT_NE(st.message().find(value), std::string::npos) << st.message();
}

TEST(StrandParamsValidate, MessagesNameTheFieldAndTheValue) {
  EXPECT_TRUE(validate(StrandParams{}).ok());
  StrandParams p;
  p.texture_size = 7;
  expect_usage_error(validate(p), "StrandParams.texture_size", "= 7");
  p = {};
  p.density = 0;
  expect_usage_error(validate(p), "StrandParams.density", "= 0");
  p = {};
  p.thickness_texels = std::numeric_limits<float>::quiet_NaN();
  expect_usage_error(validate(p), "StrandParams.thickness_texels", "nan");
  p = {};
  p.length_variation = 1;
  expect_usage_error(validate(p), "StrandParams.length_variation", "[0, 1)");
  p = {};
  p.color_variation = 1.5f;
  expect_usage_error(validate(p), "StrandParams.color_variation", "1.5");
  Strands s;
  expect_usage_error(make_strands(p, s), "StrandParams.color_variation", "1.5");
  EXPECT_TRUE(s.x.empty());  // untouched on failure
}

TEST(StrandsValidate, BadStrandSetsAreRefusedByEveryGenerator) {
  PlaneF out;
  std::vector<PlaneF> stack;
  Strands empty;  // never filled: texture_size 0
  expect_usage_error(shell_texture(empty, 0.5f, 1, out), "Strands.texture_size", "= 0");
  expect_usage_error(shell_stack(empty, 4, 1, stack), "Strands.texture_size", "= 0");
  expect_usage_error(fin_texture(empty, 16, out), "Strands.texture_size", "= 0");

  Strands s;
  s.texture_size = 16;
  s.thickness_texels = 2;
  s.x = {1, 2};
  s.y = {1, 2};
  s.length = {1};
  s.tint = {1, 1};
  expect_usage_error(shell_texture(s, 0.5f, 1, out), "Strands", "sizes 2, 2, 1, 2");
  s.length = {1, 0};
  expect_usage_error(shell_texture(s, 0.5f, 1, out), "Strands.length[1]", "= 0");
  s.length = {1, 1};
  s.x[0] = 16;  // positions are in [0, size)
  expect_usage_error(fin_texture(s, 8, out), "Strands.x[0]", "= 16");
  s.x[0] = 1;
  s.thickness_texels = 17;
  expect_usage_error(shell_stack(s, 2, 1, stack), "Strands.thickness_texels", "= 17");
  s.thickness_texels = 2;

  expect_usage_error(shell_texture(s, 1.0000001f, 1, out), "h", "[0, 1]");
  EXPECT_TRUE(shell_texture(s, 1.f, 1, out).ok());  // h = 1 is allowed: the empty tip layer
  out = {};
  expect_usage_error(shell_texture(s, -0.1f, 1, out), "h", "-0.1");
  expect_usage_error(shell_texture(s, 0.5f, 2, out), "skin_tint", "= 2");
  expect_usage_error(shell_stack(s, 0, 1, stack), "shells", "= 0");
  expect_usage_error(shell_stack(s, 513, 1, stack), "shells", "= 513");
  expect_usage_error(fin_texture(s, 1, out), "height", "= 1");
  EXPECT_TRUE(out.empty());
  EXPECT_TRUE(stack.empty());
}

}  // namespace
}  // namespace inkwell::fur

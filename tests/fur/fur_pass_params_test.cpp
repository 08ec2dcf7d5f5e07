// The fur pass's parameters, checked on the CPU (no GL context needed): the messages come from
// the descriptor tables, the cross-field rules from validate().
#include <inkwell/fur/fur_pass_params.h>

#include <gtest/gtest.h>

namespace inkwell::fur {
namespace {

TEST(FurPassParams, MessagesNameFieldValueAndRange) {
  EXPECT_TRUE(validate(FurPassParams{}).ok());
  FurPassParams p;
  p.shells = 513;
  EXPECT_EQ(validate(p).message(), "FurPassParams.shells = 513 is outside [1, 512]");
  p = {};
  p.lighting.ps = -1;
  EXPECT_EQ(validate(p).message(), "FurPassParams.lighting.ps = -1 is outside [0, 10000]");
  p = {};
  p.fur_color = {0.5f, 1e5f, 0.5f};
  EXPECT_EQ(validate(p).message(), "FurPassParams.fur_color = (0.5, 100000, 0.5) has a component outside [0, 65504]");
  p = {};
  p.strands.density = 0;
  EXPECT_EQ(validate(p).message(), "FurPassParams.strands: StrandParams.density = 0 is outside (0, 4]");
  p.shell_images = {"skin.png", "tip.png"};  // the strands are not used then
  EXPECT_TRUE(validate(p).ok());
}

}  // namespace
}  // namespace inkwell::fur

// The toon and silhouette passes' parameters, checked on the CPU (no GL context needed): the
// messages come from the descriptor tables, the cross-field rules from validate().
#include <inkwell/toon/silhouette_params.h>
#include <inkwell/toon/toon_pass_params.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace inkwell::toon {
namespace {

TEST(ToonPassParams, MessagesNameFieldValueAndRange) {
  EXPECT_TRUE(validate(ToonPassParams{}).ok());
  ToonPassParams p;
  p.surface_angle = 1;
  EXPECT_EQ(validate(p).message(), "ToonPassParams.surface_angle = 1 is outside [0, 1)");
  p = {};
  p.shading = static_cast<ToonShading>(7);
  EXPECT_EQ(validate(p).message(), "ToonPassParams.shading = 7 is not one of cel, gooch");
  p = {};
  p.cel.tones = 0;
  EXPECT_EQ(validate(p).message(), "ToonPassParams.cel: cel: tones = 0 is outside [1, 3]");
  p = {};
  p.light = std::array<double, 3>{0, 0, 0};
  EXPECT_EQ(validate(p).message(), "ToonPassParams.light = (0, 0, 0) must be a finite non-zero direction");
}

TEST(SilhouetteParams, MessagesNameFieldValueAndRange) {
  EXPECT_TRUE(validate(SilhouetteParams{}).ok());
  SilhouetteParams p;
  p.width_px = 0;
  EXPECT_EQ(validate(p).message(), "SilhouetteParams.width_px = 0 is outside (0, 64]");
  p = {};
  p.offset_units = std::nanf("");
  EXPECT_EQ(validate(p).message(), "SilhouetteParams.offset_units = nan is outside [0, 1e6]");
  p = {};
  p.method = SilhouetteMethod::ImageSpace;
  p.width_px = 0.25f;  // inside the pass's range, below the ink's
  EXPECT_EQ(validate(p).message(), "SilhouetteParams (image_space): ink: width_px = 0.25 is outside [0.5, 64]");
  p = {};
  p.front_offset_factor = -1;
  EXPECT_EQ(validate(p).message(), "SilhouetteParams.front_offset_factor = -1 is outside [0, 1000]");
}

// creases and materials switch the image-space ink's two types apart; format is the ink's own.
TEST(SilhouetteParams, ImageSpaceInkTakesCreasesMaterialsAndFormat) {
  SilhouetteParams p;
  p.materials = false;
  EXPECT_FALSE(image_space_ink(p).material);
  EXPECT_TRUE(image_space_ink(p).crease);
  p = {};
  p.creases = false;
  EXPECT_TRUE(image_space_ink(p).material);
  EXPECT_FALSE(image_space_ink(p).crease);
  p = {};
  const auto& format = gbuffer::pick_field(silhouette_fields(), "format");
  format.set(p, gbuffer::FieldValue{std::string("rgba8")});
  EXPECT_EQ(image_space_ink(p).format, filters::GBufferFormat::Rgba8);
}

TEST(SilhouetteParams, MethodNamesAreTheTablesChoices) {
  SilhouetteMethod m = SilhouetteMethod::Shell;
  ASSERT_TRUE(parse_silhouette_method("edge_expansion", m).ok());
  EXPECT_EQ(m, SilhouetteMethod::EdgeExpansion);
  EXPECT_EQ(parse_silhouette_method("edges", m).message(),
            "silhouette method \"edges\" is not one of surface_angle, backface_bias, shell, edge_expansion, "
            "image_space, explicit_edges");
}

}  // namespace
}  // namespace inkwell::toon

// The ink's rules live once: filters/shaders/ink_rules.glsl defines every rule constant, both
// backends get that text (the CPU compiles it, the GLSL passes receive ink_rules_glsl()), and no
// ink source restates a constant's value as a literal.
#include <inkwell/filters/ink_plan.h>

#include <inkwell/test/shared_data.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace inkwell;

namespace {

const char* kRulesFile = "filters/shaders/ink_rules.glsl";

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Source files of the library modules (not tests: they may state values to check them).
std::vector<fs::path> library_sources(const fs::path& root) {
  std::vector<fs::path> out;
  for (const char* module : {"gbuffer", "filters", "scene", "toon", "fur", "gl", "compositor"}) {
    for (const auto& e : fs::recursive_directory_iterator(root / module)) {
      const std::string ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".cpp" || ext == ".h" || ext == ".in" || ext == ".glsl" ||
                                  ext == ".frag" || ext == ".vert" || ext == ".geom"))
        out.push_back(e.path());
    }
  }
  return out;
}

// The files that schedule the ink's rules: the CPU classifiers and styling, the GLSL passes and
// their host code.
bool is_ink_source(const fs::path& p) {
  const std::string name = p.filename().string(), dir = p.parent_path().filename().string();
  if (dir == "shaders" && p.parent_path().parent_path().filename() == "gl") return name.rfind("ink_", 0) == 0;
  if (dir == "src" && p.parent_path().parent_path().filename() == "gl") return name.rfind("ink_gl", 0) == 0;
  if (dir == "src" && p.parent_path().parent_path().filename() == "filters")
    return name.find("_edges.cpp") != std::string::npos || name == "stroke.cpp" || name.rfind("ink", 0) == 0;
  return false;
}

// The numeric literals of a source text, as values (comments included: a comment restating a
// value goes stale the same way).
std::vector<std::pair<std::string, double>> literals(const std::string& text) {
  static const std::regex number(R"((^|[^\w.])((\d+\.\d*|\.\d+|\d+)([eE][-+]?\d+)?)(lf|f|F)?)");
  std::vector<std::pair<std::string, double>> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it)
    out.emplace_back((*it)[2].str(), std::stod((*it)[2].str()));
  return out;
}

}  // namespace

TEST(InkRules, EveryRuleConstantIsDefinedOnceInTheRulesFile) {
  const fs::path root = test::source_dir();
  const std::string rules = read_text(root / kRulesFile);
  ASSERT_FALSE(rules.empty()) << "cannot read " << (root / kRulesFile);
  // Definitions: "const <type> kInk<Name> = <value>;"
  static const std::regex definition(R"(const\s+\w+\s+(kInk\w+)\s*=\s*([^;]+);)");
  std::map<std::string, std::string> constants;
  for (auto it = std::sregex_iterator(rules.begin(), rules.end(), definition); it != std::sregex_iterator(); ++it)
    constants[(*it)[1].str()] = (*it)[2].str();
  ASSERT_GE(constants.size(), 6u) << "the rules file defines too few constants: the pattern broke";

  for (const fs::path& p : library_sources(root)) {
    if (p.lexically_relative(root) == kRulesFile) continue;
    const std::string text = read_text(p);
    for (const auto& [name, value] : constants) {
      const std::regex redefinition("\\b" + name + "\\s*=");
      EXPECT_FALSE(std::regex_search(text, redefinition)) << p << " defines " << name << " again";
    }
  }
}

TEST(InkRules, NoInkSourceRestatesAConstantAsALiteral) {
  const fs::path root = test::source_dir();
  // The values that are rules (0.5 and 64, the stroke width range, are left out: pixel centres
  // and powers of two are everywhere).
  const double values[] = {1e-3, 1.01, 1.0001, 1e-12};
  int ink_files = 0;
  for (const fs::path& p : library_sources(root)) {
    if (!is_ink_source(p)) continue;
    ++ink_files;
    for (const auto& [text, v] : literals(read_text(p)))
      for (double rule : values)
        EXPECT_FALSE(std::fabs(v - rule) <= 1e-9 * rule) << p << " states " << text << ", a constant of " << kRulesFile;
  }
  EXPECT_GE(ink_files, 12) << "the ink sources were not found: the file pattern broke";
}

TEST(InkRules, TheGlslPassesGetTheFileTheCpuCompiles) {
  const std::string file = read_text(fs::path(test::source_dir()) / kRulesFile);
  ASSERT_FALSE(file.empty());
  EXPECT_EQ(std::string(filters::ink_rules_glsl()), file);
}

TEST(InkRules, LiteralScannerFindsTheFormsTheSourcesUse) {
  // The scanner behind NoInkSourceRestatesAConstantAsALiteral, on each literal form.
  const auto found = literals("a < -1e-3f * b; c * 1.01; d > 1e-12lf; x = 1.0001f; y[2] = .5; v2 = 3;");
  std::vector<double> values;
  for (const auto& l : found) values.push_back(l.second);
  EXPECT_EQ(values, (std::vector<double>{1e-3, 1.01, 1e-12, 1.0001, 2, 0.5, 3}));
}

TEST(InkPlan, NotesSayWhyAnAskedForTypeDoesNotRun) {
  filters::InkParams p;
  p.material = p.object = p.border = true;
  filters::InkInputs in;
  in.depth = in.normal = true;
  const filters::InkPlan plan = filters::plan_ink(p, in);
  EXPECT_TRUE(plan.run(filters::EdgeType::Silhouette));
  EXPECT_TRUE(plan.run(filters::EdgeType::Crease));
  EXPECT_FALSE(plan.run(filters::EdgeType::Border));
  EXPECT_FALSE(plan.run(filters::EdgeType::Material));
  EXPECT_FALSE(plan.run(filters::EdgeType::Object));
  ASSERT_EQ(plan.notes.size(), 3u);
  EXPECT_NE(plan.notes[0].find("border: off"), std::string::npos);
  EXPECT_NE(plan.notes[1].find("material: off"), std::string::npos);
  EXPECT_NE(plan.notes[2].find("object: off"), std::string::npos);

  in.object = in.material = in.intrinsics = in.view_normals = true;
  const filters::InkPlan all = filters::plan_ink(p, in);
  for (int t = 0; t < filters::kEdgeTypeCount; ++t) EXPECT_TRUE(all.runs[t]) << t;
  EXPECT_TRUE(all.notes.empty());
}

TEST(InkPlan, StrokeRadiusCoversTheWidestScaledStroke) {
  filters::InkParams p;
  p.width_px = 2;
  filters::InkInputs in;
  in.depth = true;
  EXPECT_EQ(filters::plan_ink(p, in).stroke_radius, 2);  // ceil(2 / 2 + 1 / 2)
  p.width_ref_depth = 10;
  in.min_depth = 1;  // the nearest surface: 2 x 10 / 1 = 20 px wide, reach 10.5
  EXPECT_EQ(filters::plan_ink(p, in).stroke_radius, 11);
  in.min_depth = 0;  // unknown: the widest stroke there is, 64 px
  EXPECT_EQ(filters::plan_ink(p, in).stroke_radius, 33);
}

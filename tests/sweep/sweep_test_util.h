// Shared setup of the sweep tests: the in-repo sample G-buffer, parameter keys
// looked up at test time (the ink node's names are not hard-coded), and a hook that
// counts how often the read_exr node really runs.
#pragma once

#include <inkwell/compositor/node_type.h>
#include <inkwell/compositor/sweep.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <inkwell/test/shared_data.h>

namespace inkwell::test {

inline std::string sample_exr() {
  return (std::filesystem::path(source_dir()) / "samples/gbuffers/suzanne_trio_480x270.exr").string();
}
inline std::string sample_camera() {
  return (std::filesystem::path(source_dir()) / "samples/gbuffers/suzanne_trio_480x270.camera.json").string();
}

/// A sweep of the sample over `axes`, drawing the `output` mask; nothing is written.
inline compositor::SweepRequest sample_sweep(const std::vector<std::string>& vary, const std::string& output = "ink") {
  compositor::SweepRequest r;
  r.base.input = sample_exr();
  r.base.camera = sample_camera();
  r.base.output_name = output;
  for (const auto& v : vary) {
    auto a = compositor::parse_vary(v);
    EXPECT_TRUE(a.ok()) << a.status().message();
    if (a) r.axes.push_back(*a);
  }
  return r;
}

/// The first parameter of ink_lines with `type` (bool, string ...), "" if none.
inline std::string ink_param_of_type(compositor::ParamType type, const std::string& skip = "") {
  const auto* t = compositor::find_node_type("ink_lines");
  if (!t) return "";
  for (const auto& p : t->params)
    if (p.type == type && p.key != skip && (type != compositor::ParamType::String || p.choices.size() >= 2)) return p.key;
  return "";
}

/// Replaces read_exr's run with one that counts its calls; restores it when destroyed.
class ReadCounter {
 public:
  ReadCounter() {
    const auto* t = compositor::find_node_type("read_exr");
    m_original = *t;
    compositor::NodeType counting = m_original;
    auto run = m_original.run;
    int* calls = &m_calls;
    counting.run = [run, calls](compositor::NodeContext& ctx) {
      ++*calls;
      return run(ctx);
    };
    compositor::register_node_type(counting);
  }
  ~ReadCounter() { compositor::register_node_type(m_original); }
  ReadCounter(const ReadCounter&) = delete;
  ReadCounter& operator=(const ReadCounter&) = delete;
  int calls() const { return m_calls; }

 private:
  compositor::NodeType m_original;
  int m_calls = 0;
};

}  // namespace inkwell::test

// Private pieces of run_sweep (sweep.cpp, sweep_setup.cpp).
#pragma once

#include <inkwell/compositor/evaluate.h>
#include <inkwell/compositor/sweep.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace inkwell::compositor::detail {

/// Graph outputs the sweep adds to read the ink masks and the scored plane.
struct SweepOutputs {
  std::vector<std::pair<std::string, std::string>> ink;  ///< added output name -> "node.port"
  std::string scored;                                    ///< output scored against the reference ("" = none)
  std::vector<std::string> requested;                    ///< everything compile() must plan
};

/// One combination, compiled twice: as declared (for checks and the planes the readers must
/// deliver) and with every read_exr node replaced by a gbuffer_input (what actually runs).
struct Combination {
  std::vector<std::string> values;
  Plan declared;
  Plan runnable;
};

/// The work of one read_exr configuration, shared by every combination that has it.
struct SharedRead {
  PlanStep step;           ///< the read_exr step, semantics = union over combinations
  std::string input_name;  ///< RunInputs key of its result
  std::shared_ptr<const gbuffer::GBuffer> gbuffer;
};

/// Every --vary key names a node and parameter of `g` and every value parses and is in range.
Status check_axes(const Graph& g, const std::vector<SweepAxis>& axes);

/// Add the outputs the sweep reads (ink masks, scored plane) to `g`. Errors name the output.
Expected<SweepOutputs> add_sweep_outputs(Graph& g, const SweepRequest& r);

/// Compile every combination (declared + runnable) and collect the shared reads. No pixel work.
Status plan_combinations(const Graph& base, const SweepRequest& r, const SweepOutputs& outs,
                         std::vector<Combination>& combos, std::vector<SharedRead>& reads);

/// Run each shared read once; returns how many read_exr nodes ran. Notes go to `notes`.
Expected<size_t> run_shared_reads(const std::string& source, std::vector<SharedRead>& reads,
                                  std::vector<std::string>& notes);

}  // namespace inkwell::compositor::detail

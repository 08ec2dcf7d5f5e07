// run(): execute a plan in order, free each result after its last consumer.
#include <inkwell/compositor/evaluate.h>

#include <chrono>
#include <algorithm>
#include <cstdio>
#include <new>

namespace inkwell::compositor {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// The CPU form of a value a GL node left on the GPU; `value` itself when it is on the CPU.
Expected<std::shared_ptr<const Value>> on_cpu(const std::shared_ptr<const Value>& value) {
  if (!value->on_gpu()) return value;
  Value cpu;
  cpu.type = value->type;
  INKWELL_TRY(value->gpu->download(cpu));
  return std::shared_ptr<const Value>(std::make_shared<const Value>(std::move(cpu)));
}

}  // namespace

Expected<Results> run(const Plan& plan, const RunInputs& inputs, Trace* trace) {
  std::map<Source, std::shared_ptr<const Value>> alive;
  std::map<Source, int> remaining = plan.consumers;
  size_t alive_bytes = 0, peak = 0;
  Results results;
  if (trace) trace->culled = plan.culled;

  auto release = [&](const Source& src) {
    auto it = alive.find(src);
    if (it == alive.end()) return;
    alive_bytes -= it->second->bytes();
    alive.erase(it);
  };

  for (const PlanStep& step : plan.steps) {
    const std::string where = plan.source + ": node \"" + step.node + "\" (" + step.type->name + ")";
    NodeContext ctx;
    ctx.node = step.node;
    ctx.params = &step.params;
    ctx.semantics = step.semantics;
    ctx.optional_semantics = step.optional_semantics;
    ctx.run_inputs = &inputs;
    for (const auto& out : step.type->outputs) {
      auto c = plan.consumers.find(Source{step.node, out.name});
      if (c != plan.consumers.end() && c->second > 0) ctx.used_outputs.push_back(out.name);
    }
    // A result this step reads on one port and no later step or requested output reads is
    // handed over (moved out of `alive`): the node then holds it alone and may write into it.
    std::map<Source, int> reads;
    for (const auto& [port, src] : step.inputs) ++reads[src];
    std::map<std::string, size_t> handed;  // port -> bytes it held when handed over
    for (const auto& [port, src] : step.inputs) {
      auto it = alive.find(src);
      INKWELL_CHECK(it != alive.end(), "result " + src.str() + " freed before its consumer " + step.node);
      if (reads[src] == 1 && remaining[src] == 1) {
        handed[port] = it->second->bytes();
        ctx.inputs[port] = std::move(it->second);
        alive.erase(it);
        ctx.exclusive_inputs.push_back(port);
      } else {
        ctx.inputs[port] = it->second;
      }
    }

    ctx.gpu_values = inputs.gpu_values;
    const auto t0 = Clock::now();
    // Inputs on the GPU, for a node that does not take them so: downloaded, and the CPU copy
    // kept for the later consumers (its time is this node's).
    Status status;
    if (!(step.type->takes_gpu_values && step.type->takes_gpu_values(ctx))) {
      std::map<Source, std::shared_ptr<const Value>> downloaded;  // one download for two ports
      for (const auto& [port, src] : step.inputs) {
        std::shared_ptr<const Value>& in = ctx.inputs[port];
        if (!in->on_gpu()) continue;
        if (auto d = downloaded.find(src); d != downloaded.end()) {
          in = d->second;
          continue;
        }
        const auto d0 = Clock::now();
        auto cpu = on_cpu(in);
        if (!cpu) return cpu.status().with_context(where + ": downloading " + src.str() + " from the GPU");
        in = downloaded[src] = *cpu;
        if (auto it = alive.find(src); it != alive.end()) it->second = in;
        alive_bytes += in->bytes();  // a GPU value counted 0 CPU bytes
        if (auto h = handed.find(port); h != handed.end()) h->second = in->bytes();
        char note[96];
        std::snprintf(note, sizeof note, " from the GPU (%.2f ms)", ms_since(d0));
        ctx.notes.push_back("downloaded " + src.str() + note);
      }
    }
    try {
      status = step.type->run(ctx);
    } catch (const std::bad_alloc&) {
      status = Status::input_error("out of memory");
    } catch (const std::exception& e) {
      status = Status::internal_error(std::string("unexpected exception: ") + e.what());
    }
    const double ms = ms_since(t0);
    if (!status.ok()) return status.with_context(where);

    // A handed-over input the node took now lives in its output: count its bytes there only.
    for (const auto& [port, bytes] : handed) alive_bytes -= bytes - ctx.inputs[port]->bytes();
    TraceEntry entry{step.node, step.type->name, ms, 0, std::move(ctx.notes)};
    for (const auto& out : step.type->outputs) {
      auto it = ctx.outputs.find(out.name);
      if (it == ctx.outputs.end() || it->second.type != out.type) {
        return Status::internal_error(where + ": did not produce output \"" + out.name + "\" as " +
                                      to_string(out.type));
      }
      entry.bytes += it->second.bytes();
      if (it->second.on_gpu() && remaining[Source{step.node, out.name}] > 0) {
        char note[96];
        std::snprintf(note, sizeof note, "kept on the GPU: %s (%.1f MiB)", out.name.c_str(),
                      it->second.gpu->bytes() / 1048576.0);
        entry.notes.push_back(note);
      }
      const Source src{step.node, out.name};
      if (remaining[src] > 0) {  // an output nobody reads is dropped at once
        alive_bytes += it->second.bytes();
        alive[src] = std::make_shared<const Value>(std::move(it->second));
      }
    }
    peak = std::max(peak, alive_bytes);
    for (const auto& [port, src] : step.inputs) {
      if (handed.count(port)) alive_bytes -= ctx.inputs[port]->bytes();
      ctx.inputs.erase(port);
      if (--remaining[src] == 0) release(src);
    }
    if (trace) trace->entries.push_back(std::move(entry));
  }

  for (const auto& [name, src] : plan.outputs) {
    auto it = alive.find(src);
    INKWELL_CHECK(it != alive.end(), "output " + name + " was not produced");
    auto cpu = on_cpu(it->second);  // an output leaves the GPU here, and only here
    if (!cpu) return cpu.status().with_context(plan.source + ": output \"" + name + "\": downloading from the GPU");
    results.outputs[name] = **cpu;
  }
  if (trace) trace->peak_bytes = peak;
  return results;
}

namespace {

std::string human_bytes(size_t bytes) {
  char buf[32];
  if (bytes >= (1u << 20)) {
    std::snprintf(buf, sizeof buf, "%.1f MiB", bytes / 1048576.0);
  } else if (bytes >= 1024) {
    std::snprintf(buf, sizeof buf, "%.1f KiB", bytes / 1024.0);
  } else {
    std::snprintf(buf, sizeof buf, "%zu B", bytes);
  }
  return buf;
}

}  // namespace

std::vector<std::string> Trace::warnings() const {
  std::vector<std::string> out;
  for (const auto& e : entries) {
    for (const auto& n : e.notes) {
      if (n.rfind("warning: ", 0) == 0 && std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
    }
  }
  return out;
}

std::string Trace::to_text() const {
  std::string out;
  char line[256];
  for (const auto& e : entries) {
    std::snprintf(line, sizeof line, "trace: %-12s %-14s %9.2f ms %12s\n", e.node.c_str(), e.type.c_str(),
                  e.milliseconds, human_bytes(e.bytes).c_str());
    out += line;
    for (const auto& n : e.notes) out += "trace:   " + n + "\n";
  }
  std::string culled_list;
  for (const auto& c : culled) culled_list += (culled_list.empty() ? "" : ", ") + c;
  out += "trace: not run (no requested output needs them): " + (culled_list.empty() ? "none" : culled_list) + "\n";
  out += "trace: peak memory of live results: " + human_bytes(peak_bytes) + "\n";
  return out;
}

}  // namespace inkwell::compositor

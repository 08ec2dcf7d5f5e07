// inkwell_corpus_probe FILE: decode every channel of every part of FILE.
// Prints "read FILE VALUES" (exit 0) or "rejected FILE: MESSAGE" (exit 3).
// Anything else (exit 4, a signal, a timeout) is a reader bug that
// run_corpus.sh reports: an exception must never cross decode_all.
#include <inkwell/gbuffer/exr_io.h>

#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: inkwell_corpus_probe FILE\n");
    return 2;
  }
  const std::string file = argv[1];
  try {
    const auto values = inkwell::gbuffer::decode_all(file);
    if (values.ok()) {
      std::printf("read %s %llu\n", file.c_str(), static_cast<unsigned long long>(*values));
      return 0;
    }
    std::string msg = values.status().message();
    // The message starts with the path already; print it once.
    if (msg.compare(0, file.size() + 2, file + ": ") == 0) msg = msg.substr(file.size() + 2);
    std::printf("rejected %s: %s\n", file.c_str(), msg.c_str());
    return 3;
  } catch (const std::exception& e) {
    std::printf("failed %s: exception escaped decode_all: %s\n", file.c_str(), e.what());
  } catch (...) {
    std::printf("failed %s: unknown exception escaped decode_all\n", file.c_str());
  }
  return 4;
}

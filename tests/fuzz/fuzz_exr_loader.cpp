// Fuzz target: the EXR G-buffer loader (probe_exr, read_gbuffer, decode_all).
//
// The input bytes are the file. They go to an anonymous in-memory file
// (memfd_create) read back as /proc/self/fd/N: no disk traffic, nothing left
// behind, and the loader runs its real path-based code (magic check, OIIO's
// openexr plugin). Limits are tight so that a header may declare anything but
// no run allocates more than a few hundred MiB (libFuzzer's -rss_limit_mb
// turns anything beyond into an oom artifact): ReadLimits of 2048 x 2048 px and
// 256 MiB, and OpenEXR's process-wide ceilings narrowed to match. Why narrow
// those: inkwell's own (2^24 px per side) let a 419-byte file declaring
// 16777216 x 1 (openexr-images/Damaged/clusterfuzz-...-4755804284649472) make
// OpenEXR build a 128 MiB line-offset table inside OIIO's open, before
// ReadLimits are looked at; under ASan that costs ~5 s per open and the fuzzer
// would crawl. That cost is a finding of its own, not something to fuzz.
//
// Beyond "no crash, no leak, no exception": a failure carries a message, and a
// G-buffer that reads obeys gbuffer.h's invariants (every plane width x height
// with the semantic's channel count, a valid mask of the same size, no NaN/Inf).
#include "fuzz_check.h"

#include <inkwell/gbuffer/exr_io.h>

#include <OpenEXR/ImfHeader.h>

#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <string>

namespace {

using namespace inkwell::gbuffer;

ReadLimits fuzz_limits() {
  ReadLimits l;
  l.max_pixels = 1u << 22;     // 2048 x 2048
  l.max_bytes = 256ull << 20;  // 256 MiB of decoded floats
  return l;
}

/// inkwell's OpenEXR ceilings first (once per process), then the fuzz run's tighter ones.
void narrow_exr_limits() {
  static const bool s_done = [] {
    install_exr_limits();
    Imf::Header::setMaxImageSize(2048, 2048);
    Imf::Header::setMaxTileSize(2048, 2048);
    return true;
  }();
  (void)s_done;
}

/// One memfd for the whole run, rewritten per input.
const std::string& input_path(int& fd) {
  static int s_fd = memfd_create("inkwell-fuzz-exr", 0);
  static const std::string s_path = "/proc/self/fd/" + std::to_string(s_fd);
  fd = s_fd;
  return s_path;
}

bool write_input(int fd, const std::uint8_t* data, std::size_t size) {
  if (fd < 0 || ftruncate(fd, 0) != 0) return false;
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = pwrite(fd, data + done, size - done, static_cast<off_t>(done));
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

void check_gbuffer(const GBuffer& gb) {
  FUZZ_CHECK(gb.width > 0 && gb.height > 0, std::to_string(gb.width) + "x" + std::to_string(gb.height));
  FUZZ_CHECK(gb.valid.same_size(gb.width, gb.height) && gb.valid.channels == 1 &&
                 gb.valid.data.size() == gb.valid.pixel_count(),
             "valid mask " + std::to_string(gb.valid.width) + "x" + std::to_string(gb.valid.height));
  for (const auto& [name, plane] : gb.planes) {
    FUZZ_CHECK(plane.same_size(gb.width, gb.height), name);
    FUZZ_CHECK(plane.channels == semantic_channels(name), name + " has " + std::to_string(plane.channels));
    FUZZ_CHECK(plane.data.size() == plane.pixel_count() * static_cast<std::size_t>(plane.channels), name);
    for (float v : plane.data) FUZZ_CHECK(std::isfinite(v), name + " holds a NaN or Inf after read_gbuffer");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  narrow_exr_limits();
  int fd = -1;
  const std::string& path = input_path(fd);
  FUZZ_CHECK(write_input(fd, data, size), "cannot write the input to a memfd");
  const ReadLimits limits = fuzz_limits();

  auto info = probe_exr(path, limits);
  if (!info) FUZZ_CHECK(!info.status().message().empty(), "probe_exr failed without a message");
  inkwell::fuzz::note("probe_exr", info ? std::to_string(info->channels.size()) + " channels" : info.status().message());

  // Every plane the presets can map (auto-detect), and again with ids optional:
  // the two request shapes the compositor uses.
  ReadParams all;
  all.limits = limits;
  auto gb = read_gbuffer(path, all);
  inkwell::fuzz::note("read_gbuffer", gb ? std::to_string(gb->planes.size()) + " planes" : gb.status().message());
  if (gb) {
    check_gbuffer(*gb);
  } else {
    FUZZ_CHECK(!gb.status().message().empty(), "read_gbuffer failed without a message");
  }
  ReadParams ink;
  ink.limits = limits;
  ink.semantics = {kDepth};
  ink.optional_semantics = {kNormal, kObjectId, kMaterialId};
  auto gb2 = read_gbuffer(path, ink);
  if (gb2) check_gbuffer(*gb2);

  auto values = decode_all(path, limits);
  if (!values) FUZZ_CHECK(!values.status().message().empty(), "decode_all failed without a message");
  inkwell::fuzz::note("decode_all", values ? std::to_string(*values) + " values" : values.status().message());
  return 0;
}

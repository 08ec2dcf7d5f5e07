// Strand scattering: the seeded draw of the strand set, and the check of a strand set.
//
// The RNG is SplitMix64 (Steele, Lea, Flood 2014) with our own conversion to float, because the
// std:: distributions are implementation-defined: the same seed must give the same strands, bit
// for bit, with every standard library.
#include "fur_internal.h"

#include <cmath>
#include <cstddef>
#include <new>

namespace inkwell::fur {

namespace {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : m_state(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1) on a grid of 2^-24: the top 24 bits, exactly representable as float.
  float uniform() { return static_cast<float>(next() >> 40) * 0x1p-24f; }

 private:
  std::uint64_t m_state;
};

bool in_closed(double v, double lo, double hi) { return v >= lo && v <= hi; }  // false for NaN

}  // namespace

Status detail::validate_strands(const Strands& s) {
  // The same ranges as the StrandParams they come from.
  const gbuffer::FieldRange& sizes = gbuffer::pick_field(strand_fields(), "texture_size").range;
  const gbuffer::FieldRange& radii = gbuffer::pick_field(strand_fields(), "thickness_texels").range;
  if (!sizes.contains(s.texture_size)) {
    return out_of_range("Strands.texture_size", s.texture_size,
                        (sizes.text() + " texels (make_strands fills it)").c_str());
  }
  if (!radii.contains(s.thickness_texels))
    return out_of_range("Strands.thickness_texels", s.thickness_texels, (radii.text() + " texels").c_str());
  const size_t n = s.x.size();
  if (s.y.size() != n || s.length.size() != n || s.tint.size() != n) {
    std::ostringstream m;
    m << "Strands: x, y, length, tint must have one entry per strand (sizes " << n << ", " << s.y.size() << ", "
      << s.length.size() << ", " << s.tint.size() << ")";
    return Status::usage_error(m.str());
  }
  const float size = static_cast<float>(s.texture_size);
  auto field = [](const char* name, size_t i) { return "Strands." + std::string(name) + "[" + std::to_string(i) + "]"; };
  for (size_t i = 0; i < n; ++i) {
    if (!(s.x[i] >= 0 && s.x[i] < size)) return out_of_range(field("x", i), s.x[i], "[0, texture_size) texels");
    if (!(s.y[i] >= 0 && s.y[i] < size)) return out_of_range(field("y", i), s.y[i], "[0, texture_size) texels");
    if (!(s.length[i] > 0 && s.length[i] <= 1)) return out_of_range(field("length", i), s.length[i], "(0, 1]");
    if (!in_closed(s.tint[i], 0, 1)) return out_of_range(field("tint", i), s.tint[i], "[0, 1]");
  }
  return {};
}

Status make_strands(const StrandParams& p, Strands& out) {
  INKWELL_TRY(validate(p));
  const double size = p.texture_size;
  const size_t n = static_cast<size_t>(std::llround(static_cast<double>(p.density) * size * size));
  try {
    Strands s;
    s.texture_size = p.texture_size;
    s.thickness_texels = p.thickness_texels;
    s.x.resize(n);
    s.y.resize(n);
    s.length.resize(n);
    s.tint.resize(n);
    SplitMix64 rng(p.seed);
    const float fsize = static_cast<float>(p.texture_size);
    // Wrap guard: size * u < size for u < 1 in exact arithmetic; keep it so after rounding.
    auto position = [fsize](float u) {
      const float v = fsize * u;
      return v < fsize ? v : 0.0f;
    };
    for (size_t i = 0; i < n; ++i) {  // 4 draws per strand, in this order (documented, tested)
      s.x[i] = position(rng.uniform());
      s.y[i] = position(rng.uniform());
      s.length[i] = 1.0f - p.length_variation * rng.uniform();
      s.tint[i] = 1.0f - p.color_variation * rng.uniform();
    }
    out = std::move(s);
  } catch (const std::bad_alloc&) {
    return Status::input_error("make_strands: out of memory for " + std::to_string(n) + " strands");
  }
  return {};
}

}  // namespace inkwell::fur

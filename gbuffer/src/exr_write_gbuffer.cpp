// write_gbuffer: a rendered GBuffer -> Blender-layout multilayer EXR + camera.json sidecar,
// the files read_gbuffer (preset blender) and load_camera_json read back.
#include "camera_json.h"

#include <inkwell/gbuffer/exr_io.h>

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace inkwell::gbuffer {

namespace {

nlohmann::ordered_json sidecar_json(const std::string& exr_path, const Camera& c, const GBufferFileInfo& info) {
  nlohmann::ordered_json j = detail::camera_json(c);
  j["passes"] = {
      {"file", std::filesystem::path(exr_path).filename().string()},
      {"ViewLayer.Combined.RGBA", "float32. Material base colour, unlit, premultiplied; alpha = coverage (0 or 1)"},
      {"ViewLayer.Normal.XYZ", "float32. WORLD-space shading normal at the pixel centre, turned toward the viewer; "
                               "(0,0,0) on background"},
      {"ViewLayer.Depth.Z", "float32. Planar depth (-z in camera space, scene units) at the pixel centre, from the "
                            "interpolated view-space z; background 1e10; not normalised by the clip range"},
      {"ViewLayer.IndexOB.X", "float32. Object id of the pixel-centre hit, 0 = background"},
      {"ViewLayer.IndexMA.X", "float32. Material id of the pixel-centre hit, 0 = background"}};
  j["depth_convention"] = {{"kind", "planar"}, {"units", "scene"}, {"background", 1e10},
                           {"near", c.near_clip}, {"far", c.far_clip},
                           {"format", info.format}};
  j["renderer"] = "inkwell render (OpenGL: " + info.renderer + "), 1 sample per pixel at the centre";
  j["scene_file"] = info.scene_file;
  j["camera_source"] = c.source;
  j["notes"] = info.notes;
  return j;
}

// To PATH.tmp-<pid>, renamed into place once the EXR is written: a failed EXR leaves no sidecar.
Status write_text_to_temp(const std::string& path, const std::string& text, std::string& tmp) {
  tmp = path + ".tmp-" + std::to_string(::getpid());
  std::ofstream out(tmp, std::ios::binary);
  if (!out) return Status::input_error(path + ": cannot write: " + std::strerror(errno));
  out << text;
  out.close();
  if (!out) {
    std::remove(tmp.c_str());
    return Status::input_error(path + ": write failed");
  }
  return {};
}

// What was at the EXR's path before this write, kept under a second name (a hard link: no copy)
// until the sidecar is in place, so that a sidecar that cannot be put in place takes the new EXR
// back out. Without hard links (a file system that has none) nothing is kept, and the new EXR
// is removed instead of restored.
class EarlierFile {
 public:
  explicit EarlierFile(const std::string& path) : m_path(path) {
    if (::access(path.c_str(), F_OK) != 0) return;
    m_existed = true;
    const std::string keep = path + ".old-" + std::to_string(::getpid());
    ::unlink(keep.c_str());
    if (::link(path.c_str(), keep.c_str()) == 0) m_kept = keep;
  }
  ~EarlierFile() {
    if (!m_kept.empty()) ::unlink(m_kept.c_str());
  }
  EarlierFile(const EarlierFile&) = delete;
  EarlierFile& operator=(const EarlierFile&) = delete;
  /// Puts back what was there: the kept file, or no file. False when it cannot.
  bool restore() {
    if (m_kept.empty()) return !m_existed && ::unlink(m_path.c_str()) == 0;
    const bool ok = std::rename(m_kept.c_str(), m_path.c_str()) == 0;
    if (ok) m_kept.clear();
    return ok;
  }

 private:
  std::string m_path, m_kept;
  bool m_existed = false;
};

WriteParams exr_params(const Camera& c, const GBufferFileInfo& info) {
  WriteParams wp;
  wp.type = SampleType::Float;  // depth 1e10 and ids do not fit half
  // The depth convention travels with the planes, also without the camera.json beside them.
  std::ostringstream clip;
  clip << c.near_clip << " " << c.far_clip;
  wp.attributes = {{"inkwell/depth", "planar view depth (-z camera), scene units, background 1e10"},
                   {"inkwell/clip_near_far", clip.str()},
                   {"inkwell/format", info.format},
                   {"inkwell/normal_space", "world"},
                   {"inkwell/renderer", "inkwell render (OpenGL: " + info.renderer + "), 1 sample at the pixel centre"}};
  return wp;
}

}  // namespace

Status write_gbuffer(const std::string& path, const GBuffer& gb, const PlaneF& beauty, const Camera& camera,
                     const GBufferFileInfo& info) {
  for (const char* semantic : {kNormal, kDepth, kObjectId, kMaterialId}) {
    if (!gb.has(semantic)) return Status::usage_error(path + ": write_gbuffer: the G-buffer has no " + semantic + " plane");
  }
  PlaneF nx(gb.width, gb.height), ny(gb.width, gb.height), nz(gb.width, gb.height);
  const PlaneF& n = gb.planes.at(kNormal);
  for (size_t i = 0; i < nx.data.size(); ++i) {
    nx.data[i] = n.data[i * 3];
    ny.data[i] = n.data[i * 3 + 1];
    nz.data[i] = n.data[i * 3 + 2];
  }
  // The EXR and its sidecar are one result: both land or neither does. The sidecar is written
  // first (to a temporary), then the EXR; a sidecar that then cannot take its place puts the
  // earlier EXR back. Only a kill between the EXR's commit and the sidecar's rename leaves the
  // new EXR beside the old sidecar (and PATH.old-<pid>, a second name of the earlier EXR).
  std::string tmp;
  INKWELL_TRY(write_text_to_temp(info.camera_path, sidecar_json(path, camera, info).dump(2) + "\n", tmp));
  EarlierFile earlier(path);
  const Status s_exr = write_exr_layers(path,
                                        {{"ViewLayer.Combined", &beauty},
                                         {"ViewLayer.Normal.X", &nx},
                                         {"ViewLayer.Normal.Y", &ny},
                                         {"ViewLayer.Normal.Z", &nz},
                                         {"ViewLayer.Depth.Z", &gb.planes.at(kDepth)},
                                         {"ViewLayer.IndexOB.X", &gb.planes.at(kObjectId)},
                                         {"ViewLayer.IndexMA.X", &gb.planes.at(kMaterialId)}},
                                        exr_params(camera, info));
  if (!s_exr.ok()) {
    std::remove(tmp.c_str());
    return s_exr;
  }
  if (std::rename(tmp.c_str(), info.camera_path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    const bool restored = earlier.restore();
    return Status::input_error(info.camera_path + ": cannot put the camera sidecar in place: " + why + "; " +
                               (restored ? path + " is as it was" : "and " + path + " could not be put back"));
  }
  return {};
}

}  // namespace inkwell::gbuffer

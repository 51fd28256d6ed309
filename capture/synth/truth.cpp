#include "capture/synth/truth.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include <opencv2/imgcodecs.hpp>

#include "capture/format/rig_json.h"
#include "capture/render/camera_encode.h"
#include "base/parallel.h"
#include "capture/synth/scan.h"
#include "base/atomic_file.h"
#include "image/srgb.h"

namespace btfx::capture {
namespace fs = std::filesystem;
namespace {

nlohmann::json rowMajor(const Eigen::MatrixXd& m) {
  nlohmann::json a = nlohmann::json::array();
  for (int r = 0; r < m.rows(); ++r)
    for (int c = 0; c < m.cols(); ++c) a.push_back(m(r, c));
  return a;
}

struct TruthView {
  std::string name, kind;
  ViewCamera camera;
  Eigen::Vector3d lightWorld;
  Slot slot; // lattice views only
};

// An angle at least 6 degrees from every multiple of the 30-degree lattice, from a uniform draw.
double offLattice(double deg, double step) {
  const double r = std::fmod(deg, step);
  if (r < 6) return deg + 6;
  if (r > step - 6) return deg - 6;
  return deg;
}

// Midpoints of consecutive lattice elevations (a lattice of one elevation: that elevation).
std::vector<double> midElevations(double first, double step, size_t count) {
  std::vector<double> out;
  for (size_t i = 0; i + 1 < count; ++i) out.push_back(first + (double(i) + 0.5) * step);
  if (out.empty()) out.push_back(first);
  return out;
}

// The fidelity benchmark's off-lattice groups (bench/fidelity.h): the view only ("view_off"), the light
// only ("light_off") or both ("both_off") half a lattice step off in azimuth and midway between lattice
// elevations, the other on the lattice; no lamp within 20 degrees of the camera. Turntable at 0, so the
// object frame is the world frame. On the default rig: views at 15 and 45 degrees elevation, 15 degrees
// off the turntable steps; lamps at -45..75 degrees, 15 degrees off the lamp-circle steps.
template <typename Uniform>
void appendOffLatticeGroups(const Rig& rig, const SynthOptions& o, Uniform& uniform, std::vector<TruthView>& views) {
  const Lattice lattice = validateRigLattice(rig, "rig");
  const double step = lattice.azimuthStepDeg;
  const std::vector<double> viewMid = midElevations(lattice.viewElevation0Deg, lattice.viewElevationStepDeg, rig.cameras.size());
  const std::vector<double> lightMid = midElevations(lattice.lightElevation0Deg, lattice.lightElevationStepDeg, rig.lamps.size());
  auto pick = [&](size_t n) { return std::min(n - 1, size_t(uniform() * double(n))); };
  const RigCamera& c0 = rig.cameras[0];
  const double distance = cameraCentre(c0).norm();
  for (const char* kind : {"view_off", "light_off", "both_off"}) {
    const bool viewOff = kind[0] != 'l', lightOff = kind[0] != 'v';
    for (int k = 0; k < o.novelViews; ++k) {
      Eigen::Vector3d view, light;
      for (int attempt = 0;; ++attempt) {
        const double az = double(pick(size_t(rig.turntableCount))) * step + (viewOff ? step / 2 : 0);
        const double el = viewOff ? viewMid[pick(viewMid.size())]
                                  : lattice.viewElevation0Deg + double(pick(rig.cameras.size())) * lattice.viewElevationStepDeg;
        view = directionFromAngles(az, el);
        light = lightOff ? directionFromAngles(double(pick(size_t(rig.lampCircleCount))) * step + step / 2,
                                               lightMid[pick(lightMid.size())])
                         : lightDirectionWorld(rig, int(pick(size_t(rig.lampCircleCount))), int(pick(rig.lamps.size())));
        if (view.dot(light) < std::cos(20.0 * std::numbers::pi / 180.0) || attempt >= 100) break;
      }
      const RigCamera c = lookAtOrigin(distance, azimuthDeg(view), elevationDeg(view), c0.K(0, 0), rig.width, rig.height);
      TruthView v;
      v.name = std::string(kind) + "_" + std::to_string(k);
      v.kind = kind;
      v.camera = {c.K, c.worldToCamera, rig.width, rig.height, 0.0};
      v.lightWorld = light;
      views.push_back(v);
    }
  }
}

std::vector<TruthView> chooseViews(const Rig& rig, const SynthOptions& o) {
  std::vector<TruthView> views;
  uint64_t counter = mixHash(o.seed ^ 0x7e57ull);
  auto uniform = [&] { return double(mixHash(counter++) >> 11) / double(1ull << 53); };
  std::vector<Slot> present;
  for (const Slot& s : rig.allSlots())
    if (!rig.isMissing(s)) present.push_back(s);
  std::set<size_t> used;
  for (int k = 0; k < o.latticeViews && used.size() < present.size(); ++k) {
    size_t i = size_t(uniform() * double(present.size())) % present.size();
    while (used.count(i)) i = (i + 1) % present.size();
    used.insert(i);
    const Slot s = present[i];
    TruthView v;
    v.name = "lattice_" + std::to_string(k);
    v.kind = "lattice";
    v.slot = s;
    v.camera = {rig.cameras[size_t(s.b)].K, rig.cameras[size_t(s.b)].worldToCamera, rig.width, rig.height,
                s.a * rig.turntableStepDeg};
    v.lightWorld = lightDirectionWorld(rig, s.g, s.d);
    views.push_back(v);
  }
  const RigCamera& c0 = rig.cameras[0];
  const double distance = cameraCentre(c0).norm();
  // Novel cameras from 15 degrees below the lowest camera to 10 above the highest (the default rig's -15
  // to 70): a view the rig cannot reach asks the model for textures no image holds.
  const Lattice lattice = validateRigLattice(rig, "rig");
  const double lowest = lattice.viewElevation0Deg - 15,
               highest = lattice.viewElevation0Deg + double(rig.cameras.size() - 1) * lattice.viewElevationStepDeg + 10;
  for (int k = 0; k < o.novelViews; ++k) {
    const double az = offLattice(360 * uniform(), 30), el = offLattice(lowest + (highest - lowest) * uniform(), 30);
    const RigCamera c = lookAtOrigin(distance, az, el, c0.K(0, 0), rig.width, rig.height);
    TruthView v;
    v.name = "novel_" + std::to_string(k);
    v.kind = "novel";
    v.camera = {c.K, c.worldToCamera, rig.width, rig.height, offLattice(360 * uniform(), 30)};
    v.lightWorld = directionFromAngles(offLattice(360 * uniform(), 30), offLattice(-45 + 130 * uniform(), 30));
    views.push_back(v);
  }
  appendOffLatticeGroups(rig, o, uniform, views);
  return views;
}

} // namespace

nlohmann::json sceneJson(const ViewCamera& camera, const Eigen::Vector3d& lightWorld) {
  return {{"camera",
           {{"K", rowMajor(camera.K)}, {"world_to_camera", rowMajor(camera.worldToCamera)},
            {"image_size", {camera.width, camera.height}}}},
          {"turntable_deg", camera.turntableDeg},
          {"light", {{"direction", {lightWorld.x(), lightWorld.y(), lightWorld.z()}}}}};
}

size_t writeTruth(const fs::path& dir, const std::string& captureName, const Scene& scene, const Rig& rig,
                  const SynthOptions& o, const Eigen::Matrix4d* scanToObject, Progress& progress) {
  const Object& object = scene.object();
  // The mesh with its vertex normals and albedo (sRGB) for viewers.
  std::vector<std::array<uint8_t, 3>> colours;
  const std::vector<Vec3> normals = vertexNormals(object.mesh);
  for (size_t i = 0; i < object.mesh.positions.size(); ++i) {
    const Vec3 a = object.material->at(object.mesh.positions[i], normals[i]).albedo;
    colours.push_back({uint8_t(std::lround(255 * image::linearToSrgb(a.x))), uint8_t(std::lround(255 * image::linearToSrgb(a.y))),
                       uint8_t(std::lround(255 * image::linearToSrgb(a.z)))});
  }
  writeFileAtomic(dir / "mesh.ply", plyBytes(object.mesh, normals, colours));

  nlohmann::json material = object.material->describe();
  material["brdf"] = "Ashikhmin-Shirley diffuse x (1 - 0.3 sheen) + GGX specular (height-correlated Smith, Schlick "
                     "Fresnel with f0) + Charlie sheen (roughness 0.5) x sheen x albedo; capture/render/brdf.cpp";
  material["lamp_irradiance"] = scene.lighting().lampIrradiance;
  material["ambient"] = scene.lighting().ambient;
  material["backdrop"] = "lamp-independent, capture/render/scene.cpp backdropRadiance";
  material["evaluate"] = "btfx::capture::makeBuiltinObject(object, triangles).material->at(p, n)";
  writeTextAtomic(dir / "material.json", material.dump(1) + "\n");

  const std::vector<TruthView> views = chooseViews(rig, o);
  fs::create_directory(dir / "views");
  parallelFor(views.size(), o.threads, [&](size_t i) {
    const TruthView& v = views[i];
    const Eigen::Matrix3d toObject = rotationY(-v.camera.turntableDeg);
    const Eigen::Vector3d l = toObject * v.lightWorld;
    const size_t pixels = size_t(v.camera.width) * size_t(v.camera.height);
    std::vector<float> linear(pixels * 3), background(pixels * 3);
    const ViewSamples traced = traceView(scene, v.camera);
    shadeView(scene, traced, Vec3{float(l.x()), float(l.y()), float(l.z())}, linear.data());
    renderBackground(v.camera, background.data());
    // The object's coverage of each pixel (its samples' share; the backdrop has the rest), 8-bit.
    cv::Mat mask(v.camera.height, v.camera.width, CV_8UC1);
    for (size_t p = 0; p < pixels; ++p) {
      float covered = 0;
      for (uint32_t k = traced.first[p]; k < traced.first[p + 1]; ++k) covered += traced.samples[k].weight;
      mask.data[p] = uint8_t(std::lround(255.0f * std::clamp(covered, 0.0f, 1.0f)));
    }
    auto write = [&](const std::string& suffix, const cv::Mat& image) {
      writeViaTemporary(dir / "views" / (v.name + suffix), [&](const fs::path& temp) {
        if (!cv::imwrite(temp.string(), image)) throw Failure(Error{ErrorKind::Runtime, temp.string(), {}, "cannot write the image"});
      });
    };
    write(".png", encodeSrgb8(linear.data(), v.camera.width, v.camera.height, 0, 0, 0));
    write(".background.png", encodeSrgb8(background.data(), v.camera.width, v.camera.height, 0, 0, 0));
    write(".mask.png", mask);
    writeTextAtomic(dir / "views" / (v.name + ".json"), sceneJson(v.camera, v.lightWorld).dump(1) + "\n");
    progress.advance();
  });

  nlohmann::json index;
  index["format"] = "btfx-truth";
  index["version"] = 1;
  index["capture"] = "../" + captureName;
  index["object"] = object.name;
  index["triangles"] = object.mesh.triangles.size();
  index["requested_triangles"] = o.triangles;
  index["seed"] = o.seed;
  index["noise_sigma"] = o.noiseSigma;
  index["mesh"] = "mesh.ply";
  index["material"] = "material.json";
  index["frame"] = "object frame = world frame at turntable index 0 (capture/FORMAT.md)";
  if (scanToObject) {
    index["scan_to_object"] = rowMajor(*scanToObject);
    index["scan_noise_sigma"] = kScanNoiseSigma;
  }
  index["views"] = nlohmann::json::array();
  for (const TruthView& v : views) {
    nlohmann::json e = {{"kind", v.kind},
                        {"image", "views/" + v.name + ".png"},
                        {"background", "views/" + v.name + ".background.png"},
                        {"mask", "views/" + v.name + ".mask.png"},
                        {"scene", "views/" + v.name + ".json"},
                        {"noise", "none"}};
    if (v.kind == "lattice") e["slot"] = {v.slot.a, v.slot.b, v.slot.g, v.slot.d};
    index["views"].push_back(e);
  }
  writeTextAtomic(dir / "truth.json", index.dump(1) + "\n");
  return views.size();
}

} // namespace btfx::capture

#pragma once
// A built-in object of the virtual capture platform: its true mesh (object frame, metres-free units with
// the object inside a sphere of radius about 1 about the origin) and its spatially varying material.
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "capture/geometry/mesh.h"

namespace btfx::capture {

// The reflectance at one surface point, for the BRDF in render/brdf.h.
struct Surface {
  Vec3 albedo{0.5f, 0.5f, 0.5f}; // diffuse albedo, linear RGB in [0, 1]
  float f0 = 0.04f;              // specular reflectance at normal incidence (Schlick)
  float alpha = 0.5f;            // GGX roughness (alpha = perceptual roughness squared)
  float sheen = 0;               // fuzz: weight of a grazing sheen lobe in [0, 1] (stuffed animal)
  Vec3 normal{0, 1, 0};          // shading normal, unit (the material may perturb the mesh normal)
};

class Material {
public:
  virtual ~Material() = default;
  // The surface at object-frame point p whose interpolated mesh normal is n (unit).
  virtual Surface at(Vec3 p, Vec3 n) const = 0;
  // A description for the ground truth (regions, parameters, patterns).
  virtual nlohmann::json describe() const = 0;
};

struct Object {
  std::string name;
  Mesh mesh;
  std::shared_ptr<const Material> material;
  float creaseDeg = 40; // corners sharper than this stay sharp in shading
};

// Triangle counts a built-in object can be made with: fewer cannot hold the features (slot, ears),
// more than a few million would not fit the renderer's per-view memory budget.
inline constexpr int kMinTriangles = 500;
inline constexpr int kMaxTriangles = 2000000;
inline constexpr int kDefaultTriangles = 20000;

// "postbox", "can", "bear".
std::vector<std::string> builtinObjectNames();

// Builds a built-in object with about `triangles` triangles: the stuffed animal exactly (decimated),
// the lathed post box and can within a few per cent from about 3000 up, and never fewer than their
// features need (the post box's slot and rings: about 1300). Unknown name or a count outside [kMinTriangles, kMaxTriangles]: Failure(Input).
Object makeBuiltinObject(const std::string& name, int triangles = kDefaultTriangles);

Object makePostBox(int triangles);
Object makeCan(int triangles);
Object makeBear(int triangles);

} // namespace btfx::capture

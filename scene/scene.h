#pragma once
// Scene files (scenes/README.md is the reference): cameras, directional lights, captured (BTF) objects
// and conventional CG meshes with simple physically based materials, a background, an output size and
// animation tracks. readScene() owns their validation: every bad key or value is an Input error (exit 2)
// naming the file and the key's path; paths are resolved against the scene file's folder. Version 1
// scenes (one calibrated camera, one light, one model: what `btfx synth` writes for its truth views)
// read into the same description.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/render/camera.h"
#include "scene/track.h"

namespace btfx::scene {

struct CameraDesc {
  enum class Kind { LookAt, Orbit, Calibrated };
  std::string name;
  Kind kind = Kind::LookAt;
  // look_at: eye, target, up; orbit: target, radius, elevation and azimuth (degrees) about +y.
  Track<glm::dvec3> eye, target;
  glm::dvec3 up{0, 1, 0};
  Track<double> radius{1.0}, elevationDeg{0.0}, azimuthDeg{0.0};
  Track<double> fovYDeg{40.0};
  // calibrated: K and world_to_camera as the capture format writes them (the size is the scene's).
  engine::Camera calibrated;

  // The camera at time t for a width x height image.
  engine::Camera at(double t, int width, int height) const;
};

struct LightDesc {
  Track<glm::dvec3> direction{glm::dvec3(0, 1, 0)}; // toward the light, world frame (normalised when used)
  glm::dvec3 color{1, 1, 1};                        // linear RGB
  Track<double> intensity{1.0};
  bool shadows = true;          // casts shadows (a shadow map)
  double shadowStrength = 0.8;  // the fraction of this light a shadow takes away (0..1)
  glm::dvec3 directionAt(double t) const { return glm::normalize(direction.at(t)); }
  glm::dvec3 radianceAt(double t) const { return color * intensity.at(t); }
};

// Translation, rotation (degrees about x, then y, then z, all about world axes) and uniform scale.
struct TransformDesc {
  Track<glm::dvec3> translation{glm::dvec3(0.0)};
  Track<glm::dvec3> rotationDeg{glm::dvec3(0.0)};
  Track<double> scale{1.0};
  glm::dmat4 at(double t) const; // object to world
};

// A captured object: a compressed model or a raw database, on its turntable (a turn about its own +y
// before the transform), optionally deformed.
struct BtfObjectDesc {
  std::string name;
  std::filesystem::path model, database; // exactly one set
  // Every model the scene names for the object ("model": [a, b, ...], e.g. one per compression method):
  // `model` is the one drawn (the first; btfx view's m key steps through them). Empty for a database.
  std::vector<std::filesystem::path> models;
  TransformDesc transform;
  Track<double> turntableDeg{0.0};
  // Analytic deformations (engine/render/deformation.h): squash, then bend, then twist about the object's +y.
  Track<double> squash{0.0}, bendDegPerUnit{0.0}, twistDegPerUnit{0.0};
  std::filesystem::path deformedMesh;      // or a mesh of the model's topology (not with those)
  std::optional<double> viewElevationStart, lightElevationStart; // lattice overrides (v1)
  glm::dmat4 objectToWorld(double t) const; // transform x turntable
  bool analyticDeformation() const;         // any of squash, bend, twist set (animated or not zero)
};

struct MaterialDesc {
  glm::dvec3 baseColor{0.8, 0.8, 0.8}; // linear RGB; times the texture's where there is one
  std::filesystem::path baseColorTexture; // a PNG or EXR file (PNG codes are sRGB), or empty
  double roughness = 0.5;              // GGX, perceptual (alpha = roughness^2)
  double metallic = 0.0;
};

struct MeshObjectDesc {
  enum class Primitive { None, Plane, Box, Sphere, Torus };
  std::string name;
  std::filesystem::path file;          // a mesh file (PLY, OBJ, OFF, STL; glTF 2.0 .gltf/.glb); empty for a primitive
  Primitive primitive = Primitive::None;
  glm::dvec3 size{1.0};                // plane: x, -, z; box: x, y, z; sphere: radius; torus: major, minor
  TransformDesc transform;
  MaterialDesc material;
  bool materialGiven = false; // the scene gave "material" (else a glTF file's own, or the default)
};

struct Scene {
  int version = 2;
  std::filesystem::path file;
  int width = 640, height = 480;
  std::array<float, 4> background{0, 0, 0, 1}; // linear RGBA; a = 0: transparent where nothing is drawn
  std::filesystem::path backgroundImage;       // or a PNG/EXR image stretched over the frame; empty: none
  glm::dvec3 ambient{0.03, 0.03, 0.03};        // on CG meshes only (captured textures hold their lighting)
  int shadowMapSize = 1024;                    // texels along a side of each shadowed light's map
  std::vector<CameraDesc> cameras;             // at least one; the first is the default
  std::vector<LightDesc> lights;
  std::vector<BtfObjectDesc> objects;
  std::vector<MeshObjectDesc> meshes;
  double fps = 24.0;
  double duration = 0.0; // seconds; 0: the last key of any track

  const CameraDesc* camera(const std::string& name) const; // null if none has that name
  // The animation's length: `duration`, or the last key of any track.
  double length() const;
};

Scene readScene(const std::filesystem::path& path);

// The unit vector at azimuth (about +y, from +z toward +x) and elevation (above the x-z plane), degrees.
glm::dvec3 directionFromAngles(double azimuthDeg, double elevationDeg);

} // namespace btfx::scene

#pragma once
// What the platform photographs: one object (mesh, shading normals, BVH, material) in front of a backdrop,
// lit by one directional lamp plus a faint lamp-independent fill.
#include <memory>

#include "capture/objects/object.h"
#include "capture/render/bvh.h"

namespace btfx::capture {

struct Lighting {
  // Irradiance of the lamp on a plane facing it: a white diffuse surface facing the lamp reads ~0.87 linear.
  float lampIrradiance = 2.5f;
  // Radiance of the fill (room light) as a fraction of albedo: keeps shadows from being pure black.
  float ambient = 0.03f;
};

class Scene {
public:
  // Builds the BVH and shading normals of object (which the Scene keeps).
  explicit Scene(Object object, Lighting lighting = {});

  const Object& object() const { return object_; }
  const Bvh& bvh() const { return bvh_; }
  const Lighting& lighting() const { return lighting_; }
  // Interpolated shading normal at a hit (unit, object frame) and the geometric normal of its triangle.
  Vec3 shadingNormal(const Hit& hit) const;
  Vec3 geometricNormal(uint32_t triangle) const;

private:
  Object object_;
  Lighting lighting_;
  Bvh bvh_;
  std::vector<Vec3> cornerNormals_;
};

// Radiance of the backdrop seen along a world-frame direction: a dark blue-grey cloth, lit by the room
// and not by the lamps (so that every image of a camera shares its background image).
Vec3 backdropRadiance(Vec3 worldDirection);

} // namespace btfx::capture

#pragma once
// Surfaces of revolution about +Y: the post box and the can are lathed from a profile.
#include <functional>
#include <vector>

#include "capture/geometry/mesh.h"

namespace btfx::capture {

struct ProfilePoint {
  float r = 0, y = 0;
};

// Lathes a profile running from the bottom pole (r = 0) to the top pole (r = 0) through the given
// azimuths (degrees, increasing, in [0, 360)); vertex (theta, r, y) sits at (r sin theta, y, r cos theta),
// so theta is the azimuth of the capture format. displace(thetaDeg, y) is subtracted from r (a recess).
// The result is closed and consistently oriented (outward normals).
Mesh revolve(const std::vector<ProfilePoint>& profile, const std::vector<float>& azimuthsDeg,
             const std::function<float(float, float)>& displace = {});

// Resamples a polyline profile so that no segment is longer than spacing, keeping every given point
// (its corners).
std::vector<ProfilePoint> resampleProfile(const std::vector<ProfilePoint>& keys, float spacing);

// Profile length (sum of segment lengths).
float profileLength(const std::vector<ProfilePoint>& keys);

} // namespace btfx::capture

#pragma once
// The platform's reflectance model: Ashikhmin-Shirley's energy-conserving diffuse term coupled to a GGX
// microfacet specular lobe (height-correlated Smith masking, Schlick Fresnel), plus an optional "Charlie"
// sheen lobe for fuzzy cloth. Every combination the Surface type allows reflects at most the energy it
// receives (tests/capture/brdf_tests.cpp integrates it).
#include "capture/geometry/vec3.h"
#include "capture/objects/object.h"

namespace btfx::capture {

// BRDF value times cos(theta_light): the fraction of a directional lamp's irradiance (on a plane facing
// it) that leaves toward v per steradian, per colour channel. n, v, l unit; returns 0 below either horizon.
Vec3 reflectedCosine(const Surface& s, Vec3 n, Vec3 v, Vec3 l);

} // namespace btfx::capture

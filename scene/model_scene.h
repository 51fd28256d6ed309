#pragma once
// The scene `btfx view MODEL` plays: one compressed model (.btfm) or raw database (.btfdb) at the
// origin, under one light from above and in front, seen by a camera that orbits it once in 10 s (the
// moving camera of `btfx bench render`), 960 x 540 at 24 frames/s. The camera's target and radius are
// placeholders until frameModelScene() fits them to the object's bounds, which are known once the model
// is loaded (scene/scene_renderer.h: focus(), extent()), so the model is read once.
#include <filesystem>

#include "scene/scene.h"

namespace btfx::scene {

// Failure(Input) naming the file for an extension that is neither .btfm nor .btfdb (a scene's .json
// goes to readScene()).
Scene modelScene(const std::filesystem::path& source);

// Points the orbit camera of a modelScene() at `centre` from far enough that a sphere of `radius`
// fills about 80% of the frame's height.
void frameModelScene(Scene& scene, const glm::dvec3& centre, double radius);

} // namespace btfx::scene

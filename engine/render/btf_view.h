#pragma once
// One view of a BTF object: camera, turntable angle, light, deformation and path, turned into the frame's
// conditions in the object frame (ViewFrame), and headless rendering of such a view.
#include <array>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "engine/render/btf_model_pass.h"
#include "engine/render/camera.h"
#include "engine/render/frame_conditions.h"
#include "format/model_format.h"
#include "image/image_data.h"

namespace btfx::engine {

// The model on its turntable at `turntableDegrees`, seen by `camera`, lit from `lightDirection` (world
// frame, toward the light). One frame, headless, read back linear.
struct BtfView {
  Camera camera;
  double turntableDegrees = 0;
  // Where the object (on its turntable) stands in the world: rotation, uniform scale and translation,
  // applied after the turntable's turn. The view and light conditions are computed in the object's own
  // frame from the whole transform.
  glm::dmat4 placement{1.0};
  glm::dvec3 lightDirection{0, 1, 0};
  // Overrides of where the lattice elevations start; unset: the model's (or database's) own.
  std::optional<double> viewElevationStart, lightElevationStart;
  // The paper's alpha blend (5.2) where the model has alpha; the decode path only.
  bool alpha = true;
  std::array<float, 4> background{0, 0, 0, 1};
  // A deformed mesh (x y z per vertex, the model's topology); empty: undeformed. Conditions are looked
  // up with the per-vertex rotations fitted from it (deformation.h).
  std::vector<float> deformedPositions;
  RenderPath path = RenderPath::Decode;
};
image::ImageData renderBtfModel(const Device& device, const format::Model& model, const BtfView& view);
// The same for any texture source (a raw database: DatabaseTextureSource).
image::ImageData renderView(const Device& device, TextureSource& source, const BtfView& view);

// One view's per-frame inputs: the conditions (pointing into `rotations`, hence not copyable) and the
// object-to-clip transform.
struct ViewFrame {
  ViewFrame(const TextureSource& source, const BtfView& view);
  ViewFrame(const ViewFrame&) = delete;
  ViewFrame& operator=(const ViewFrame&) = delete;
  FrameConditions conditions;
  std::vector<glm::dmat3> rotations;
  std::vector<uint8_t> visible;
  glm::mat4 objectToClip{1.0f};
};

// Texture-cache slots that hold every texture one frame of the model can reference.
uint32_t cacheSlotsFor(const TextureSource& source, bool deformed);

} // namespace btfx::engine

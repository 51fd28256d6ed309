#pragma once
// The capture rig of a btfx-capture set (capture/FORMAT.md): image size, turntable, fixed cameras, the
// rotating lamp circle and its lamps, and the slots that could not be taken. Plain data plus the
// lattice arithmetic every reader of a capture needs (slot names, view/light directions, database indices).
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace btfx::capture {

// One image of a capture: turntable index a, camera b, lamp-circle index g, lamp d.
struct Slot {
  int a = 0, b = 0, g = 0, d = 0;
  auto operator<=>(const Slot&) const = default;
};

struct RigCamera {
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();              // [fx 0 cx; 0 fy cy; 0 0 1], pixels
  Eigen::Matrix4d worldToCamera = Eigen::Matrix4d::Identity(); // rigid, OpenCV camera axes
  std::string background;                                      // relative to the capture folder
};

struct RigLamp {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitY(); // unit, toward the lamp, world, lamp circle at index 0
};

struct Rig {
  int width = 0, height = 0;
  int turntableCount = 0;
  double turntableStepDeg = 0;
  std::vector<RigCamera> cameras;
  int lampCircleCount = 0;
  double lampCircleStepDeg = 0;
  std::vector<RigLamp> lamps;
  std::vector<Slot> missing; // sorted, unique

  size_t slotCount() const;
  bool isMissing(const Slot& s) const; // binary search in missing
  // Every slot in file order (a, then b, then g, then d).
  std::vector<Slot> allSlots() const;
};

// Linear slot number in file order (a, b, g, d), as Rig::allSlots lists them.
size_t slotIndex(const Rig& rig, const Slot& slot);

// The database lattice indices of one slot (paper section 3, capture/FORMAT.md "Database lattice").
struct LatticeIndex {
  int vTheta = 0, vPhi = 0, lTheta = 0, lPhi = 0;
  auto operator<=>(const LatticeIndex&) const = default;
};

// The lattice a rig's directions fall on; computed and checked by rig validation.
struct Lattice {
  double azimuthStepDeg = 0;            // = turntable step = lamp-circle step
  std::vector<int> cameraAzimuthSteps;  // per camera: its azimuth / step
  double viewElevation0Deg = 0;         // elevation of camera 0
  double viewElevationStepDeg = 0;      // 0 with one camera
  std::vector<int> lampAzimuthSteps;    // per lamp: azimuth / step at lamp-circle index 0 (0 at a pole)
  double lightElevation0Deg = 0;
  double lightElevationStepDeg = 0; // 0 with one lamp
};

// Degrees of azimuth atan2(x, z) in [0, 360) and elevation asin(y) in [-90, 90] of a unit vector.
double azimuthDeg(const Eigen::Vector3d& d);
double elevationDeg(const Eigen::Vector3d& d);
// Unit vector with that azimuth and elevation (inverse of the two above).
Eigen::Vector3d directionFromAngles(double azimuthDeg, double elevationDeg);
// Rotation about world +Y by deg (right-hand rule): turns azimuth up by deg.
Eigen::Matrix3d rotationY(double deg);

// Camera centre in world coordinates, -R^T t.
Eigen::Vector3d cameraCentre(const RigCamera& camera);

// "images/aAA_bBB_gGG_dDD.png" (extension given without the dot).
std::string slotFileName(const Slot& s, const std::string& extension = "png");

// View direction (object centre toward camera) and light direction (toward the lamp), both unit and
// in the object (turntable) frame of that slot.
Eigen::Vector3d viewDirectionObject(const Rig& rig, const Slot& s);
Eigen::Vector3d lightDirectionObject(const Rig& rig, const Slot& s);
// World-frame light direction of lamp d at lamp-circle index g.
Eigen::Vector3d lightDirectionWorld(const Rig& rig, int g, int d);

// The lattice indices of a slot; the lattice must come from a validated rig (validateRigLattice).
LatticeIndex latticeIndex(const Rig& rig, const Lattice& lattice, const Slot& s);

// The paper's rig (capture/FORMAT.md "Default rig") and a small one for tests, at W x H pixels.
Rig defaultRig(int width, int height);
Rig smallRig(int width, int height);

// Pinhole K and world_to_camera for a camera at the given distance, azimuth and elevation looking at
// the origin with world +Y up; focal length in pixels.
RigCamera lookAtOrigin(double distance, double azimuthDeg, double elevationDeg, double focalPx, int width,
                       int height);

// Slots whose lamp sits behind the camera arc: lamp azimuth (at its lamp-circle index) equal to the
// arc's azimuth and elevation within the arc's span, both within kArcHalfWidthDeg.
std::vector<Slot> occludedSlots(const Rig& rig);

} // namespace btfx::capture

# btfx_capture: the capture set and the virtual capture platform (needs base, image, OpenCV, OpenMesh).
# format/    the btfx-capture set (FORMAT.md): rig, reader, writer
# geometry/  meshes, PLY, polygonising and decimating implicit surfaces
# objects/   the built-in objects and their materials
# render/    the platform's CPU ray tracer, BRDF and camera model
# synth/     `btfx synth`: capture sets, scans and ground truth from built-in objects
add_library(btfx_capture STATIC
  format/rig.cpp
  format/rig_json.cpp
  format/staging_folder.cpp
  format/capture_writer.cpp
  format/capture_set.cpp
  geometry/mesh.cpp
  geometry/polygonize.cpp
  geometry/decimate.cpp
  objects/pattern.cpp
  objects/revolve.cpp
  objects/postbox.cpp
  objects/can.cpp
  objects/bear.cpp
  objects/builtin.cpp
  render/bvh.cpp
  render/brdf.cpp
  render/scene.cpp
  render/view_render.cpp
  render/camera_encode.cpp
  synth/scan.cpp
  synth/truth.cpp
  synth/synth.cpp
)
target_include_directories(btfx_capture PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btfx_capture PUBLIC btfx_image btfx_base opencv_core opencv_imgproc opencv_imgcodecs OpenMeshCore OpenMeshTools
                                          Eigen3::Eigen Threads::Threads)
btfx_target_defaults(btfx_capture)
# OpenMesh's decimater templates trip GCC 12's maybe-uninitialized in their own property code.
set_source_files_properties(geometry/decimate.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)

# btfx_capture: the CPU acquisition pipeline and the virtual capture platform (needs compress, OpenCV, OpenMesh).
# format/  the btfx-capture set (FORMAT.md): rig, reader, writer
add_library(btfx_capture STATIC
  format/rig.cpp
  format/rig_json.cpp
  format/image_header.cpp
  format/staging_folder.cpp
  format/capture_writer.cpp
  format/capture_set.cpp
)
target_include_directories(btfx_capture PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btfx_capture PUBLIC btfx_compress opencv_core opencv_imgproc opencv_imgcodecs OpenMeshCore
                                          Eigen3::Eigen Threads::Threads)
btfx_target_defaults(btfx_capture)

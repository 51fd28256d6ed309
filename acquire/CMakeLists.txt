# btfx_acquire: acquisition, paper section 3 and 5.2 (needs capture's capture set and geometry, format's
# database writer and texel lattice, OpenCV, OpenMesh). From a capture set to a raw BTF database:
# silhouette   background subtraction, one mask per (turntable, camera) view
# hull         octree voxel carving and the hull's surface (marching cubes), decimation
# register     robust ICP of a range scan onto the hull
# texture      per-polygon texel lattices sampled from every image, visibility, re-indexing
# alpha        boundary alpha (Delaunay patches, k-means colour clusters)
# acquire      the pipeline behind `btfx acquire`, its report and the --truth metrics
file(GLOB_RECURSE btfx_acquire_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(btfx_acquire STATIC ${btfx_acquire_sources})
target_include_directories(btfx_acquire PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btfx_acquire PUBLIC btfx_capture btfx_format btfx_image btfx_base opencv_core opencv_imgproc opencv_imgcodecs
                                          OpenMeshCore OpenMeshTools Eigen3::Eigen Threads::Threads)
btfx_target_defaults(btfx_acquire)
# OpenMesh's templates trip GCC 12's maybe-uninitialized in their own code; list the files that include them.
set_source_files_properties(mesh_io.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)

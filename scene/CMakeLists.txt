# btfx_scene: scene files (scenes/README.md) and their composition: captured objects and conventional
# meshes rendered together by the engine.
#   scene.h           the scene description (cameras, lights, objects, meshes, animation tracks: track.h)
#   scene_reader.cpp  version 2 reading, every key checked; scene_v1.cpp: version 1
#   mesh_assets.h     a mesh entry's drawable mesh (primitives; files through acquire's mesh reader; glTF: gltf_mesh.h)
#   scene_renderer.h  loads once, renders a frame at any time
#   model_scene.h     the scene around a bare model (btfx view MODEL)
#   viewer.h          interactive playback: what input does to camera, light, time and options
#   view_script.h     `btfx view --script` files: input and screenshots frame by frame
add_library(btfx_scene STATIC
  scene.cpp
  scene_reader.cpp
  scene_v1.cpp
  mesh_assets.cpp
  gltf_mesh.cpp
  scene_renderer.cpp
  model_scene.cpp
  viewer.cpp
  view_script.cpp
)
target_include_directories(btfx_scene PUBLIC ${PROJECT_SOURCE_DIR})
find_package(TinyGLTF REQUIRED) # Debian's libtinygltf-dev: a shared library (README.Debian)
target_link_libraries(btfx_scene PUBLIC btfx_engine btfx_format btfx_image btfx_base PRIVATE btfx_acquire TinyGLTF::TinyGLTF)
btfx_target_defaults(btfx_scene)

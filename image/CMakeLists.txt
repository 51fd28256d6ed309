# btfx_image: images on the CPU (OpenCV, OpenEXR): the one sRGB transfer function (srgb.h), image sizes
# from headers alone (image_header.h), the one decoder of PNG/EXR files to linear pixels (linear_image.h), RGBA float images with PNG/EXR writing
# (image_data.h), the comparison CI render diffs use (image_diff.h) and videos of frames (video_writer.h),
# written by the btfx_video module (video_module.h): OpenCV's videoio and the libraries it brings are loaded
# only when a video is written, not at every start of the btfx command.
add_library(btfx_image STATIC
  image_header.cpp
  linear_image.cpp
  image_data.cpp
  image_diff.cpp
  video_writer.cpp
)
target_include_directories(btfx_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btfx_image PUBLIC btfx_base opencv_core PRIVATE opencv_imgcodecs opencv_imgproc OpenEXR::OpenEXR ${CMAKE_DL_LIBS})
btfx_target_defaults(btfx_image)

add_library(btfx_video MODULE video_module.cpp)
target_include_directories(btfx_video PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(btfx_video PRIVATE opencv_core opencv_videoio)
btfx_target_defaults(btfx_video)
set_target_properties(btfx_video PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)
add_dependencies(btfx_image btfx_video) # whatever links the image library can write a video
target_compile_definitions(btfx_image PRIVATE BTFX_VIDEO_MODULE="$<TARGET_FILE:btfx_video>")

# btfx_image: images on the CPU (OpenCV, OpenEXR): the one sRGB transfer function (srgb.h), image sizes
# from headers alone (image_header.h), the one decoder of PNG/EXR files to linear pixels (linear_image.h), RGBA float images with PNG/EXR writing
# (image_data.h), the comparison CI render diffs use (image_diff.h) and videos of frames (video_writer.h).
add_library(btfx_image STATIC
  image_header.cpp
  linear_image.cpp
  image_data.cpp
  image_diff.cpp
  video_writer.cpp
)
target_include_directories(btfx_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btfx_image PUBLIC btfx_base opencv_core PRIVATE opencv_imgcodecs opencv_imgproc opencv_videoio OpenEXR::OpenEXR)
btfx_target_defaults(btfx_image)

# btfx_capture: the CPU acquisition pipeline and the virtual capture platform (needs compress, OpenCV, OpenMesh).
add_library(btfx_capture INTERFACE)
target_link_libraries(btfx_capture INTERFACE btfx_compress)

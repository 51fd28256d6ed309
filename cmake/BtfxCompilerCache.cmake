# Compiles through ccache (setup.sh installs it) unless BTFX_CCACHE is OFF or a launcher is already set.
# The cache key ignores where the clone lives, so a fresh clone in another folder (CI clones into a
# temporary one) takes the objects of an earlier build of the same files:
# - CCACHE_BASEDIR: paths below the source's parent folder are given to the compiler relative to the
#   build folder (so __FILE__ reads ../../engine/vk/device.cpp);
# - CCACHE_NOHASHDIR: the build folder is not hashed (debug line tables then name the folder of the
#   build that filled the cache: a sanitizer's stack trace names files relative to that).
# An empty cache only costs ccache's own lookups.
option(BTFX_CCACHE "Compile through ccache where it is installed" ON)
if(BTFX_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(BTFX_CCACHE_PROGRAM ccache)
  if(BTFX_CCACHE_PROGRAM)
    # ccache fails a compile it cannot cache (an unwritable cache folder): try one before relying on it.
    set(btfx_ccache_probe ${CMAKE_BINARY_DIR}/CMakeFiles/btfx_ccache_probe)
    file(WRITE ${btfx_ccache_probe}.cpp "int btfx_ccache_probe() { return 0; }\n")
    execute_process(COMMAND ${BTFX_CCACHE_PROGRAM} ${CMAKE_CXX_COMPILER} -c ${btfx_ccache_probe}.cpp -o ${btfx_ccache_probe}.o
                    RESULT_VARIABLE btfx_ccache_result OUTPUT_QUIET ERROR_VARIABLE btfx_ccache_error)
    if(btfx_ccache_result EQUAL 0)
      get_filename_component(btfx_ccache_base "${PROJECT_SOURCE_DIR}/.." ABSOLUTE)
      set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${btfx_ccache_base} CCACHE_NOHASHDIR=1
          ${BTFX_CCACHE_PROGRAM})
      message(STATUS "btfx: compiling through ${BTFX_CCACHE_PROGRAM} (BTFX_CCACHE=OFF to not)")
    else()
      string(STRIP "${btfx_ccache_error}" btfx_ccache_error)
      message(STATUS "btfx: not compiling through ${BTFX_CCACHE_PROGRAM}, which failed a test compile: ${btfx_ccache_error}")
    endif()
  endif()
endif()

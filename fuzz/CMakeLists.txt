# The readers' fuzz targets (fuzz/README.md), one source per target: <target>_fuzz.cpp.
# BTFX_FUZZ (clang): one libFuzzer executable per target, btfx_fuzz_<target>, run by scripts/fuzz.sh.
# Otherwise, with the tests: one executable, btfx_fuzz_replay, that replays every target's seed corpus
# and regression inputs (CTest fuzz.replay.<target>, seconds in all).
set(btfx_fuzz_targets model database rig_json capture_set scene mesh image spirv)
# The libraries each target reads through.
set(btfx_fuzz_libs_model       btfx_format)
set(btfx_fuzz_libs_database    btfx_format)
set(btfx_fuzz_libs_rig_json    btfx_capture)
set(btfx_fuzz_libs_capture_set btfx_capture btfx_image opencv_core opencv_imgcodecs)
set(btfx_fuzz_libs_scene       btfx_scene)
set(btfx_fuzz_libs_mesh        btfx_acquire)
set(btfx_fuzz_libs_image       btfx_image)
set(btfx_fuzz_libs_spirv       btfx_engine)

if(BTFX_FUZZ)
  foreach(target ${btfx_fuzz_targets})
    add_executable(btfx_fuzz_${target} ${target}_fuzz.cpp scratch.cpp)
    target_link_libraries(btfx_fuzz_${target} PRIVATE ${btfx_fuzz_libs_${target}} btfx_base)
    target_link_options(btfx_fuzz_${target} PRIVATE -fsanitize=fuzzer)
    btfx_target_defaults(btfx_fuzz_${target})
    set_target_properties(btfx_fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  endforeach()
elseif(BTFX_TESTS)
  set(sources replay_main.cpp scratch.cpp)
  set(libs btfx_base)
  foreach(target ${btfx_fuzz_targets})
    list(APPEND sources ${target}_fuzz.cpp)
    list(APPEND libs ${btfx_fuzz_libs_${target}})
  endforeach()
  list(REMOVE_DUPLICATES libs)
  add_executable(btfx_fuzz_replay ${sources})
  target_compile_definitions(btfx_fuzz_replay PRIVATE BTFX_FUZZ_REPLAY)
  target_link_libraries(btfx_fuzz_replay PRIVATE ${libs})
  btfx_target_defaults(btfx_fuzz_replay)
  foreach(target ${btfx_fuzz_targets})
    add_test(NAME fuzz.replay.${target}
             COMMAND btfx_fuzz_replay ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                                                 ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    set_tests_properties(fuzz.replay.${target} PROPERTIES LABELS cpu TIMEOUT 60)
  endforeach()
endif()

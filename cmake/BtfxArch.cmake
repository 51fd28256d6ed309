# BTFX_ARCH: the instruction set the whole build targets (GCC -march). The numerical kernels (Eigen's
# products in compress/, the contractions of the power method) run about 1.6 times faster with AVX2 and
# FMA than on the x86-64 baseline (SSE2), measured by `btfx bench compress`. "auto", the default, picks
# x86-64-v3 (AVX2, FMA: Intel Haswell, AMD Excavator and later) when both the compiler and this machine
# support it, else the baseline; "native" tunes for this machine; "" or "baseline" builds portable
# binaries. Every target gets the same flag: Eigen's templates must not be compiled two ways in one
# program. Scalar code is compiled with -ffp-contract=off, so the compiler fuses no a * b + c of its own:
# it rounds as on the baseline (acquisition's texture error on the small rig moved from 9.2 to 12.0 codes
# with contraction on; see acquire/README.md), while Eigen's kernels use FMA explicitly.
set(BTFX_ARCH "auto" CACHE STRING "Target instruction set: auto, native, baseline, or a -march value")

include(CheckCXXCompilerFlag)
include(CheckCXXSourceRuns)

set(_btfx_march "")
if(BTFX_ARCH STREQUAL "auto")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    check_cxx_compiler_flag(-march=x86-64-v3 BTFX_COMPILER_HAS_X86_64_V3)
    if(BTFX_COMPILER_HAS_X86_64_V3)
      check_cxx_source_runs([=[
        int main() {
          __builtin_cpu_init();
          return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2") ? 0 : 1;
        }]=] BTFX_HOST_HAS_X86_64_V3)
      if(BTFX_HOST_HAS_X86_64_V3)
        set(_btfx_march x86-64-v3)
      endif()
    endif()
  endif()
elseif(BTFX_ARCH STREQUAL "native")
  set(_btfx_march native)
elseif(NOT BTFX_ARCH STREQUAL "" AND NOT BTFX_ARCH STREQUAL "baseline")
  set(_btfx_march ${BTFX_ARCH})
endif()

if(_btfx_march)
  add_compile_options(-march=${_btfx_march} -ffp-contract=off)
  message(STATUS "btfx: building for -march=${_btfx_march} (BTFX_ARCH=${BTFX_ARCH})")
else()
  message(STATUS "btfx: building for the baseline instruction set (BTFX_ARCH=${BTFX_ARCH})")
endif()

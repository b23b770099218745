# Resolves GOUGE_SIMD (CMakeLists.txt) to compile options for every target
# (GOUGE_SIMD_FLAGS, also gouge_core's interface: plugins built against an
# installed gouge get them), and GOUGE_SIMD_RESOLVED (sse2, avx2 or avx512)
# for the runs' build record.
set(_gouge_simd "${GOUGE_SIMD}")
if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set(_gouge_simd "sse2")  # the name of the narrowest form: two lanes, or one without SSE2
elseif(_gouge_simd STREQUAL "auto")
  # The build machine's CPU, asked at configure time.
  set(_probe "${CMAKE_BINARY_DIR}/CMakeFiles/gouge_simd_probe.c")
  file(WRITE "${_probe}" [=[
#include <stdio.h>
int main(void) {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") &&
      __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx2") &&
      __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2"))
    puts("avx512");
  else if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2"))
    puts("avx2");
  else
    puts("sse2");
  return 0;
}
]=])
  try_run(_run _compiled "${CMAKE_BINARY_DIR}/CMakeFiles/gouge_simd_probe" "${_probe}" RUN_OUTPUT_VARIABLE _out)
  if(_compiled AND _run EQUAL 0)
    string(STRIP "${_out}" _gouge_simd)
  else()
    set(_gouge_simd "sse2")
  endif()
endif()
set(GOUGE_SIMD_FLAGS "")
if(_gouge_simd STREQUAL "avx512")
  set(GOUGE_SIMD_FLAGS -march=x86-64-v4)
elseif(_gouge_simd STREQUAL "avx2")
  set(GOUGE_SIMD_FLAGS -march=x86-64-v3)
elseif(NOT _gouge_simd STREQUAL "sse2")
  message(FATAL_ERROR "GOUGE_SIMD=${GOUGE_SIMD}: expected auto, sse2, avx2 or avx512")
endif()
add_compile_options(${GOUGE_SIMD_FLAGS})
set(GOUGE_SIMD_RESOLVED "${_gouge_simd}")
message(STATUS "gouge SIMD: ${GOUGE_SIMD_RESOLVED} (GOUGE_SIMD=${GOUGE_SIMD})")

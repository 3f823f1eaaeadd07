# The architecture and floating-point flags the project sets itself (docs/build_flags.md).
#
#   WCBSMPM_ARCH        -march=<value> for every target. Default, decided at the first configure of a build tree:
#                       x86-64-v3 when the compiler accepts -march=x86-64-v3 AND a probe compiled with it runs on this
#                       machine (AVX2, FMA, BMI2 executed, and __builtin_cpu_supports agrees); otherwise portable.
#                       Accepts: x86-64-v3, native, any other -march value the compiler takes, auto (detect again),
#                       portable / OFF / none (no -march: the compiler's baseline, e.g. plain x86-64 or arm64).
#   WCBSMPM_FP_CONTRACT -ffp-contract=<value>: fast (default), on or off.
#
# Results: WCBSMPM_CXX_FLAGS_PROJECT (one string, recorded in every run's manifest.json) and add_compile_options()
# for every target defined after the include.
include_guard(GLOBAL)
include(CheckCXXCompilerFlag)
include(CheckCXXSourceRuns)
include(CMakePushCheckState)

# Does the compiler take -march=x86-64-v3, and does a program built with it run here? Sets ${out} to TRUE or FALSE.
function(wcbsmpm_x86_64_v3_runs_here out)
  set(${out} FALSE PARENT_SCOPE)
  check_cxx_compiler_flag(-march=x86-64-v3 WCBSMPM_COMPILER_HAS_MARCH_X86_64_V3)
  if(NOT WCBSMPM_COMPILER_HAS_MARCH_X86_64_V3)
    return()
  endif()
  if(CMAKE_CROSSCOMPILING AND NOT CMAKE_CROSSCOMPILING_EMULATOR)
    message(STATUS "wcbsmpm: cross-compiling, the target CPU cannot be probed")
    return()
  endif()
  cmake_push_check_state(RESET)
  set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
  # Executes AVX2, FMA, BMI2 and LZCNT instructions (a CPU without them stops with SIGILL: the check fails) and asks
  # the CPU (and, for AVX, the OS through XGETBV) as well.
  check_cxx_source_runs([=[
#include <immintrin.h>
#include <cstdint>
int main() {
  __builtin_cpu_init();
  if (!(__builtin_cpu_supports("avx") && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
        __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2")))
    return 1;
  volatile double a = 1.5, b = 2.0, c = 0.25;
  volatile std::uint64_t m = 0xF0F0u, x = 0xFFFFu;
  __m256d r = _mm256_fmadd_pd(_mm256_set1_pd(a), _mm256_set1_pd(b), _mm256_set1_pd(c));
  __m256i s = _mm256_add_epi64(_mm256_set1_epi64x(static_cast<long long>(m)), _mm256_set1_epi64x(1));
  double d[4];
  long long t[4];
  _mm256_storeu_pd(d, r);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(t), s);
  const std::uint64_t dep = _pdep_u64(x, m), lz = _lzcnt_u64(m);
  return (d[3] == 3.25 && t[0] == 0xF0F1 && dep == 0xF0F0u && lz == 48) ? 0 : 2;
}
]=] WCBSMPM_CPU_RUNS_X86_64_V3)
  cmake_pop_check_state()
  if(WCBSMPM_CPU_RUNS_X86_64_V3)
    set(${out} TRUE PARENT_SCOPE)
  endif()
endfunction()

set(_wcbsmpm_arch_doc "-march for every target: x86-64-v3, native, another -march value, auto (detect), or portable/OFF (no -march). Default: x86-64-v3 where the compiler and this CPU support it, else portable")
if(NOT DEFINED CACHE{WCBSMPM_ARCH})
  set(WCBSMPM_ARCH auto CACHE STRING "${_wcbsmpm_arch_doc}")
endif()
set_property(CACHE WCBSMPM_ARCH PROPERTY STRINGS x86-64-v3 native auto portable)
# auto is resolved once and written back, so the cache (and ccmake) shows what was chosen.
string(TOLOWER "${WCBSMPM_ARCH}" _wcbsmpm_arch)
if(_wcbsmpm_arch STREQUAL "auto")
  wcbsmpm_x86_64_v3_runs_here(_wcbsmpm_v3)
  if(_wcbsmpm_v3)
    set(_wcbsmpm_arch x86-64-v3)
  else()
    set(_wcbsmpm_arch portable)
  endif()
  set_property(CACHE WCBSMPM_ARCH PROPERTY VALUE ${_wcbsmpm_arch})
  message(STATUS "wcbsmpm: WCBSMPM_ARCH=auto resolved to ${_wcbsmpm_arch}")
endif()

set(_wcbsmpm_flags)
if(NOT _wcbsmpm_arch OR _wcbsmpm_arch MATCHES "^(portable|none|off|no|false|0)$")
  set(_wcbsmpm_arch_flag "")
else()
  set(_wcbsmpm_arch_flag "-march=${WCBSMPM_ARCH}")
  string(MAKE_C_IDENTIFIER "WCBSMPM_COMPILER_HAS_MARCH_${WCBSMPM_ARCH}" _wcbsmpm_var)
  string(TOUPPER "${_wcbsmpm_var}" _wcbsmpm_var)
  check_cxx_compiler_flag(${_wcbsmpm_arch_flag} ${_wcbsmpm_var})
  if(NOT ${_wcbsmpm_var})
    message(FATAL_ERROR "wcbsmpm: WCBSMPM_ARCH=${WCBSMPM_ARCH}: ${CMAKE_CXX_COMPILER} does not accept ${_wcbsmpm_arch_flag}; use portable")
  endif()
  if(_wcbsmpm_arch STREQUAL "x86-64-v3")
    wcbsmpm_x86_64_v3_runs_here(_wcbsmpm_v3)
    if(NOT _wcbsmpm_v3)
      message(WARNING "wcbsmpm: WCBSMPM_ARCH=x86-64-v3, but this machine cannot run x86-64-v3 code: the solver and the tests will not run here")
    endif()
  endif()
  list(APPEND _wcbsmpm_flags ${_wcbsmpm_arch_flag})
endif()

# Contraction stated, not left to the compiler's default. fast is GCC's default for C++ (-std=c++20 and gnu++20
# alike; only ISO C modes default to off) and what every earlier result of the project was computed with; Clang's
# default is on (contract within one expression). GCC before 14 treats on as off.
set(WCBSMPM_FP_CONTRACT fast CACHE STRING "-ffp-contract for every target: fast (default, GCC's C++ default), on or off")
set_property(CACHE WCBSMPM_FP_CONTRACT PROPERTY STRINGS fast on off)
if(NOT WCBSMPM_FP_CONTRACT MATCHES "^(fast|on|off)$")
  message(FATAL_ERROR "wcbsmpm: WCBSMPM_FP_CONTRACT=${WCBSMPM_FP_CONTRACT}: expected fast, on or off")
endif()
string(TOUPPER "WCBSMPM_COMPILER_HAS_FP_CONTRACT_${WCBSMPM_FP_CONTRACT}" _wcbsmpm_var)
check_cxx_compiler_flag(-ffp-contract=${WCBSMPM_FP_CONTRACT} ${_wcbsmpm_var})
if(${_wcbsmpm_var})
  list(APPEND _wcbsmpm_flags -ffp-contract=${WCBSMPM_FP_CONTRACT})
else()
  message(WARNING "wcbsmpm: ${CMAKE_CXX_COMPILER} does not accept -ffp-contract=${WCBSMPM_FP_CONTRACT}; contraction is the compiler's default")
endif()

add_compile_options(${_wcbsmpm_flags})
list(JOIN _wcbsmpm_flags " " WCBSMPM_CXX_FLAGS_PROJECT)
message(STATUS "wcbsmpm: project compile flags: ${WCBSMPM_CXX_FLAGS_PROJECT}")

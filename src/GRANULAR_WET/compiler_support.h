/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_WET: wet frictional spheres for LAMMPS (GPL-2.0, as LAMMPS).

   The compiler-specific attributes of the package, in one place. GCC and
   clang (both define __GNUC__) get forced inlining of the kernel's steps,
   x86 target attributes for the AVX2 and AVX-512 copies of the batch loop
   and the run-time CPU check; any other compiler builds the portable loop
   with plain inline functions. No LAMMPS includes.
------------------------------------------------------------------------- */

#ifndef GRANULAR_WET_COMPILER_SUPPORT_H
#define GRANULAR_WET_COMPILER_SUPPORT_H

// the batch loop vectorises only when its steps are inlined into it
#if defined(__GNUC__)
#define GW_ALWAYS_INLINE __attribute__((always_inline)) inline
#else
#define GW_ALWAYS_INLINE inline
#endif

// per-function instruction sets, so that the plugin itself stays generic x86-64
#if defined(__GNUC__) && defined(__x86_64__)
#define GRANULAR_WET_X86_SIMD 1
#define GW_TARGET_AVX2 __attribute__((target("avx2,fma")))
#define GW_TARGET_AVX512 __attribute__((target("avx512f,avx512dq,avx512vl,avx2,fma")))
#endif

namespace GranularWet {

// what the CPU running the plugin has (false where the build has no x86 SIMD copies)
inline bool cpu_avx2()
{
#ifdef GRANULAR_WET_X86_SIMD
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

inline bool cpu_avx512()
{
#ifdef GRANULAR_WET_X86_SIMD
  return cpu_avx2() && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512vl");
#else
  return false;
#endif
}

}    // namespace GranularWet

#endif

/*
 * hb_vec.h — HB_VEC_CLONES: where the compiler and the C library can dispatch at run time
 * (GCC, x86-64, glibc's ifunc), a hot loop is also compiled for AVX2 (four doubles a vector
 * instead of SSE2's two) and the processor picks; the arithmetic is the same element by
 * element (no FMA: ISO C11 builds do not contract), so the results are the same to the bit on
 * either.  Each use says which measurement justifies it.
 */
#ifndef HB_VEC_H
#define HB_VEC_H

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define HB_VEC_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define HB_VEC_CLONES
#endif

#endif

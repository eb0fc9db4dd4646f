#pragma once
// The hot loops over the body's elements are built twice, for AVX2 (x86-64-v3, 8 floats a
// step) and for any x86-64 (SSE2, 4 a step); the loader picks the one the CPU runs. Both
// compute the same floats: their files are built without FMA contraction.
// Their files are compiled as listed by egoreach_vectorised_sources() (core/CMakeLists.txt).

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define EGOREACH_VECTOR_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define EGOREACH_VECTOR_CLONES
#endif

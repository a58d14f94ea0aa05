// Function multiversioning for the estimation library's hot loops: the loops are written for
// the auto-vectorizer, and the clones let one binary use the widest vector unit the machine
// has (GCC on x86-64; elsewhere one portable version).
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define TACTEX_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define TACTEX_VECTOR_CLONES
#endif

// Compiled with -mavx512f -mavx512dq -mavx512vl -mavx2 -mfma (src/CMakeLists.txt).
#define WCTGV_KERNEL_ISA avx512
#define WCTGV_KERNEL_SUPPORTED                                                \
  (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && \
   __builtin_cpu_supports("avx512vl"))
#include "sph/pair_kernels.inl"

// Compiled with -mavx2 -mfma (src/CMakeLists.txt).
#define WCTGV_KERNEL_ISA avx2
#define WCTGV_KERNEL_SUPPORTED (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
#include "sph/pair_kernels.inl"

// Baseline x86-64 (SSE2): runs anywhere.
#define WCTGV_KERNEL_ISA generic
#include "sph/pair_kernels.inl"

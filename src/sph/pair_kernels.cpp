#include "sph/pair_kernels.hpp"

namespace wctgv::sph::kernels {

const Table& best() {
  static const Table t = avx512::supported() ? avx512::table()
                         : avx2::supported() ? avx2::table()
                                             : generic::table();
  return t;
}

}  // namespace wctgv::sph::kernels

# Sourced by the scripts, the one place they find the repository and its build: sets
#   repo    the repository root (this file is scripts/lib/build-dir.sh in it)
#   build   $WCTGV_BUILD_DIR, default build (as scripts/setup builds it), against repo unless
#           absolute, so a script finds it from any working directory
#   wctgv   $WCTGV where given, else $build/src/wctgv
# and build_dir VARIABLE DEFAULT, another build directory named the same way (build-asan, the
# fuzz build).
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build_dir() {
  local dir=${!1:-$2}
  [[ $dir = /* ]] || dir=$repo/$dir
  printf '%s\n' "$dir"
}
build=$(build_dir WCTGV_BUILD_DIR build)
wctgv=${WCTGV:-$build/src/wctgv}

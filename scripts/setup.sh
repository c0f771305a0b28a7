# softmotion — shared set-up for scripts/demo and scripts/test (sourced, not run).
#
# Installs the Debian packages the project needs when they are missing (as root,
# or through sudo), then configures the Release build in build/release.

SOFTMOTION_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SOFTMOTION_BUILD="${SOFTMOTION_BUILD_DIR:-$SOFTMOTION_ROOT/build/release}"

# Packages: compiler and CMake; Eigen (the library); nlohmann-json (the CLI);
# GoogleTest, Google Benchmark and GLPK (tests: GLPK solves the independent
# time-optimality reference); MuJoCo and matplotlib (the simulated PA10 demo);
# Doxygen (the API reference, whose warning-free build is a test).
SOFTMOTION_PACKAGES=(
  g++ cmake make pkg-config
  libeigen3-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libglpk-dev
  libmujoco-dev
  doxygen
)

softmotion_missing_packages() {
  local missing=()
  for p in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  echo "${missing[@]}"
}

softmotion_install_packages() {
  local missing
  missing="$(softmotion_missing_packages "$@")"
  [ -z "$missing" ] && return 0
  echo "softmotion: installing missing Debian packages: $missing"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then
      sudo="sudo"
    else
      echo "softmotion: need root or sudo to install: $missing" >&2
      return 1
    fi
  fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  # shellcheck disable=SC2086
  $sudo apt-get install -y -qq --no-install-recommends $missing
}

softmotion_configure() {
  cmake -S "$SOFTMOTION_ROOT" -B "$SOFTMOTION_BUILD" -DCMAKE_BUILD_TYPE=Release \
    -DSOFTMOTION_BUILD_TESTS=ON -DSOFTMOTION_BUILD_EXAMPLES=ON -DSOFTMOTION_BUILD_BENCHMARKS=ON "$@"
}

softmotion_build() {
  cmake --build "$SOFTMOTION_BUILD" -j "$(nproc)" "$@"
}

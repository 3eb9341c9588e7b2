# Sourced by test.sh and demo.sh: installs the Debian packages heliograph needs, once.
# Quiet when everything is already there.
HELIO_DEBIAN_PACKAGES=(
  build-essential gfortran cmake pkg-config
  ocl-icd-opencl-dev opencl-headers opencl-clhpp-headers pocl-opencl-icd clinfo
  libopenmpi-dev openmpi-bin
  libzmq3-dev cppzmq-dev
  libpng-dev libtoml11-dev libgtest-dev libfreetype-dev fonts-dejavu-core
  libcpp-httplib-dev
  ffmpeg python3 python3-numpy python3-matplotlib
  iproute2
)

# helio_install_packages PKG...: installs those of the Debian packages that are missing.
helio_install_packages() {
  local missing=()
  local p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "heliograph: installing missing Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq || return 1
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null || return 1
}

helio_install_deps() { helio_install_packages "${HELIO_DEBIAN_PACKAGES[@]}"; }

# Open MPI refuses to run as root without these; CI and containers run as root.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# Two cores: let mpirun place more ranks than cores in tests and demos.
export OMPI_MCA_rmaps_base_oversubscribe=1

helio_build() {
  local root="$1"
  cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null || return 1
  cmake --build "$root/build" -j2 || return 1
}

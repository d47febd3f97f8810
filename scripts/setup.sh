#!/bin/sh
# Installs the Debian 12 packages slamvp needs, only those that are missing.
# Idempotent; run as root. See README.md "Dependencies" for why each is here.
# `setup.sh fuzz` adds clang and its compiler runtime for the fuzz targets
# (scripts/fuzz.sh): -fsanitize=fuzzer links libclang_rt.fuzzer from
# libclang-rt-14-dev (libfuzzer-14-dev is the same fuzzer as a plain library,
# for a main of one's own; not needed here).
set -eu

PACKAGES="
  build-essential
  cmake
  pkg-config
  git
  libsystemc-dev
  libopencv-dev
  libyaml-cpp-dev
  libcli11-dev
  nlohmann-json3-dev
  libgtest-dev
  libgmock-dev
  libbenchmark-dev
  libunicorn-dev
  gcc-arm-none-eabi
  libnewlib-arm-none-eabi
  libstdc++-arm-none-eabi-newlib
  libeigen3-dev
  zlib1g-dev
  libpng-dev
  gdb-multiarch
  python3
  python3-matplotlib
  parallel
  slurm-wlm
  munge
"
if [ "${1:-}" = "fuzz" ]; then
  PACKAGES="$PACKAGES clang-14 libclang-rt-14-dev"
fi

missing=""
for pkg in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $pkg"
  fi
done

if [ -z "$missing" ]; then
  echo "setup: all packages present" >&2
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "setup: missing packages:$missing (run as root to install them)" >&2
  exit 1
fi

echo "setup: installing$missing" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
# shellcheck disable=SC2086
apt-get install -y -qq --no-install-recommends $missing >/dev/null
echo "setup: done" >&2

#!/usr/bin/env bash
# Installs the Debian packages swarmswitch needs (when missing; needs root) and builds it into
# build/ (or $SWARM_BUILD_DIR) with CMake + Ninja.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SWARM_BUILD_DIR:-$here/build}

packages=(build-essential cmake ninja-build pkg-config ccache
          libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
          libeigen3-dev libyaml-cpp-dev libssl-dev libgtest-dev libwebsocketpp-dev libasio-dev
          iproute2 util-linux procps openssl
          clang-format
          python3-matplotlib python3-yaml chromium
          cyclonedds-dev cyclonedds-tools tshark
          slurm-wlm munge parallel)
# shellcheck source=launch/packages.sh
source "$here/launch/packages.sh"
ensure_packages build.sh "${packages[@]}"

cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE:-RelWithDebInfo}
cmake --build "$build" -j "${SWARM_JOBS:-2}"

#!/usr/bin/env bash
# Installs the Debian packages swarmswitch needs (when missing; needs root) and builds it into
# build/ (or $SWARM_BUILD_DIR) with CMake + Ninja.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SWARM_BUILD_DIR:-$here/build}

packages=(build-essential cmake ninja-build pkg-config
          libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
          libeigen3-dev libyaml-cpp-dev libssl-dev libgtest-dev
          iproute2 util-linux procps
          clang-format
          python3-matplotlib python3-yaml)
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "build.sh: installing ${missing[*]}" >&2
    sudo=
    [ "$(id -u)" -eq 0 ] || sudo=sudo
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE:-RelWithDebInfo}
cmake --build "$build" -j "${SWARM_JOBS:-2}"

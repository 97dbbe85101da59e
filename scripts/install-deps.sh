#!/usr/bin/env bash
# Installs every Debian 12 package augmap needs to build, test and package.
# Idempotent: packages already present are skipped; apt runs only when something is missing.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config ninja-build ccache
  zlib1g-dev libeigen3-dev libopencv-dev
  nlohmann-json3-dev libyaml-cpp-dev
  libceres-dev
  qt6-base-dev qt6-declarative-dev libgl-dev qt6-websockets-dev
  qml6-module-qtquick qml6-module-qtquick-controls qml6-module-qtquick-layouts
  qml6-module-qtquick-window qml6-module-qtquick-templates qml6-module-qtquick-dialogs
  qml6-module-qtqml-workerscript qml6-module-qttest
  qml6-module-qt-labs-folderlistmodel
  qml6-module-qtcharts libqt6svg6
  dpkg-dev file valgrind
  # clang: the sanitizer and libFuzzer builds of CI (scripts/run-sanitizers.sh, tests/fuzz)
  clang libclang-rt-14-dev
  librsvg2-bin appstream desktop-file-utils
  # ROS 1 (Debian's Noetic-level 1.15): the native link (ros1/, augmap-cli ros) and its tests
  ros-core libroscpp-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev
  libtf2-ros-dev libtf2-msgs-dev
  python3-rospy python3-rosbag python3-rostopic python3-sensor-msgs python3-nav-msgs
  python3-geometry-msgs python3-tf2-msgs python3-tf2-ros
)

# Node runs the rosbridge tests with roslibjs (tests/rosbridge). Debian 12's nodejs is 18; a
# newer Node already installed (e.g. 20 from elsewhere) is used as it is.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  PACKAGES+=(nodejs npm)
fi

# roslibjs and ws for the rosbridge tests, exactly as pinned in tests/rosbridge/package-lock.json;
# installed again only when the lock file changed.
install_node_modules() {
  local dir
  dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/rosbridge"
  if [ -f "$dir/node_modules/.augmap-lock" ] && cmp -s "$dir/package-lock.json" "$dir/node_modules/.augmap-lock"; then
    return
  fi
  echo "install-deps: npm ci in tests/rosbridge"
  (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
  cp "$dir/package-lock.json" "$dir/node_modules/.augmap-lock"
}

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  install_node_modules
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
install_node_modules
echo "install-deps: done"

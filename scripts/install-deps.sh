#!/usr/bin/env bash
# Installs every Debian 12 package augmap needs to build, test and package.
# Idempotent: packages already present are skipped; apt runs only when something is missing.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config ninja-build
  zlib1g-dev libeigen3-dev libopencv-dev
  nlohmann-json3-dev libyaml-cpp-dev
  qt6-base-dev qt6-declarative-dev libgl-dev qt6-websockets-dev
  qml6-module-qtquick qml6-module-qtquick-controls qml6-module-qtquick-layouts
  qml6-module-qtquick-window qml6-module-qtquick-templates qml6-module-qtquick-dialogs
  qml6-module-qtqml-workerscript qml6-module-qttest
  qml6-module-qt-labs-folderlistmodel
  dpkg-dev file valgrind
  librsvg2-bin appstream desktop-file-utils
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

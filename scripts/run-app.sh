#!/usr/bin/env bash
# Installs what is missing, builds augmap (Release) and launches it on the built-in simulated lab.
# Extra arguments go to augmap (e.g. --scenario lab-slip, or a CARMEN log path).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --target augmap augmap-cli
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ] && [ -z "${QT_QPA_PLATFORM:-}" ]; then
  echo "run-app: built build/app/augmap, but this machine has no display (DISPLAY and WAYLAND_DISPLAY are unset)."
  echo "  Map the lab headless:     build/app/augmap-cli run --scenario lab --out /tmp/lab-map"
  echo "  Or in a virtual display:  apt-get install -y xvfb && xvfb-run -a build/app/augmap"
  exit 0
fi
exec build/app/augmap --scenario lab "$@"

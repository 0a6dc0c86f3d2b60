#!/usr/bin/env bash
# Install everything thermscout and its tests need on a fresh Debian 12 machine:
# ROS 1 and Chromium from Debian, then a venv (with Debian's site packages, for rospy) holding
# thermscout and its Python dependencies. Safe to run again; skips what is already there.
set -euo pipefail
cd "$(dirname "$0")/.."

DEB_PACKAGES=(
  python3-venv
  ros-core python3-rospy python3-rosbag python3-sensor-msgs python3-std-msgs python3-geometry-msgs
  python3-nav-msgs python3-visualization-msgs python3-genpy python3-rostopic python3-roslaunch
  ros-std-msgs ros-sensor-msgs ros-geometry-msgs ros-nav-msgs ros-visualization-msgs
  chromium chromium-driver
)

missing=()
for pkg in "${DEB_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if [ "${#missing[@]}" -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "setup: installing Debian packages: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

if [ ! -x .venv/bin/python ]; then
  echo "setup: creating .venv"
  /usr/bin/python3 -m venv --system-site-packages .venv
fi
.venv/bin/python -m pip install -q --upgrade pip
.venv/bin/python -m pip install -q -e ".[all,test]"
echo "setup: done ($(.venv/bin/thermscout --version))"

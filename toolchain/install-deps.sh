#!/bin/sh
# Installs the Debian 12 packages LineMaster needs, and only those missing.
# Idempotent: a second run installs nothing. Uses sudo when not root.
set -eu

PACKAGES="cmake make g++ pkg-config
gcc-avr avr-libc binutils-avr avrdude
simavr libsimavr-dev libelf-dev
googletest libgtest-dev
libcli11-dev nlohmann-json3-dev
python3 python3-matplotlib
parallel
arduino-core-avr arduino-builder
clang-14 libclang-rt-14-dev
libcpp-httplib-dev chromium chromium-driver python3-selenium"

missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -z "$missing" ]; then
  echo "install-deps: all $(echo $PACKAGES | wc -w) Debian packages present"
  exit 0
fi

echo "install-deps: installing:$missing"
if [ "$(id -u)" -eq 0 ]; then
  SUDO=""
elif command -v sudo >/dev/null 2>&1; then
  SUDO="sudo"
else
  echo "install-deps: error: not root and sudo is not available; install as root:" >&2
  echo "  apt-get install$missing" >&2
  exit 1
fi

if ! command -v apt-get >/dev/null 2>&1; then
  echo "install-deps: error: apt-get not found; this script expects Debian 12 (bookworm)" >&2
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive
if ! $SUDO apt-get update -q; then
  echo "install-deps: error: 'apt-get update' failed (no network or no package mirror?)" >&2
  exit 1
fi
# shellcheck disable=SC2086
if ! $SUDO apt-get install -y -q --no-install-recommends $missing; then
  echo "install-deps: error: could not install:$missing" >&2
  exit 1
fi
echo "install-deps: done"

#!/usr/bin/env bash
# Set up sarbot on a fresh Debian/Ubuntu machine: Debian packages, a virtual
# environment in .venv, and the package with its dependencies.
#   scripts/setup.sh          # runtime
#   scripts/setup.sh --test   # runtime + test and training dependencies (PyTorch, CPU)
# Needs Python >= 3.11. Installs Debian packages with apt-get when run as root (or
# with passwordless sudo); otherwise stops and prints the exact command to run.
set -euo pipefail
cd "$(dirname "$0")/.."

extras=""
[ "${1:-}" = "--test" ] && extras="[test,train]"  # train: PyTorch for the network trainer and its tests

# Debian packages: headless OpenGL for MuJoCo rendering (EGL, OSMesa); for the tests also
# Chromium, the browser the operator console's end-to-end tests drive (through Playwright).
DEB_PACKAGES=(libegl1 libgl1 libgl1-mesa-dri libopengl0 libosmesa6)
[ "${1:-}" = "--test" ] && DEB_PACKAGES+=(chromium)

PY=${PYTHON:-python3}
if ! command -v "$PY" >/dev/null; then
  echo "sarbot setup: $PY not found; install Python >= 3.11 (e.g. apt-get install -y python3 python3-venv)" >&2
  exit 1
fi
if ! "$PY" -c 'import sys; sys.exit(sys.version_info < (3, 11))'; then
  echo "sarbot setup: $("$PY" --version) is too old; sarbot needs Python >= 3.11 (set PYTHON=/path/to/python3.11)" >&2
  exit 1
fi
"$PY" -c 'import ensurepip, venv' 2>/dev/null || DEB_PACKAGES+=(python3-venv)

missing=()
if command -v dpkg-query >/dev/null; then
  for p in "${DEB_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
fi
if [ ${#missing[@]} -gt 0 ]; then
  cmd="apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends ${missing[*]}"
  if [ "$(id -u)" = 0 ]; then
    echo "sarbot setup: installing Debian packages: ${missing[*]}" >&2
    sh -c "$cmd" >/dev/null
  elif command -v sudo >/dev/null && sudo -n true 2>/dev/null; then
    echo "sarbot setup: installing Debian packages with sudo: ${missing[*]}" >&2
    sudo -n sh -c "$cmd" >/dev/null
  else
    echo "sarbot setup: missing Debian packages. Run this, then run setup again:" >&2
    echo "  sudo sh -c '$cmd'" >&2
    exit 1
  fi
fi

[ -x .venv/bin/python ] || "$PY" -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip >/dev/null
.venv/bin/python -m pip install -q -e ".${extras}"
echo "sarbot setup: done ($(.venv/bin/sarbot --version))" >&2

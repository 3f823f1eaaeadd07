#!/usr/bin/env bash
# Installs the build, test and report dependencies from Debian's archive (nothing else is downloaded).
set -euo pipefail
packages=(
  cmake ninja-build g++ git
  libeigen3-dev libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev libfccp-dev
  libgtest-dev libgmock-dev libbenchmark-dev libpng-dev libxml2-dev pkg-config
  libcmark-gfm-dev libcmark-gfm-extensions-dev
  gnuplot-nox
  python3-numpy
)
# Optional groups: "fuzz" (clang and its libFuzzer runtime), "browser" (Chromium for the report test), "peer"
# (PySPH, the peer solver of the main job, for Debian's /usr/bin/python3).
for group in "$@"; do
  case "$group" in
    fuzz) packages+=(clang libclang-rt-14-dev) ;;
    browser) packages+=(chromium) ;;
    peer) packages+=(python3-pysph) ;;
    *) echo "install_deps.sh: unknown group '$group'" >&2; exit 1 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
echo "installing: ${missing[*]}" >&2
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2

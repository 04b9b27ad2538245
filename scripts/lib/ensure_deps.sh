#!/usr/bin/env bash
# Installs the Debian packages listed in .ci/debian-packages.txt that are missing.
# Idempotent: when everything is installed it does nothing (no apt-get update).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
mapfile -t pkgs < <(grep -v '^\s*#' "$here/.ci/debian-packages.txt" | sed '/^\s*$/d')
missing=()
for p in "${pkgs[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "ensure_deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"

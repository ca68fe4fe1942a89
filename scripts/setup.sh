#!/usr/bin/env bash
# Installs the Debian packages of scripts/debian-packages.txt (or of the list file given as the argument, e.g.
# scripts/debian-packages-paper.txt) that are missing. Idempotent; needs root (or sudo).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
list="${1:-$here/debian-packages.txt}"
mapfile -t wanted < <(grep -v '^\s*#' "$list" | grep -v '^\s*$')
missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "setup: installing ${missing[*]}"
sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# tools/venv_install.sh SET LOG - the Makefile's venv: create .venv if it is missing (with an
# up-to-date pip), then `pip install -c constraints.txt -e '.[SET]'` (SET: demo or test, the
# sets of pyproject.toml). pip's full output goes to LOG; one line per package it collects or
# downloads is shown, so a long install is never silent; on failure, LOG's last lines.
set -euo pipefail
cd "$(dirname "$0")/.."
set_name=$1
log=$2
py=.venv/bin/python
mkdir -p "$(dirname "$log")"
if [ ! -x "$py" ]; then
  echo "   creating .venv"
  python3 -m venv .venv || {
    SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
    $SUDO apt-get install -y -qq python3-venv && python3 -m venv .venv; }
  "$py" -m pip install -q --upgrade pip
fi
if ! "$py" -m pip install --progress-bar off -c constraints.txt -e ".[$set_name]" 2>&1 | tee "$log" |
    { grep --line-buffered -E '^(Collecting|Downloading|Successfully|ERROR|WARNING)' || true; } |
    sed -u 's/^/   /'; then
  echo "pip install -e '.[$set_name]' failed; the last lines of $log:"
  tail -30 "$log"
  exit 1
fi

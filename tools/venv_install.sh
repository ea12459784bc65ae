#!/usr/bin/env bash
# tools/venv_install.sh SET LOG - the Makefile's venv: create .venv if it is missing (with an
# up-to-date pip), then `pip install -c constraints.txt -e '.[SET]'` (SET: demo or test, the
# sets of pyproject.toml). pip's full output goes to LOG; shown are a line per wheel it
# downloads (with its size), the number of packages it installs and, whenever pip has said
# nothing for 10 s (unpacking and byte-compiling a large set), that it is still at work. On
# failure, LOG's last lines.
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
: >"$log"
"$py" -m pip install --progress-bar off -c constraints.txt -e ".[$set_name]" >"$log" 2>&1 &
pip_pid=$!
tail -n +1 -f --pid="$pip_pid" "$log" | awk '
  /^ *Downloading / { sub(/^ */, ""); print "   " $0; fflush() }
  /^Installing collected packages/ { n = split($0, a, ","); print "   installing " n " packages"; fflush() }
  /^Successfully installed/ { print "   installed"; fflush() }
  /ERROR|WARNING/ { print "   " $0; fflush() }' &
show_pid=$!
start=$SECONDS; last=-1; quiet=0
while kill -0 "$pip_pid" 2>/dev/null; do
  sleep 1
  size=$(stat -c %s "$log")
  if [ "$size" = "$last" ]; then quiet=$((quiet + 1)); else quiet=0; last=$size; fi
  if [ "$quiet" -ge 10 ]; then echo "   pip is still at work ($((SECONDS - start)) s)"; quiet=0; fi
done
rc=0; wait "$pip_pid" || rc=$?
wait "$show_pid" || true
if [ "$rc" != 0 ]; then
  echo "pip install -e '.[$set_name]' failed (exit $rc); the last lines of $log:"
  tail -30 "$log"
  exit 1
fi

#!/bin/sh
# can_vm.sh BUILD_DIR [CTEST_REGEX] - run the CAN tests inside a small VM with vcan0,
# for hosts whose kernel has no CAN (DESIGN.md section 2). Needs qemu-system-x86,
# linux-image-amd64 and virtme-ng (vng); TCG only, so allow a minute or two.
set -eu
build=$(cd "${1:?usage: can_vm.sh BUILD_DIR [CTEST_REGEX]}" && pwd)
regex=${2:-can}
kernel=$(ls /boot/vmlinuz-* | sort -V | tail -n 1)
vng=${VNG:-vng}
exec "$vng" --run "$kernel" --disable-kvm --user root --rwdir "$build" --exec \
  "modprobe vcan && ip link add dev vcan0 type vcan && ip link set up vcan0 && \
   ctest --test-dir '$build' -R '$regex' --output-on-failure"

#!/usr/bin/env bash
# usage: run-qemu.sh ELF PART COUNTS_FILE
# Boots ELF on PART's QEMU board with semihosting, under `timeout`, with the
# instruction-count plugin (built here from ../qemu-plugin/insncount.c on
# first use). The firmware's semihosting output goes to stdout; COUNTS_FILE
# gets "total N" and one "region I N" line per bench_start/bench_stop pair.
# The exit status is the firmware's (0 pass, 1 fail), 124 on a hang.
set -euo pipefail
. "$(dirname "$0")/parts.sh"
elf=$1; part=$2; counts=$3
board=$(part_board "$part"); cpu=$(part_cpu "$part")
plugin=$FIRMWARE_TARGET/qemu-plugin/libinsncount.so
src=$FIRMWARE_DIR/qemu-plugin/insncount.c
if [ ! -f "$plugin" ] || [ "$src" -nt "$plugin" ]; then
  mkdir -p "$(dirname "$plugin")"
  gcc -O2 -shared -fPIC -fvisibility=hidden -o "$plugin.tmp" "$src"
  mv "$plugin.tmp" "$plugin"
fi
nm=$(rustc --print sysroot)/lib/rustlib/$(rustc -vV | sed -n 's/^host: //p')/bin/llvm-nm
addr() { "$nm" "$elf" | awk -v s="$1" '$3 == s { print "0x" $1 }'; }
start=$(addr bench_start); stop=$(addr bench_stop)
[ -n "$start" ] && [ -n "$stop" ] || { echo "no bench_start/bench_stop symbols in $elf" >&2; exit 2; }
# Output goes to a file, never a pipe: QEMU hangs when a pipe reader leaves.
INSNCOUNT_OUT=$counts timeout "${FIRMWARE_QEMU_TIMEOUT:-120}" qemu-system-arm \
  -machine "$board" -cpu "$cpu" -nographic -monitor none -serial none \
  -semihosting-config enable=on,target=native \
  -icount shift=6,align=off,sleep=off \
  -plugin "$plugin,start=$start,stop=$stop" -d plugin -D /dev/null \
  -kernel "$elf"

#!/usr/bin/env bash
# usage: find-panics.sh CASE_DIR PART
# Names the panic sites that keep the `panic-never` link of a case package
# (from make-case.sh) from passing: builds its `nopanic` bin with the
# `find-panics` handler (which links), then lists every call into a
# core::panicking-like function with its source location and inline chain
# (addr2line -i). Prints "no panic sites" when there are none.
# Needs arm-none-eabi-addr2line (Debian: binutils-arm-none-eabi).
set -euo pipefail
. "$(dirname "$0")/parts.sh"
case_dir=$1; part=$2
command -v arm-none-eabi-addr2line >/dev/null || { echo "SKIPPED: arm-none-eabi-addr2line not installed" >&2; exit 2; }
elf=$("$(dirname "$0")/build-case.sh" "$case_dir" "$part" nopanic find-panics)
bin=$(rustc --print sysroot)/lib/rustlib/$(rustc -vV | sed -n 's/^host: //p')/bin
# Functions whose only job is to panic.
pattern='core::panicking|panic_bounds_check|slice_index_fail|slice_(start|end)_index|unwrap_failed|expect_failed|assert_failed|rust_begin_unwind|panic_const|panic_fmt|panic_nounwind|str_index_overflow|slice_error_fail|len_mismatch_fail|copy_from_slice::len_mismatch'
"$bin/llvm-objdump" -d --no-show-raw-insn -C "$elf" | awk -v pat="$pattern" '
  /^[0-9a-f]+ <.*>:$/ { fn = $0; sub(/^[0-9a-f]+ </, "", fn); sub(/>:$/, "", fn); next }
  /\tb[a-z.]*\t/ {
    if (fn ~ pat) next
    if (match($0, /<[^>]*>/)) {
      target = substr($0, RSTART + 1, RLENGTH - 2)
      if (target ~ pat) { addr = $1; sub(/:$/, "", addr); print addr "\t" target "\t" fn }
    }
  }' > "$elf.panic-sites"
if [ ! -s "$elf.panic-sites" ]; then
  echo "no panic sites in $elf"
  exit 0
fi
echo "panic sites in $elf:"
: > "$elf.panic-lines"
while IFS=$'\t' read -r addr target fn; do
  echo "== 0x$addr calls $target (in $fn)"
  chain=$(arm-none-eabi-addr2line -i -f -C -e "$elf" "0x$addr" | paste - -)
  echo "$chain" | sed 's/^/   /'
  # The innermost frame outside the standard library is the site to fix.
  echo "$chain" | awk -F'\t' '$1 !~ /^(<)?(core|alloc|compiler_builtins)::/ { print $2 "  " $1; exit }' \
    >> "$elf.panic-lines"
done < "$elf.panic-sites"
echo
echo "summary (count, innermost frame outside the standard library):"
sort "$elf.panic-lines" | uniq -c | sort -rn
exit 1

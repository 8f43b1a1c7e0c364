#!/usr/bin/env bash
# usage: build-case.sh CASE_DIR PART BIN [FEATURE...]
# Release build of one bin of a case package (from make-case.sh) for PART
# (m7 or m4); BIN "host" builds for the host instead. Prints the binary's path.
# Each part has its own target directory, so switching parts rebuilds nothing.
set -euo pipefail
. "$(dirname "$0")/parts.sh"
case_dir=$1; part=$2; bin=$3; shift 3
cd "$case_dir"
# Flags from the environment would replace the linker script flags of
# .cargo/config.toml (cargo takes RUSTFLAGS over target rustflags).
unset RUSTFLAGS CARGO_ENCODED_RUSTFLAGS
if [ "$bin" = host ]; then
  export CARGO_TARGET_DIR=$FIRMWARE_TARGET/host
  cargo build --quiet --release --bin host >&2
  echo "$CARGO_TARGET_DIR/release/host"
  exit 0
fi
cpu=$(part_cpu "$part")
features="part-$part"
for f in "$@"; do features="$features,$f"; done
suffix=""
[ $# -gt 0 ] && suffix="-$(echo "$@" | tr ' ' '-')"
export CARGO_TARGET_DIR=$FIRMWARE_TARGET/$part$suffix
cargo build --quiet --release --bin "$bin" --features "$features" \
  --config "$FIRMWARE_DIR/.cargo/config.toml" \
  --config "target.thumbv7em-none-eabihf.rustflags=[\"-C\",\"target-cpu=$cpu\"]" >&2
echo "$CARGO_TARGET_DIR/thumbv7em-none-eabihf/release/$bin"

#!/usr/bin/env bash
# usage: make-case.sh CRATE_DIR KIND [CASE_DIR]
# Writes the case package that links the generated crate in CRATE_DIR into
# the firmware harness (default CASE_DIR: target/firmware/cases/NAME) and
# prints CASE_DIR. KIND is the crate's solver API: `conic` (a crate from
# `trajgen socp generate`), `scvx` (a model crate with an SCvx solver) or
# `mpc` (a crate from `trajgen mpc generate`); it
# picks the bins' sources in ../case/KIND/. The committed Cargo.lock of the firmware workspace seeds
# the case's lock file, so every case uses the same dependency versions.
set -euo pipefail
. "$(dirname "$0")/parts.sh"
crate_dir=$(cd "$1" && pwd)
kind=$2
[ -d "$FIRMWARE_DIR/case/$kind" ] || { echo "unknown kind '$kind' (expected conic, scvx or mpc)" >&2; exit 2; }
name=$(sed -n 's/^name *= *"\(.*\)"/\1/p' "$crate_dir/Cargo.toml" | head -n1)
[ -n "$name" ] || { echo "no package name in $crate_dir/Cargo.toml" >&2; exit 2; }
case_dir=${3:-$FIRMWARE_TARGET/cases/$name}
mkdir -p "$case_dir"
sed -e "s|@CRATE@|$name|g" -e "s|@CRATE_PATH@|$crate_dir|g" -e "s|@FIRMWARE@|$FIRMWARE_DIR|g" \
  -e "s|@KIND@|$kind|g" \
  "$FIRMWARE_DIR/case/Cargo.toml.in" > "$case_dir/Cargo.toml.new"
if ! cmp -s "$case_dir/Cargo.toml.new" "$case_dir/Cargo.toml"; then
  mv "$case_dir/Cargo.toml.new" "$case_dir/Cargo.toml"
else
  rm "$case_dir/Cargo.toml.new"
fi
[ -f "$case_dir/Cargo.lock" ] || cp "$FIRMWARE_DIR/Cargo.lock" "$case_dir/Cargo.lock"
echo "$case_dir"

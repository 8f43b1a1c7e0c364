# Sourced by the other scripts: the two parts the firmware runs on.
#   part_board PART    QEMU machine
#   part_cpu PART      QEMU cpu and rustc target-cpu
# Memory sizes are in ../memory/PART.x; m7-board is the whole QEMU board,
# for measuring a crate that outgrows the m7 part.
FIRMWARE_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
REPO_DIR=$(cd "$FIRMWARE_DIR/../.." && pwd)
FIRMWARE_TARGET=${FIRMWARE_TARGET:-$REPO_DIR/target/firmware}

part_board() {
  case "$1" in
    m7 | m7-board) echo mps2-an500 ;;
    m4) echo mps2-an386 ;;
    *) echo "unknown part '$1' (expected m7, m4 or m7-board)" >&2; return 2 ;;
  esac
}

part_cpu() {
  case "$1" in
    m7 | m7-board) echo cortex-m7 ;;
    m4) echo cortex-m4 ;;
    *) echo "unknown part '$1' (expected m7, m4 or m7-board)" >&2; return 2 ;;
  esac
}

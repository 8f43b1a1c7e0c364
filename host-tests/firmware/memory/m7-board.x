/* The whole QEMU mps2-an500 board (4 MiB at each origin), no real part: used
   only to measure a crate that outgrows the Cortex-M7 part of m7.x, so its
   result and counts are still known. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4096K
  RAM   : ORIGIN = 0x20000000, LENGTH = 4096K
}

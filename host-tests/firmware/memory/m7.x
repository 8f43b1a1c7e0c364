/* STM32H7-class Cortex-M7: 2 MiB flash, 1 MiB RAM. QEMU's mps2-an500 has
   4 MiB at each origin; declaring the real part makes the link fail when a
   solver outgrows it. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 2048K
  RAM   : ORIGIN = 0x20000000, LENGTH = 1024K
}

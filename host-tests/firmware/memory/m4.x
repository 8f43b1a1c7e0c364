/* STM32F4-class Cortex-M4F: 1 MiB flash, 192 KiB RAM. QEMU's mps2-an386 has
   4 MiB at each origin; declaring the real part makes the link fail when a
   solver outgrows it. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 1024K
  RAM   : ORIGIN = 0x20000000, LENGTH = 192K
}

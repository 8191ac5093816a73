/* QEMU's mps2-an385 (hw/arm/mps2.c, after ARM AN385): 4 MiB of ZBT SSRAM1 at 0 holds the vector
   table and the code (QEMU loads the ELF there and boots from address 0); 4 MiB of ZBT SSRAM2/3 at
   0x20000000 is the data RAM. Both are RAM to QEMU; the firmware treats the first as flash. The
   biggest bundled weights (MLP L fp32, 1.4 MB) fit in FLASH. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   : ORIGIN = 0x20000000, LENGTH = 4M
}

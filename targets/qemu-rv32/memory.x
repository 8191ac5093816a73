/* QEMU's riscv32 `virt` machine (hw/riscv/virt.c): DRAM at 0x80000000, 128 MiB by default. With
   `-bios none` the reset code jumps to the start of DRAM, so the image (riscv-rt's .init with
   _start first) begins there. The first 4 MiB are treated as flash (code, weights: the biggest
   bundled weights, MLP L fp32, are 1.4 MB), the next 4 MiB as RAM (data, bss, stack). */
MEMORY
{
  FLASH : ORIGIN = 0x80000000, LENGTH = 4M
  RAM   : ORIGIN = 0x80400000, LENGTH = 4M
}

REGION_ALIAS("REGION_TEXT", FLASH);
REGION_ALIAS("REGION_RODATA", FLASH);
REGION_ALIAS("REGION_DATA", RAM);
REGION_ALIAS("REGION_BSS", RAM);
REGION_ALIAS("REGION_HEAP", RAM);
REGION_ALIAS("REGION_STACK", RAM);

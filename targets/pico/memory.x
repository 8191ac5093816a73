/* Memory map of the Raspberry Pi Pico (RP2040, Winbond W25Q16JV: 2 MiB QSPI flash).
 *
 * cortex-m-rt's link.x includes this file. The flash is executed in place (XIP) at 0x1000_0000;
 * its first 256 bytes are the second-stage bootloader (boot2) the boot ROM copies to SRAM and
 * runs to set up the QSPI interface. RAM is SRAM0-3 (256 KiB, striped across four banks)
 * followed by SRAM4 and SRAM5 (4 KiB each), one contiguous 264 KiB range; the stack grows down
 * from its end, below it are .data, .bss and .uninit. */
MEMORY {
    BOOT2 : ORIGIN = 0x10000000, LENGTH = 0x100
    FLASH : ORIGIN = 0x10000100, LENGTH = 2048K - 0x100
    RAM   : ORIGIN = 0x20000000, LENGTH = 264K
}

/* The boot ROM checks the CRC of these 256 bytes: rp2040-boot2's image for the Pico's flash. */
EXTERN(BOOT2_FIRMWARE)

SECTIONS {
    /* boot2 must be the first 256 bytes of flash, where the boot ROM looks for it. */
    .boot2 ORIGIN(BOOT2) :
    {
        KEEP(*(.boot2));
    } > BOOT2
} INSERT BEFORE .text;

/* RAM left for the stack, at least: the link fails if .data + .bss + .uninit leave less.
 * The stack bound of this firmware (tests/pico.rs measures it on every bundled model) is a few
 * KiB; the reserve leaves ample margin for it plus exception frames. */
STACK_RESERVE = 32K;
ASSERT(_stack_start - _stack_end >= STACK_RESERVE, "
tinylidar-pico: .data + .bss leave less than STACK_RESERVE (memory.x) of RAM for the stack");

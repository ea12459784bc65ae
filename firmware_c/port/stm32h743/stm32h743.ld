/*
 * stm32h743.ld - the STM32H743's memory map (RM0433 table 7, datasheet DS12110 3.3) and the
 * flight image's layout, with DESIGN.md section 6's budgets enforced at link time.
 *
 * Everything the firmware writes lives in DTCM (zero wait states, no cache maintenance):
 * the stack at its bottom (an overflow faults below 0x20000000), then .data and .bss.
 * No heap: there is no heap section and no _sbrk, so any malloc fails to link.
 * FW_STACK_SIZE comes from the build (--defsym, firmware_c/target/CMakeLists.txt).
 */
ENTRY(Reset_Handler)

MEMORY
{
    FLASH   (rx)  : ORIGIN = 0x08000000, LENGTH = 2048K /* bank 1 + bank 2 */
    ITCM    (rwx) : ORIGIN = 0x00000000, LENGTH = 64K
    DTCM    (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
    AXISRAM (rwx) : ORIGIN = 0x24000000, LENGTH = 512K /* D1 */
    SRAM1   (rwx) : ORIGIN = 0x30000000, LENGTH = 128K /* D2 */
    SRAM2   (rwx) : ORIGIN = 0x30020000, LENGTH = 128K
    SRAM3   (rwx) : ORIGIN = 0x30040000, LENGTH = 32K
    SRAM4   (rwx) : ORIGIN = 0x38000000, LENGTH = 64K  /* D3 */
    BKPSRAM (rwx) : ORIGIN = 0x38800000, LENGTH = 4K
}

/* DESIGN.md section 6 */
FW_FLASH_BUDGET = 64K;
FW_RAM_BUDGET = 32K;

SECTIONS
{
    .isr_vector : {
        KEEP(*(.isr_vector))
    } > FLASH
    .text : {
        . = ALIGN(4);
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > FLASH
    .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
    .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

    .stack (NOLOAD) : {
        . = ALIGN(8);
        fw_stack_bottom = .;
        . += FW_STACK_SIZE;
        . = ALIGN(8);
        fw_stack_top = .;
    } > DTCM
    .data : {
        . = ALIGN(8);
        fw_data_start = .;
        *(.data .data.*)
        . = ALIGN(8);
        fw_data_end = .;
    } > DTCM AT > FLASH
    fw_data_load = LOADADDR(.data);
    .bss (NOLOAD) : {
        . = ALIGN(8);
        fw_bss_start = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(8);
        fw_bss_end = .;
    } > DTCM

    fw_flash_used = LOADADDR(.data) + SIZEOF(.data) - ORIGIN(FLASH);
    fw_ram_used = fw_bss_end - ORIGIN(DTCM);

}

ASSERT(fw_flash_used <= FW_FLASH_BUDGET, "flash image above the 64 KiB budget (DESIGN.md section 6)")
ASSERT(fw_ram_used <= FW_RAM_BUDGET, "RAM (stack + .data + .bss) above the 32 KiB budget (DESIGN.md section 6)")

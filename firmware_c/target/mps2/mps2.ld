/*
 * mps2.ld - QEMU mps2-an500 (Cortex-M7) and mps2-an386 (Cortex-M4F) test images.
 * The two FPGA images have the same map (QEMU hw/arm/mps2.c): ZBT SSRAM1 at 0 (4 MiB,
 * code, the vector table at 0 is where the core fetches SP and PC on reset) and
 * ZBT SSRAM2&3 at 0x20000000 (4 MiB, data). Test images only: the flight image has the
 * STM32H743's map (port/stm32h743/stm32h743.ld).
 */
ENTRY(Reset_Handler)

MEMORY
{
    CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

STACK_SIZE = 64K;

SECTIONS
{
    .isr_vector : { KEEP(*(.isr_vector)) } > CODE
    .text : {
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(8);
    } > CODE
    .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > CODE
    .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > CODE
    .data : {
        . = ALIGN(8);
        tgt_data_start = .;
        *(.data .data.*)
        . = ALIGN(8);
        tgt_data_end = .;
    } > RAM AT > CODE
    tgt_data_load = LOADADDR(.data);
    .bss (NOLOAD) : {
        . = ALIGN(8);
        tgt_bss_start = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(8);
        tgt_bss_end = .;
    } > RAM
    .stack (NOLOAD) : {
        . = ALIGN(8);
        tgt_stack_bottom = .;
        . += STACK_SIZE;
        tgt_stack_top = .;
    } > RAM
    end = tgt_stack_top; /* newlib's default heap start symbol; _sbrk uses its own arena */
}

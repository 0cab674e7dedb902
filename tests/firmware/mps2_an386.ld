/* Firmware - linker script of the instruction-count probe on QEMU's mps2-an386 (Cortex-M4F): code in
   the 4 MiB SSRAM at 0, data and stack in the 4 MiB SSRAM at 0x20000000. The probe's own code (the
   driver) is placed first between probe_start and probe_end, so that the instruction counter can tell
   "returned to the driver" from "still inside the measured function or its callees". */
MEMORY {
  CODE (rx) : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
ENTRY(reset_handler)
SECTIONS {
  .vectors : { KEEP(*(.vectors)) } > CODE
  .text : {
    probe_start = .;
    *m4_probe*.o(.text .text.*)
    probe_end = .;
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > CODE
  .ARM.exidx : { *(.ARM.exidx*) } > CODE
  .data : { _data_start = .; *(.data .data.*) . = ALIGN(4); _data_end = .; } > RAM AT > CODE
  _data_load = LOADADDR(.data);
  .bss (NOLOAD) : { _bss_start = .; *(.bss .bss.*) *(COMMON) . = ALIGN(4); _bss_end = .; } > RAM
  _stack_top = ORIGIN(RAM) + LENGTH(RAM);
}

/*
 * semihost.h - ARM semihosting for the QEMU test images (mps2-an500, mps2-an386): console
 * output to the host's stdout/stderr and an exit code that QEMU passes on as its own.
 * Test images only: the flight image has no debugger attached and must never trap on BKPT.
 */
#ifndef RAC_TARGET_SEMIHOST_H
#define RAC_TARGET_SEMIHOST_H

#include <stddef.h>

/* Write len bytes to the host's stdout (fd 1) or stderr (fd 2). */
void semihost_write(int fd, const char *buf, size_t len);
/* Write a NUL-terminated string to stdout. */
void semihost_puts(const char *s);
/* The command line QEMU passes (-semihosting-config ...,arg=A,arg=B: "A B") into buf,
   NUL-terminated; "" when there is none. */
void semihost_cmdline(char *buf, size_t len);
/* Stop the emulator with this exit code (SYS_EXIT_EXTENDED: plain SYS_EXIT on A32/T32 can
   only say "success" or "failure", QEMU then exits 0 or 1). Never returns. */
_Noreturn void semihost_exit(int code);

#endif

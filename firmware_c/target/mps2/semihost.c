/*
 * semihost.c - see semihost.h; also the newlib system calls the test images need (stdio
 * for the unit tests' printf, and exit()), so the images link with --specs=nano.specs
 * alone: no librdimon, whose _exit reports every exit code as 0 (newlib 3.3).
 */
#include "semihost.h"

#include <errno.h>
#include <stdint.h>
#include <string.h>
#include <sys/stat.h>

#define SYS_OPEN 0x01u
#define SYS_WRITE 0x05u
#define SYS_GET_CMDLINE 0x15u
#define SYS_EXIT_EXTENDED 0x20u
#define ADP_STOPPED_APPLICATION_EXIT 0x20026u
#define OPEN_MODE_W 4u /* ":tt" opened "w" is the host's stdout */
#define OPEN_MODE_A 8u /* ":tt" opened "a" is the host's stderr */

static uintptr_t semihost_call(uint32_t op, const void *arg)
{
    register uintptr_t r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

static int g_handle[3] = {-1, -1, -1};

static int console_handle(int fd)
{
    const int i = (fd == 2) ? 2 : 1;
    if (g_handle[i] < 0) {
        static const char tt[] = ":tt";
        const uintptr_t args[3] = {(uintptr_t)tt, (i == 2) ? OPEN_MODE_A : OPEN_MODE_W,
                                   sizeof tt - 1u};
        g_handle[i] = (int)semihost_call(SYS_OPEN, args);
    }
    return g_handle[i];
}

void semihost_write(int fd, const char *buf, size_t len)
{
    const uintptr_t args[3] = {(uintptr_t)console_handle(fd), (uintptr_t)buf, len};
    (void)semihost_call(SYS_WRITE, args);
}

void semihost_puts(const char *s)
{
    semihost_write(1, s, strlen(s));
}

void semihost_cmdline(char *buf, size_t len)
{
    if (len == 0u) {
        return;
    }
    uintptr_t args[2] = {(uintptr_t)buf, len - 1u};
    buf[0] = '\0';
    if (semihost_call(SYS_GET_CMDLINE, args) == 0u && args[1] < len) {
        buf[args[1]] = '\0'; /* the host wrote args[1] bytes */
    } else {
        buf[0] = '\0';
    }
}

_Noreturn void semihost_exit(int code)
{
    const uintptr_t args[2] = {ADP_STOPPED_APPLICATION_EXIT, (uintptr_t)(uint32_t)code};
    (void)semihost_call(SYS_EXIT_EXTENDED, args);
    for (;;) {
    }
}

/* --- newlib system calls (prototypes: newlib declares them only in part) --------------- */
int _write(int fd, const char *buf, int len);
int _read(int fd, char *buf, int len);
int _close(int fd);
int _lseek(int fd, int off, int whence);
int _fstat(int fd, struct stat *st);
int _isatty(int fd);
int _getpid(void);
int _kill(int pid, int sig);
void *_sbrk(ptrdiff_t incr);
_Noreturn void _exit(int code);

int _write(int fd, const char *buf, int len)
{
    if (len > 0) {
        semihost_write(fd, buf, (size_t)len);
    }
    return len;
}

int _read(int fd, char *buf, int len)
{
    (void)fd;
    (void)buf;
    (void)len;
    return 0; /* no console input: end of file */
}

int _close(int fd)
{
    (void)fd;
    return 0;
}

int _lseek(int fd, int off, int whence)
{
    (void)fd;
    (void)off;
    (void)whence;
    return 0;
}

int _fstat(int fd, struct stat *st)
{
    (void)fd;
    memset(st, 0, sizeof *st);
    st->st_mode = S_IFCHR; /* a terminal: stdout is line buffered */
    return 0;
}

int _isatty(int fd)
{
    (void)fd;
    return 1;
}

int _getpid(void)
{
    return 1;
}

int _kill(int pid, int sig)
{
    (void)pid;
    (void)sig;
    errno = EINVAL;
    return -1;
}

/* newlib's stdio allocates its buffers once; the test images give it a fixed arena (the
   flight image has no _sbrk at all: a call to malloc there fails to link). */
void *_sbrk(ptrdiff_t incr)
{
    static uint8_t arena[16384] __attribute__((aligned(8)));
    static size_t used;
    if (incr < 0 || (size_t)incr > sizeof arena - used) {
        errno = ENOMEM;
        return (void *)-1;
    }
    void *p = &arena[used];
    used += (size_t)incr;
    return p;
}

_Noreturn void _exit(int code)
{
    semihost_exit(code);
}

/* newlib system calls for bare metal: stdout/stderr to the UART, a heap
 * between the end of .bss and the stacks, and _exit through sim control. */
#include <errno.h>
#include <stdint.h>
#include <sys/stat.h>

#include "memory_map.h"
#include "simctrl/regs.h"
#include "uart.h"

extern char __heap_start[], __heap_end[];

static int uart_ready;

int _write(int fd, const char* buf, int len) {
  if (fd != 1 && fd != 2) {
    errno = EBADF;
    return -1;
  }
  if (!uart_ready) {
    uart_init();
    uart_ready = 1;
  }
  for (int i = 0; i < len; ++i) {
    if (buf[i] == '\n') uart_putc('\r');
    uart_putc(buf[i]);
  }
  return len;
}

void* _sbrk(intptr_t increment) {
  static char* top = __heap_start;
  if (top + increment > __heap_end) {
    errno = ENOMEM;
    return (void*)-1;
  }
  char* old = top;
  top += increment;
  return old;
}

void _exit(int code) {
  *(volatile uint32_t*)(SLAMVP_SIMCTRL_BASE + SIMCTRL_EXIT) = (uint32_t)code;
  for (;;) {
  }
}

int _close(int fd) {
  (void)fd;
  return -1;
}
int _fstat(int fd, struct stat* st) {
  (void)fd;
  st->st_mode = S_IFCHR;
  return 0;
}
int _isatty(int fd) {
  (void)fd;
  return 1;
}
int _lseek(int fd, int offset, int whence) {
  (void)fd;
  (void)offset;
  (void)whence;
  return 0;
}
int _read(int fd, char* buf, int len) {
  (void)fd;
  (void)buf;
  (void)len;
  return 0;
}
int _kill(int pid, int sig) {
  (void)pid;
  (void)sig;
  errno = EINVAL;
  return -1;
}
int _getpid(void) {
  return 1;
}
void _init(void) {}
void _fini(void) {}

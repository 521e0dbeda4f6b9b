/*
 * gap8_io.c - picolibc (tinystdio) glue for the GAP8 fabric controller.
 *
 *  - stdin/stdout/stderr all share one stream whose put() stores each byte
 *    (as a 32-bit word) to the virtual-platform stdout peripheral at
 *    0x1A110000 + (core_id << 3) + (cluster_id << 7), ids from mhartid.
 *    Reads return EOF.
 *  - _exit(status) writes (1u << 31) | (status & 0x7fffffff) to the APB SoC
 *    control CORESTATUS register (0x1A1040A0) and spins.  picolibc's exit()
 *    runs atexit handlers and destructors and then calls _exit().
 */
#include <stdio.h>
#include <stdint.h>
#include <unistd.h>

#include "gap8.h"

static int gap8_putc(char c, FILE *file)
{
    (void)file;
    *gap8_stdout_reg() = (uint32_t)(unsigned char)c;
    return (unsigned char)c;
}

static int gap8_getc(FILE *file)
{
    (void)file;
    return _FDEV_EOF;
}

static FILE gap8_stdio = FDEV_SETUP_STREAM(gap8_putc, gap8_getc, NULL, _FDEV_SETUP_RW);

FILE *const stdin = &gap8_stdio;
FILE *const stdout = &gap8_stdio;
FILE *const stderr = &gap8_stdio;

void gap8_exit(int status)
{
    *(volatile uint32_t *)GAP8_APB_SOC_CORESTATUS =
        GAP8_CORESTATUS_EOC | ((uint32_t)status & 0x7fffffffu);
    /* The simulator stops at the store above; on anything else, spin. */
    for (;;)
        __asm__ volatile("");
}

void _exit(int status)
{
    gap8_exit(status);
}

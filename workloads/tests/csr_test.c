/*
 * csr_test.c - machine-mode CSRs used by the runtime:
 *   mhartid must be 0x400 on the FC (cluster 32, core 0);
 *   mcycle and minstret must increase over a loop, with cycles >= instructions;
 *   mscratch must keep what is written (csrrw/csrrs/csrrc and the immediate
 *   forms csrrsi/csrrci).
 * Prints PASS lines; on the first failure prints a FAIL line and returns its
 * number (1..8).  Expected stdout: csr_test.expected.  Expected exit: 0.
 */
#include <stdio.h>
#include <stdint.h>

#include "gap8.h"

#define FAIL(code, ...)                   \
    do {                                  \
        printf("FAIL " __VA_ARGS__);      \
        return (code);                    \
    } while (0)

static inline uint32_t read_mscratch(void)
{
    uint32_t v;
    __asm__ volatile("csrr %0, mscratch" : "=r"(v));
    return v;
}

int main(void)
{
    uint32_t id = gap8_hartid();
    if (id != 0x400)
        FAIL(1, "mhartid 0x%08x (expected 0x400)\n", (unsigned)id);
    printf("PASS mhartid 0x%03x (cluster %u core %u)\n", (unsigned)id,
           (unsigned)gap8_cluster_id(), (unsigned)gap8_core_id());

    uint32_t c0 = gap8_mcycle();
    uint32_t i0 = gap8_minstret();
    for (volatile int i = 0; i < 100; i++)
        ;
    uint32_t i1 = gap8_minstret();
    uint32_t c1 = gap8_mcycle();
    uint32_t dc = c1 - c0, di = i1 - i0;

    if (dc < 100 || dc > 0x7fffffffu)
        FAIL(2, "mcycle did not increase by >= 100 (delta %u)\n", (unsigned)dc);
    printf("PASS mcycle increases\n");
    if (di < 100 || di > 0x7fffffffu)
        FAIL(3, "minstret did not increase by >= 100 (delta %u)\n", (unsigned)di);
    printf("PASS minstret increases\n");
    if (dc < di)
        FAIL(4, "mcycle delta %u < minstret delta %u\n", (unsigned)dc, (unsigned)di);
    printf("PASS mcycle delta >= minstret delta\n");

    uint32_t v;
    __asm__ volatile("csrw mscratch, %0" : : "r"(0xa5a5f00du));
    v = read_mscratch();
    if (v != 0xa5a5f00du)
        FAIL(5, "mscratch read 0x%08x after writing 0xa5a5f00d\n", (unsigned)v);
    printf("PASS mscratch write/read\n");

    uint32_t old;
    __asm__ volatile("csrrw %0, mscratch, %1" : "=r"(old) : "r"(0x12345678u));
    v = read_mscratch();
    if (old != 0xa5a5f00du || v != 0x12345678u)
        FAIL(6, "csrrw mscratch old 0x%08x new 0x%08x\n", (unsigned)old, (unsigned)v);
    printf("PASS mscratch csrrw\n");

    __asm__ volatile("csrrs %0, mscratch, %1" : "=r"(old) : "r"(0x0000000fu));
    __asm__ volatile("csrrc zero, mscratch, %0" : : "r"(0x00000070u));
    v = read_mscratch();
    if (old != 0x12345678u || v != 0x1234560fu)
        FAIL(7, "csrrs/csrrc mscratch old 0x%08x new 0x%08x\n", (unsigned)old, (unsigned)v);
    printf("PASS mscratch csrrs/csrrc\n");

    __asm__ volatile("csrrci %0, mscratch, 0x1f" : "=r"(old));
    __asm__ volatile("csrrsi zero, mscratch, 0x11");
    v = read_mscratch();
    if (old != 0x1234560fu || v != 0x12345611u)
        FAIL(8, "csrrci/csrrsi mscratch old 0x%08x new 0x%08x\n", (unsigned)old, (unsigned)v);
    printf("PASS mscratch csrrsi/csrrci\n");

    printf("csr_test: all passed\n");
    return 0;
}

/*
 * store_to_code.c - self-modifying code in L2.
 * patchme() is `li a0, 1; nop; ret` in .text.  main calls it once (returns 1),
 * overwrites the nop with `addi a0, zero, 5` (0x00500513) through a normal
 * 32-bit store, executes fence.i and calls it again, which must now return 5.
 * Exit status is the second return value.
 * Expected stdout: store_to_code.expected.  Expected exit status: 5.
 */
#include <stdio.h>
#include <stdint.h>

int patchme(void);
extern uint32_t patchme_slot[];

__asm__(
    "    .section .text.patchme, \"ax\", @progbits\n"
    "    .balign 4\n"
    "    .globl patchme\n"
    "    .type patchme, @function\n"
    "    .option push\n"
    "    .option norvc\n"
    "patchme:\n"
    "    addi    a0, zero, 1\n"
    "    .globl patchme_slot\n"
    "patchme_slot:\n"
    "    addi    zero, zero, 0\n" /* nop, 0x00000013 */
    "    jalr    zero, 0(ra)\n"
    "    .option pop\n"
    "    .size patchme, . - patchme\n"
    "    .text\n");

#define NOP_WORD        0x00000013u
#define ADDI_A0_ZERO_5  0x00500513u /* addi a0, zero, 5 */

int main(void)
{
    volatile uint32_t *slot = patchme_slot;

    int before = patchme();
    if (before != 1) {
        printf("FAIL unpatched patchme() returned %d\n", before);
        return 100;
    }
    if (*slot != NOP_WORD) {
        printf("FAIL patch slot holds 0x%08x, not a nop\n", (unsigned)*slot);
        return 101;
    }

    *slot = ADDI_A0_ZERO_5;
    __asm__ volatile("fence.i" ::: "memory");

    int after = patchme();
    printf("store_to_code: before %d after %d\n", before, after);
    return after;
}

/*
 * printf_test.c - picolibc tinystdio integer formatting through the GAP8
 * stdout peripheral (no floating point).  Expected stdout: printf_test.expected.
 * Expected exit status: 0.
 */
#include <stdio.h>
#include <stdint.h>
#include <limits.h>
#include <string.h>

int main(void)
{
    char buf[64];
    volatile int neg = -42;
    volatile long long big = 1234567890123LL;

    printf("int: %d %d %d %i\n", 0, 42, neg, -1);
    printf("limits: %d %d %u\n", INT_MIN, INT_MAX, UINT_MAX);
    printf("hex: %x %X %#x %08x %#010x\n", 0xdeadbeefu, 0xcafeu, 255u, 0x1234u, 0xabcu);
    printf("octal: %o %#o\n", 8u, 8u);
    printf("width: [%5d] [%-5d] [%05d] [%+d] [% d]\n", 42, 42, -42, 7, 7);
    printf("str: %s [%10s] [%-10s] [%.3s]\n", "hello", "right", "left", "truncate");
    printf("char: %c%c%c%c [%3c]\n", 'G', 'A', 'P', '8', 'x');
    printf("lld: %lld %lld %lld\n", big, -big, LLONG_MIN);
    printf("llu/llx: %llu %llx %#llX\n", ULLONG_MAX, 0x0123456789abcdefULL, 0xfedcba9876543210ULL);
    printf("ld/lu/lx: %ld %lu %lx\n", -100000L, 4000000000UL, 0xfeedfaceUL);
    printf("short/char: %hd %hu %hhd %hhu\n", (short)-2, (unsigned short)65535, (signed char)-3, (unsigned char)250);
    printf("percent: 100%%\n");

    int n = snprintf(buf, sizeof buf, "%d-%s-%x", -5, "ab", 0xffu);
    printf("snprintf: \"%s\" len %d strlen %u\n", buf, n, (unsigned)strlen(buf));

    puts("puts: ok");
    putchar('!');
    putchar('\n');
    fputs("stderr: same device\n", stderr);
    fprintf(stdout, "done\n");
    return 0;
}

/* startup.c - bare-metal start-up for the qemu test images (mps2-an386 Cortex-M4F, microbit
 * Cortex-M0): vector table, .data/.bss set-up, FPU enable, semihosting output and exit,
 * SysTick as the instruction counter (qemu -icount: virtual time advances per instruction). */
#include <stddef.h>
#include <stdint.h>
#include "rt_image.h"

extern uint32_t __data_load, __data_start, __data_end, __bss_start, __bss_end, __stack_top;
void rt_reset(void);
void rt_fault(void);

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define CPACR (*(volatile uint32_t *)0xE000ED88u)

__attribute__((section(".vectors"), used)) static void (*const rt_vectors[16])(void) = {
    (void (*)(void))(uintptr_t)&__stack_top, rt_reset, rt_fault, rt_fault,
    rt_fault, rt_fault, rt_fault, 0, 0, 0, 0, rt_fault, rt_fault, 0, rt_fault, rt_fault};

static int rt_semihost(int op, const void *arg)
{
    register int r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

static void rt_exit(int status)
{
    uint32_t blk[2];
    blk[0] = 0x20026u; /* ADP_Stopped_ApplicationExit */
    blk[1] = (uint32_t)status;
    rt_semihost(0x20, blk); /* SYS_EXIT_EXTENDED */
    for (;;)
        ;
}

void rt_plat_puts(const char *s)
{
    rt_semihost(0x04, s); /* SYS_WRITE0 */
}

uint32_t rt_plat_count(void)
{
    return SYST_CVR;
}

__attribute__((noinline)) void rt_plat_nop(void)
{
    __asm__ volatile("" ::: "memory");
}

/* Counts per 1000 instructions: a loop of 2 instructions x 4000 iterations (subs + bne). */
uint32_t rt_plat_counts_per_kinsn(void)
{
    uint32_t t0, t1, n = 4000u;
    t0 = SYST_CVR;
    __asm__ volatile(".syntax unified\n1: subs %0, %0, #1\n bne 1b" : "+l"(n) : : "cc");
    t1 = SYST_CVR;
    return ((t0 - t1) & 0xFFFFFFu) / 8u; /* SysTick counts down, 24 bits: may wrap */
}

void *memcpy(void *d, const void *s, size_t n);
void *memset(void *d, int c, size_t n);
void *memcpy(void *d, const void *s, size_t n)
{
    unsigned char *a = d;
    const unsigned char *b = s;
    while (n--)
        *a++ = *b++;
    return d;
}
void *memset(void *d, int c, size_t n)
{
    unsigned char *a = d;
    while (n--)
        *a++ = (unsigned char)c;
    return d;
}

void rt_fault(void)
{
    rt_plat_puts("FAULT\n");
    rt_exit(99);
}

void rt_reset(void)
{
    uint32_t *s = &__data_load, *d = &__data_start;
    while (d < &__data_end)
        *d++ = *s++;
    for (d = &__bss_start; d < &__bss_end;)
        *d++ = 0;
#if defined(__ARM_FP)
    CPACR |= 0xFu << 20; /* CP10, CP11 full access */
    __asm__ volatile("dsb\n isb" ::: "memory");
#endif
    SYST_RVR = 0xFFFFFFu;
    SYST_CVR = 0;
    SYST_CSR = 5u; /* enable, processor clock, no interrupt */
    rt_exit(rt_image_main());
}

/* host_main.c - runs the test image body (rt_image.c) on the host for comparison with qemu. */
#include <stdio.h>
#include "rt_image.h"

void rt_plat_puts(const char *s)
{
    fputs(s, stdout);
}
uint32_t rt_plat_count(void)
{
    return 0;
}
uint32_t rt_plat_counts_per_kinsn(void)
{
    return 0;
}
void rt_plat_nop(void)
{
}
int main(void)
{
    return rt_image_main();
}

/* rt_image.h - platform hooks of the test image (rt_image.c): semihosting/SysTick on the MCU
 * (startup.c), stdio on the host (host_main.c). */
#ifndef RT_IMAGE_H
#define RT_IMAGE_H
#include <stdint.h>
void rt_plat_puts(const char *s);
uint32_t rt_plat_count(void);            /* a down-counter (SysTick), 0 on the host */
uint32_t rt_plat_counts_per_kinsn(void); /* counter counts per 1000 instructions, measured */
void rt_plat_nop(void);
int rt_image_main(void);
#endif

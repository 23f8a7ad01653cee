/* fuzz_rt.c - libFuzzer over the runtime: swing_ctrl_init and swing_ctrl_step of the double,
 * float and q16 builds in one binary (issue 10). The first byte picks the number type; the rest
 * is that build's input (fuzz/fuzz_rt_body.c, linked three times under private names).
 * Build and run: make fuzz (beside the parser's target), FUZZ_SECONDS each. */
#include <stddef.h>
#include <stdint.h>

int fuzz_rt_double(const uint8_t *data, size_t size);
int fuzz_rt_float(const uint8_t *data, size_t size);
int fuzz_rt_q16(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    switch (data[0] % 3u) {
    case 0: return fuzz_rt_double(data + 1, size - 1);
    case 1: return fuzz_rt_float(data + 1, size - 1);
    default: return fuzz_rt_q16(data + 1, size - 1);
    }
}

/* test_crc8.c - CRC-8/SAE-J1850 check value and the frame CRC layout of the DBC. */
#include <stdint.h>
#include <string.h>

#include "crc8.h"
#include "test_util.h"

/* Independent reference: MSB-first long division of the message, written differently. */
static uint8_t ref_crc(const uint8_t *d, size_t n)
{
    unsigned reg = 0xFFu;
    for (size_t i = 0; i < n; ++i) {
        for (int b = 7; b >= 0; --b) {
            const unsigned in = ((unsigned)d[i] >> (unsigned)b) & 1u;
            const unsigned top = (reg >> 7) & 1u;
            reg = (reg << 1) & 0xFFu;
            if ((top ^ in) != 0u) {
                reg ^= 0x1Du;
            }
        }
    }
    return (uint8_t)(reg ^ 0xFFu);
}

int main(void)
{
    const uint8_t check[] = "123456789";
    CHECK(crc8_sae_j1850(check, 9) == 0x4Bu);
    CHECK(ref_crc(check, 9) == 0x4Bu);
    CHECK(crc8_sae_j1850(check, 0) == 0x00u); /* init 0xFF ^ xorout 0xFF */

    /* frame CRC = CRC over [id low, id high, data0..6] */
    const uint8_t data[8] = {0x10, 0x20, 0x30, 0x40, 0x50, 0x60, 0x70, 0xAA};
    const uint8_t msg[9] = {0x01, 0x01, 0x10, 0x20, 0x30, 0x40, 0x50, 0x60, 0x70};
    CHECK(crc8_can_frame(0x101u, data) == crc8_sae_j1850(msg, 9));
    CHECK(crc8_can_frame(0x101u, data) == ref_crc(msg, 9));
    /* byte 7 is not covered */
    uint8_t d2[8];
    memcpy(d2, data, 8);
    d2[7] = 0x55;
    CHECK(crc8_can_frame(0x101u, data) == crc8_can_frame(0x101u, d2));
    /* the id is covered: the same payload under another id has another CRC */
    CHECK(crc8_can_frame(0x101u, data) != crc8_can_frame(0x102u, data));
    /* flag bits (EFF/RTR/ERR) are not part of the 11-bit id */
    CHECK(crc8_can_frame(0x80000101u, data) == crc8_can_frame(0x101u, data));
    /* every single-bit error in the covered bytes is detected */
    unsigned missed = 0;
    for (unsigned byte = 0; byte < 7; ++byte) {
        for (unsigned bit = 0; bit < 8; ++bit) {
            memcpy(d2, data, 8);
            d2[byte] = (uint8_t)(d2[byte] ^ (1u << bit));
            if (crc8_can_frame(0x101u, d2) == crc8_can_frame(0x101u, data)) {
                missed++;
            }
        }
    }
    CHECK(missed == 0u);
    /* random vectors against the reference */
    uint32_t x = 12345u;
    for (int k = 0; k < 1000; ++k) {
        uint8_t buf[16];
        for (int i = 0; i < 16; ++i) {
            x = x * 1103515245u + 12345u;
            buf[i] = (uint8_t)(x >> 16);
        }
        const size_t n = (size_t)(x % 17u);
        CHECK(crc8_sae_j1850(buf, n) == ref_crc(buf, n));
    }
    return test_report("test_crc8");
}

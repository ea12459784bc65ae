/* crc8.c - CRC-8/SAE-J1850, bitwise: 9 bytes per frame make a table not worth its 256 B. */
#include "crc8.h"

#define CRC8_POLY 0x1Du
#define CRC8_INIT 0xFFu
#define CRC8_XOROUT 0xFFu

/* Raw register update, without init/xorout, so frame CRCs can chain id and payload. */
static uint8_t crc8_update(uint8_t crc, const uint8_t *data, size_t len)
{
    for (size_t i = 0; i < len; ++i) {
        crc = (uint8_t)(crc ^ data[i]);
        for (unsigned bit = 0; bit < 8u; ++bit) {
            if ((crc & 0x80u) != 0u) {
                crc = (uint8_t)((uint8_t)(crc << 1) ^ CRC8_POLY);
            } else {
                crc = (uint8_t)(crc << 1);
            }
        }
    }
    return crc;
}

uint8_t crc8_sae_j1850(const uint8_t *data, size_t len)
{
    return (uint8_t)(crc8_update(CRC8_INIT, data, len) ^ CRC8_XOROUT);
}

uint8_t crc8_can_frame(uint32_t can_id, const uint8_t data[8])
{
    const uint32_t sff = can_id & 0x7FFu; /* flags (EFF/RTR/ERR) are not part of the 11-bit id */
    const uint8_t id_bytes[2] = {(uint8_t)(sff & 0xFFu), (uint8_t)(sff >> 8)};
    uint8_t crc = crc8_update(CRC8_INIT, id_bytes, sizeof id_bytes);
    crc = crc8_update(crc, data, 7u);
    return (uint8_t)(crc ^ CRC8_XOROUT);
}

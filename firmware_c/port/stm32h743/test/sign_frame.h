/*
 * sign_frame.h - test side: sign a packed MAVLink 2 frame as a ground station would
 * (https://mavlink.io/en/guide/message_signing.html). The flight image's configuration
 * (fw_mav.h: MAVLINK_NO_SIGN_PACKET) leaves the generated packers unable to sign in any
 * file that includes it, so the tests of the image (test_fw_app.c on the host,
 * target/app_replay.c on the M7) sign by hand with the generated SHA-256: set the signed
 * flag, recompute the CRC, append link id, 48-bit timestamp and the first 6 bytes of
 * SHA-256(key | header | payload | CRC | link id | timestamp).
 */
#ifndef RAC_TEST_SIGN_FRAME_H
#define RAC_TEST_SIGN_FRAME_H

#include <stdint.h>
#include <string.h>

#include "fw_mav.h"

/* buf holds an unsigned MAVLink 2 frame of len bytes (room for 13 more); crc_extra is its
   message's. Returns the signed frame's length. */
static inline uint16_t sign_frame(uint8_t *buf, uint16_t len, uint8_t crc_extra,
                                  const uint8_t key[FW_MAV_KEY_LEN], uint8_t link_id,
                                  uint64_t timestamp)
{
    const uint16_t body = (uint16_t)(len - 2u); /* header and payload */
    buf[2] |= MAVLINK_IFLAG_SIGNED;
    uint16_t crc = crc_calculate(buf + 1, (uint16_t)(body - 1u));
    crc_accumulate(crc_extra, &crc);
    buf[body] = (uint8_t)(crc & 0xFFu);
    buf[body + 1u] = (uint8_t)(crc >> 8);
    uint8_t *sig = buf + len;
    sig[0] = link_id;
    for (unsigned i = 0u; i < 6u; ++i) {
        sig[1u + i] = (uint8_t)(timestamp >> (8u * i));
    }
    mavlink_sha256_ctx ctx;
    mavlink_sha256_init(&ctx);
    mavlink_sha256_update(&ctx, key, FW_MAV_KEY_LEN);
    mavlink_sha256_update(&ctx, buf, len);
    mavlink_sha256_update(&ctx, sig, 7u);
    mavlink_sha256_final_48(&ctx, sig + 7);
    return (uint16_t)(len + MAVLINK_SIGNATURE_BLOCK_LEN);
}

#endif

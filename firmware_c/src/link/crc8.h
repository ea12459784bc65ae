/*
 * crc8.h - CRC-8/SAE-J1850 (poly 0x1D, init 0xFF, no reflection, xorout 0xFF;
 * check value for "123456789" is 0x4B), the CRC of every ase-hil CAN frame.
 */
#ifndef RAC_LINK_CRC8_H
#define RAC_LINK_CRC8_H

#include <stddef.h>
#include <stdint.h>

/* CRC over len bytes (init and xorout applied). */
uint8_t crc8_sae_j1850(const uint8_t *data, size_t len);

/*
 * Frame CRC per contracts/ase_hil.dbc: over the two bytes of the 11-bit identifier
 * (low byte first) then payload bytes 0..6; the result belongs in byte 7. Folding the
 * identifier in means a frame cannot masquerade as another ID.
 */
uint8_t crc8_can_frame(uint32_t can_id, const uint8_t data[8]);

#endif

/*
 * fw_mav.h - MAVLink 2 over a byte stream (the UART): the flight image's ground-station
 * link, with the wire behaviour of the Linux port's mav_udp (port/linux/mav_udp.c) so the
 * rig's ground-station tools talk to either: HEARTBEAT and ASE_CTRL_STATUS out,
 * COMMAND_LONG MAV_CMD_ASE_ENGAGE (param1 1 or 0) answered with COMMAND_ACK, COMMAND_INT
 * answered MAV_RESULT_COMMAND_LONG_ONLY for it. (The parameter protocol of the Linux port
 * is not here yet: see docs/firmware.md.)
 *
 * Caller-owned state: one parse buffer (the generated parser, given no output copy) and
 * one channel status, so no mavlink_message_t array per channel in the image.
 *
 * Signing (MAVLink 2, as the Linux port's mav_udp with --mav-key; the generated
 * mavlink_helpers.h checks, mavlink_sha256.h hashes): with a key, COMMAND_LONG and
 * COMMAND_INT must be signed with it; only HEARTBEAT is taken unsigned. Unsigned, wrongly
 * signed and replayed (a stream's timestamp not newer than its last, or a new stream more
 * than a minute behind ours) messages are refused before dispatch and counted. The image has
 * no clock: our timestamp starts at the build's (FW_MAV_SIGN_TIME0, fw_config.h), advances
 * with the control periods (fw_mav_tick) and with every accepted timestamp. What we send is
 * not signed (MAVLINK_NO_SIGN_PACKET: no signing cost on the periodic status).
 */
#ifndef RAC_FW_MAV_H
#define RAC_FW_MAV_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifndef MAVLINK_COMM_NUM_BUFFERS
#define MAVLINK_COMM_NUM_BUFFERS 1 /* the helpers' per-channel arrays: one channel */
#endif
/* Flash: the parser's CRC_EXTRA table only for what the image receives (the dialect's has
   ~230 entries, 2.5 KiB): HEARTBEAT, COMMAND_INT, COMMAND_LONG as {msgid, crc_extra,
   min_len, len, flags, target_system offset, target_component offset}, sorted by msgid
   (fw_mav.c checks every number against the dialect's headers). Another message then
   fails its CRC check; fw_mav_rx counts it as unhandled, not as a CRC error. */
#ifndef MAVLINK_MESSAGE_CRCS
#define MAVLINK_MESSAGE_CRCS {{0, 50, 9, 9, 0, 0, 0}, {75, 158, 35, 35, 3, 30, 31}, {76, 152, 33, 33, 3, 30, 31}}
#endif
/* Incoming signatures checked; outgoing messages not signed. Signing streams remembered
   (sysid, compid, link id): a fifth validly signed stream is refused until reboot. */
#define MAVLINK_NO_SIGN_PACKET
#ifndef MAVLINK_MAX_SIGNING_STREAMS
#define MAVLINK_MAX_SIGNING_STREAMS 4
#endif
#include "ase_hil/mavlink.h"

/* Bytes out; false when the transport refused them (counted as tx_dropped). */
typedef bool (*fw_mav_write_fn)(void *ctx, const uint8_t *buf, size_t len);
/* MAV_CMD_ASE_ENGAGE: returns a MAV_RESULT. */
typedef uint8_t (*fw_mav_engage_fn)(void *user, bool engage);

typedef struct {
    uint32_t messages;     /* good messages */
    uint32_t parse_errors; /* bad CRC or bad header */
    uint32_t unhandled;    /* messages we do not act on: good ones other than HEARTBEAT,
                              and ids outside our CRC_EXTRA table */
    uint32_t heartbeats;
    uint32_t not_for_us;   /* commands for another system or component */
    uint32_t commands;     /* COMMAND_LONG/INT answered */
    uint32_t tx_messages;
    uint32_t tx_dropped;
    uint32_t signed_ok;        /* signed messages whose signature and timestamp passed */
    uint32_t unsigned_refused; /* unsigned, not HEARTBEAT */
    uint32_t bad_signature;    /* signed, not with our key, or altered */
    uint32_t replayed;         /* old timestamp of a stream, or a new stream > 1 min old */
    uint32_t streams_full;     /* a new stream with MAVLINK_MAX_SIGNING_STREAMS in use */
} fw_mav_counters;

#define FW_MAV_KEY_LEN 32u

typedef struct {
    mavlink_message_t rx;    /* the message being parsed */
    mavlink_status_t status; /* parser state and our tx sequence */
    uint8_t sysid, compid;
    fw_mav_write_fn write;
    void *write_ctx;
    fw_mav_engage_fn on_engage; /* NULL: engage answered MAV_RESULT_UNSUPPORTED */
    void *user;
    mavlink_signing_t signing;         /* status.signing points here when there is a key */
    mavlink_signing_streams_t streams; /* so m must not move after fw_mav_init */
    fw_mav_counters n;
} fw_mav;

/* key: FW_MAV_KEY_LEN bytes, or NULL for no signing (everything taken unsigned);
   timestamp0: our signing timestamp at start (10 us units since 2015-01-01). */
void fw_mav_init(fw_mav *m, uint8_t sysid, uint8_t compid, fw_mav_write_fn write, void *write_ctx,
                 fw_mav_engage_fn on_engage, void *user, const uint8_t *key,
                 uint64_t timestamp0);
/* Advance our signing timestamp by this many 10 us units (the time that passed). */
void fw_mav_tick(fw_mav *m, uint32_t units);
/* Feed received bytes (any split: the parser keeps its state between calls). */
void fw_mav_rx(fw_mav *m, const uint8_t *buf, size_t len);
void fw_mav_send_heartbeat(fw_mav *m, uint8_t base_mode, uint32_t custom_mode, uint8_t state);
void fw_mav_send_status(fw_mav *m, const mavlink_ase_ctrl_status_t *s);

#endif

/*
 * mav_udp.h - MAVLink 2 over UDP on the loopback: the ground-station link in both lanes
 * (HEARTBEAT, COMMAND_LONG MAV_CMD_ASE_ENGAGE -> COMMAND_ACK, ASE_CTRL_STATUS, the parameter
 * protocol) and, in the mavlink lane, the HIL loop itself (ASE_HIL_SENSOR in,
 * ASE_HIL_COMMAND out).
 * One non-blocking socket bound to --mav-bind; every received byte goes through the
 * generated parser; what the messages mean is left to the caller's handlers.
 *
 * Signing (MAVLink 2 message signing, https://mavlink.io/en/guide/message_signing.html; the
 * generated mavlink_helpers.h and mavlink_sha256.h do the SHA-256 and the timestamp rules):
 * with a key (cfg.sign), every message we act on must be signed with it, except HEARTBEAT
 * and ASE_HIL_SENSOR (the loop, taken only from the plant peer's address and port; see
 * docs/security.md for why it is not signed). An unsigned one, one whose signature does not
 * match the key, and one whose timestamp is not newer than the last of its stream (sysid,
 * compid, link id) or, for a new stream, more than a minute older than ours, are refused
 * before dispatch and counted (unsigned, bad_signature, replayed). Our timestamp follows the
 * wall clock (10 us units since 2015-01-01) and the newest accepted one. What we send is not
 * signed. Without a key nothing is checked (ase_rac --mav-unsigned, bench use).
 */
#ifndef RAC_PORT_MAV_UDP_H
#define RAC_PORT_MAV_UDP_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "ase_hil/mavlink.h"
#include "link_types.h"

#define MAV_TO_GCS 0x1u
#define MAV_TO_PLANT 0x2u
#define MAV_PARAM_ID_LEN 16u /* param_id: NUL-terminated only when shorter */
#define MAV_KEY_LEN 32u      /* the signing secret key, bytes */
#define MAV_KEY_HEX_LEN ((size_t)2u * MAV_KEY_LEN) /* in a key file */
/* 2015-01-01T00:00:00Z in Unix seconds: the signing timestamp's epoch */
#define MAV_SIGN_EPOCH_UNIX_S 1420070400LL

typedef struct {
    uint32_t addr; /* IPv4, host byte order */
    uint16_t port; /* host byte order; 0 for bind = any free port */
} mav_endpoint;

typedef struct {
    mav_endpoint bind;
    mav_endpoint gcs;
    mav_endpoint plant;
    bool has_plant;
    uint8_t sysid;  /* our MAVLink system id */
    uint8_t compid; /* our component id */
    uint8_t chan;   /* mavlink parser/sequence channel (MAVLINK_COMM_n) */
    bool sign;      /* refuse what is not signed with key (see above) */
    uint8_t key[MAV_KEY_LEN];
} mav_udp_config;

/* One parameter as the protocol carries it (value: C cast to float). */
typedef struct {
    char id[MAV_PARAM_ID_LEN]; /* zero-padded, not NUL-terminated at 16 chars */
    float value;
    uint8_t type; /* MAV_PARAM_TYPE */
} mav_param;

typedef struct {
    void *user;
    /* ASE_HIL_SENSOR decoded to a sample (not yet checked). NULL: counted as unhandled. */
    void (*on_sensor)(void *user, const link_sample *raw);
    /* MAV_CMD_ASE_ENGAGE with param1 1 (engage) or 0 (disengage); returns a MAV_RESULT.
       NULL: the command is answered MAV_RESULT_UNSUPPORTED. */
    uint8_t (*on_engage)(void *user, bool engage);
    /*
     * Parameter protocol (https://mavlink.io/en/services/parameter.html), the wire rules
     * here, what the values mean in the handlers. param_count NULL: PARAM_* messages are
     * counted as unhandled. The set of parameters must not change while running (count,
     * order, names, types): param_index is the position in it.
     * PARAM_REQUEST_LIST -> every PARAM_VALUE; PARAM_REQUEST_READ (param_index -1: by
     * param_id, else by index, the id ignored) -> PARAM_VALUE, or PARAM_ERROR
     * DOES_NOT_EXIST; PARAM_SET (by param_id) -> param_set, then PARAM_VALUE with the value
     * now held (the new one, or the unchanged one when refused: the GCS sees the set failed)
     * plus PARAM_ERROR with param_set's reason when refused; an unknown param_id gets
     * PARAM_ERROR DOES_NOT_EXIST only (there is no value to report). PARAM_VALUE goes to
     * the requester and to the ground-station peer (the protocol's broadcast); PARAM_ERROR
     * to the requester. Requests for another system or component are ignored.
     */
    uint16_t (*param_count)(void *user);
    /* Entry index (index < param_count); false if there is none. */
    bool (*param_get)(void *user, uint16_t index, mav_param *out);
    /* Try to set entry index; MAV_PARAM_ERROR_NO_ERROR or why it was refused. */
    uint8_t (*param_set)(void *user, uint16_t index, float value, uint8_t type);
} mav_udp_handlers;

typedef struct {
    uint32_t datagrams;
    uint32_t messages;      /* good messages */
    uint32_t parse_errors;  /* bad CRC (also unknown ids: no CRC_EXTRA) or bad header */
    uint32_t truncated;     /* datagram ended inside a message, or was cut by the buffer */
    uint32_t socket_errors;
    uint32_t unhandled;     /* good messages we do not act on (other than HEARTBEAT) */
    uint32_t heartbeats;    /* HEARTBEATs received (GCS or plant alive) */
    uint32_t foreign_sensor; /* ASE_HIL_SENSOR not from the plant peer's address and port:
                                refused (anyone on the host could send one) */
    uint32_t not_for_us;    /* commands addressed to another system/component */
    uint32_t commands;      /* COMMAND_LONG/INT answered */
    uint32_t param_requests; /* PARAM_REQUEST_LIST/READ and PARAM_SET for us, handled */
    uint32_t param_values;  /* PARAM_VALUE sent */
    uint32_t param_errors;  /* PARAM_ERROR sent */
    uint32_t tx_messages;
    uint32_t tx_errors;
    /* signing (cfg.sign): refused before dispatch, none of them counted in messages */
    uint32_t signed_ok;      /* signed messages whose signature and timestamp passed */
    uint32_t unsigned_refused; /* unsigned (not HEARTBEAT or ASE_HIL_SENSOR) */
    uint32_t bad_signature;  /* signed, but not with our key (or altered) */
    uint32_t replayed;       /* timestamp not newer than its stream's last, or a new stream
                                more than a minute behind ours */
    uint32_t streams_full;   /* a new (validly signed) stream when MAVLINK_MAX_SIGNING_STREAMS
                                (16) are in use */
} mav_udp_counters;

/* The last message refused by the signing check (for the caller's log line). */
typedef struct {
    uint32_t msgid;
    uint8_t sysid, compid;
    uint32_t from_addr; /* IPv4, host byte order */
    uint16_t from_port;
    const char *why;    /* "unsigned", "bad_signature", "replayed", "streams_full" */
} mav_refusal;

typedef struct {
    int fd;
    mav_udp_config cfg;
    uint16_t bound_port; /* actual port (useful when bind.port was 0) */
    mav_udp_counters n;
    mavlink_signing_t signing;         /* the parser's channel points here (cfg.sign) */
    mavlink_signing_streams_t streams; /* must not move after mav_udp_open */
    /* called for each refusal (may be NULL): the caller logs it */
    void (*on_refused)(void *user, const mav_refusal *r);
    void *refused_user;
} mav_udp;

/* Parse "A.B.C.D:PORT"; only 127.0.0.0/8 is accepted (this rig talks loopback only).
   0 on success, -1 with a message. */
int mav_parse_endpoint(const char *text, mav_endpoint *ep, char *err, size_t errlen);

/* Read a signing key file: 64 hex digits (upper or lower case), then optional whitespace,
   nothing else; the file must not be readable or writable by group or others (mode 0600 or
   0400). 0 on success, -1 with a message naming the file. */
int mav_key_load(const char *path, uint8_t key[MAV_KEY_LEN], char *err, size_t errlen);
/* Our signing timestamp now: 10 us units since 2015-01-01 (CLOCK_REALTIME). */
uint64_t mav_sign_time_now(void);

int mav_udp_open(mav_udp *m, const mav_udp_config *cfg, char *err, size_t errlen);
void mav_udp_close(mav_udp *m);
/* Read and handle every pending datagram (bounded per call). Returns messages handled. */
unsigned mav_udp_drain(mav_udp *m, const mav_udp_handlers *h);

/* Senders; dest is a MAV_TO_* mask (PLANT is skipped when there is no plant peer).
   Return the number of datagrams that failed (0 = all sent). */
unsigned mav_udp_send_heartbeat(mav_udp *m, unsigned dest, uint8_t base_mode,
                                uint32_t custom_mode, uint8_t system_status);
unsigned mav_udp_send_status(mav_udp *m, unsigned dest, const mavlink_ase_ctrl_status_t *st);
unsigned mav_udp_send_command(mav_udp *m, uint32_t sample_echo, const float u_deg[4]);
/* PARAM_VALUE of entry index to the ground-station peer (a value that changed on its own).
   Returns the number of datagrams that failed; 1 also when there is no such entry. */
unsigned mav_udp_send_param(mav_udp *m, const mav_udp_handlers *h, uint16_t index);

#endif

/*
 * fuzz_fw_mav.c - the flight image's MAVLink byte-stream parser and dispatch
 * (port/stm32h743/fw_mav.c: mavlink_frame_char_buffer over the image's reduced CRC_EXTRA
 * table, COMMAND_LONG engage, COMMAND_INT, HEARTBEAT), fed as the UART feeds it: any bytes,
 * in any split.
 *
 * Input: byte 0 picks the chunking (0: the whole stream at once, else chunks of 1..255
 * bytes) and whether the transport refuses writes (bit 7 of byte 1), then the stream.
 * Invariants: the same stream gives the same counters and the same bytes out whatever the
 * split (the parser keeps its state between calls); every write is one COMMAND_ACK frame
 * (MAVLink 2 magic, its length) and there is one per command answered; on_engage is only
 * ever asked for engage or disengage by a COMMAND_LONG for us.
 */
#include "fw_mav.h" /* first: it configures the generated mavlink headers */

#include "fw_config.h"
#include "fuzz_util.h"

/* The public test key (fw_config.h: never a flight image's): a command must be signed with
   it; random bytes reach the signature check and its refusals, the corpus's signed frames
   (gen_corpus.py) the dispatch behind it. */
static const uint8_t k_key[FW_MAV_KEY_LEN] = FW_MAV_KEY;

typedef struct {
    bool refuse;
    uint32_t writes;
    uint32_t hash; /* FNV-1a of every byte written, in order */
    uint32_t engages, disengages;
} sink;

static bool on_write(void *ctx, const uint8_t *buf, size_t len)
{
    sink *k = ctx;
    /* MAVLink 2 trims trailing zero bytes of the payload: at most COMMAND_ACK's length */
    FZ_CHECK(len > MAVLINK_NUM_NON_PAYLOAD_BYTES &&
             len <= MAVLINK_NUM_NON_PAYLOAD_BYTES + MAVLINK_MSG_ID_COMMAND_ACK_LEN);
    FZ_CHECK(buf[0] == MAVLINK_STX);
    FZ_CHECK(buf[1] == len - MAVLINK_NUM_NON_PAYLOAD_BYTES); /* payload length field */
    const uint32_t msgid = (uint32_t)buf[7] | ((uint32_t)buf[8] << 8) | ((uint32_t)buf[9] << 16);
    FZ_CHECK(msgid == MAVLINK_MSG_ID_COMMAND_ACK);
    k->writes++;
    for (size_t i = 0; i < len; ++i) {
        k->hash = (k->hash ^ buf[i]) * 16777619u;
    }
    return !k->refuse;
}

static uint8_t on_engage(void *user, bool engage)
{
    sink *k = user;
    if (engage) {
        k->engages++;
    } else {
        k->disengages++;
    }
    return MAV_RESULT_ACCEPTED;
}

static void run(const uint8_t *p, size_t n, size_t chunk, bool refuse, fw_mav *m, sink *k)
{
    memset(k, 0, sizeof *k);
    k->hash = 2166136261u;
    k->refuse = refuse;
    fw_mav_init(m, 1u, 1u, on_write, k, on_engage, k, k_key, FW_MAV_SIGN_TIME0);
    if (chunk == 0u) {
        fw_mav_rx(m, p, n);
    } else {
        for (size_t i = 0; i < n; i += chunk) {
            fw_mav_rx(m, p + i, n - i < chunk ? n - i : chunk);
        }
    }
    FZ_CHECK(k->writes == m->n.commands);
    FZ_CHECK(m->n.tx_messages + m->n.tx_dropped == m->n.commands);
    FZ_CHECK(refuse ? m->n.tx_messages == 0u : m->n.tx_dropped == 0u);
    FZ_CHECK(k->engages + k->disengages <= m->n.commands);
    FZ_CHECK(m->n.not_for_us + m->n.commands + m->n.heartbeats + m->n.unhandled >= m->n.messages);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static fw_mav whole, split;
    sink a, b;
    if (size < 2u) {
        return 0;
    }
    const size_t chunk = data[0];
    const bool refuse = (data[1] & 0x80u) != 0u;
    run(data + 2, size - 2u, 0u, refuse, &whole, &a);
    run(data + 2, size - 2u, chunk == 0u ? 1u : chunk, refuse, &split, &b);
    FZ_CHECK(memcmp(&whole.n, &split.n, sizeof whole.n) == 0);
    FZ_CHECK(a.writes == b.writes && a.hash == b.hash);
    FZ_CHECK(a.engages == b.engages && a.disengages == b.disengages);
    return 0;
}

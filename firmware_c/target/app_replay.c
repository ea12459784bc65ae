/*
 * app_replay.c - the flight image's application (port/stm32h743/fw_app.c, fw_mav.c, the
 * link layer, the core) on the Cortex-M7 under QEMU, with the board replaced by fakes:
 * what the board would receive is fed in, what it would send is checked.
 *
 * rac_lco_case1's y, as the plant sends it: SENSOR_TIP + SENSOR_FUS per sample (DBC
 * packing, CRC-8), after a MAVLink COMMAND_LONG MAV_CMD_ASE_ENGAGE from a ground station;
 * one fw_app_period per sample; FW_CASE "auto" (block 5 on the whole design table).
 * The engage is signed (fw_config.h's key: the public test key in this build) and its
 * reception (parse, signature check, dispatch, the ACK) is counted in instructions; an
 * unsigned copy of it must be refused.
 * Checks: the engage is ACKed (ACCEPTED); per period exactly CTRL_STATUS then SURFACE_CMD,
 * the command's counter byte the sample's, its mode the host replay's, its four commands
 * the host replay's to within half the DBC's 0.0125 deg step (+ WIRE_TOL_DEG in single
 * precision; the CAN lane quantises y to
 * 0.001 g, the vector's y are those values, decoded they may differ from the JSON's decimal
 * by an ulp); CTRL_HEARTBEAT at 1 Hz; and the stack below main that all of it needs (the
 * flight image's main path: fw_app_period -> rac_step, fw_mav senders) within
 * RP_MAIN_STACK_MAX, the image's stack minus the exception frames (target/CMakeLists.txt).
 */
#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "ase_hil_can.h"
#include "crc8.h"
#include "fw_app.h"
#include "fw_config.h"
#include "insn_count.h"
#include "rac/rac_controller.h"
#include "rac_design_table.h"
#include "rac_vectors.h"
#include "replay.h"
#include "semihost.h"
#include "sign_frame.h"

#define SURFACE_LSB_DEG 0.0125
#define MAX_FRAMES 8u
/* How far the commands may be from the host's double ones before the wire's rounding: 0
   (rounding only) in double; in single precision 1e-3 deg, ten times the largest deviation
   the replay measures on this vector (the m7f/m4f replay_vectors tests bound it by SNR). */
#ifdef RAC_USE_FLOAT
#define WIRE_TOL_DEG 1e-3
#else
#define WIRE_TOL_DEG 1e-9
#endif

static rac_controller g_c;
static fw_app g_app;
static unsigned g_failures;

/* what the fake board saw sent in the current period */
static link_can_frame g_sent[MAX_FRAMES];
static unsigned g_n_sent;
static unsigned g_heartbeats;
static uint8_t g_mav_out[512];
static size_t g_n_mav_out;
static uint32_t g_mav_bytes;

static void fail(const char *what)
{
    g_failures++;
    (void)printf("FAIL: %s\n", what);
}

static bool fake_can_send(void *ctx, const link_can_frame *f)
{
    (void)ctx;
    if (f->id == ASE_HIL_CAN_CTRL_HEARTBEAT_FRAME_ID) {
        g_heartbeats++;
        return true;
    }
    if (g_n_sent >= MAX_FRAMES) {
        return false;
    }
    g_sent[g_n_sent++] = *f;
    return true;
}

static bool fake_mav_write(void *ctx, const uint8_t *buf, size_t len)
{
    (void)ctx;
    g_mav_bytes += (uint32_t)len;
    if (len <= sizeof g_mav_out - g_n_mav_out) {
        memcpy(&g_mav_out[g_n_mav_out], buf, len);
        g_n_mav_out += len;
    }
    return true;
}

static link_can_frame tip(uint16_t counter, double le, double te)
{
    struct ase_hil_can_sensor_tip_t m;
    link_can_frame f;
    (void)ase_hil_can_sensor_tip_init(&m);
    m.tip_accel_le = ase_hil_can_sensor_tip_tip_accel_le_encode(le);
    m.tip_accel_te = ase_hil_can_sensor_tip_tip_accel_te_encode(te);
    m.sample_counter = counter;
    m.sensor_valid = 3u;
    memset(&f, 0, sizeof f);
    (void)ase_hil_can_sensor_tip_pack(f.data, &m, 8);
    f.id = ASE_HIL_CAN_SENSOR_TIP_FRAME_ID;
    f.len = 8u;
    f.data[7] = crc8_can_frame(f.id, f.data);
    return f;
}

static link_can_frame fus(uint16_t counter)
{
    struct ase_hil_can_sensor_fus_t m;
    link_can_frame f;
    (void)ase_hil_can_sensor_fus_init(&m);
    m.sample_counter = counter;
    m.sensor_valid = 3u;
    memset(&f, 0, sizeof f);
    (void)ase_hil_can_sensor_fus_pack(f.data, &m, 8);
    f.id = ASE_HIL_CAN_SENSOR_FUS_FRAME_ID;
    f.len = 8u;
    f.data[7] = crc8_can_frame(f.id, f.data);
    return f;
}

/* A ground station's COMMAND_LONG MAV_CMD_ASE_ENGAGE, signed with the image's key, through
   the firmware's parser (after an unsigned copy, which must be refused); the signed one's
   reception counted in instructions (QEMU -icount, calibrated as target/replay.c does). */
static void gcs_engage(void)
{
    static const uint8_t key[FW_MAV_KEY_LEN] = FW_MAV_KEY;
    mavlink_message_t msg;
    mavlink_status_t st;
    memset(&st, 0, sizeof st);
    (void)mavlink_msg_command_long_pack_status(255u, 190u, &st, &msg, FW_MAV_SYSID, FW_MAV_COMPID,
                                               MAV_CMD_ASE_ENGAGE, 0u, 1.0f, 0.0f, 0.0f, 0.0f,
                                               0.0f, 0.0f, 0.0f);
    uint8_t buf[MAVLINK_MAX_PACKET_LEN];
    uint16_t len = mavlink_msg_to_send_buffer(buf, &msg);
    g_n_mav_out = 0u;
    fw_app_mav_bytes(&g_app, buf, len);
    if (g_n_mav_out != 0u || g_app.mav.n.unsigned_refused != 1u || g_app.c->engaged) {
        fail("an unsigned MAV_CMD_ASE_ENGAGE was not refused");
    }
    len = sign_frame(buf, len, MAVLINK_MSG_ID_COMMAND_LONG_CRC, key, 0u, 1000000u);
    insn_count_init();
    const uint32_t loop_ticks = insn_count_known_loop(100000u); /* 200 000 instructions */
    const uint32_t per_tick = loop_ticks == 0u ? 0u : (200000u + loop_ticks / 2u) / loop_ticks;
    fw_app_mav_bytes(&g_app, buf, 3u); /* split: the parser keeps its state */
    const uint32_t t0 = insn_count_ticks();
    fw_app_mav_bytes(&g_app, buf + 3, (size_t)(len - 3u));
    const uint32_t ticks = insn_count_elapsed(t0, insn_count_ticks());
    (void)printf("signed COMMAND_LONG received (parse, SHA-256 signature check, dispatch, "
                 "ACK): %lu instructions (+-%lu)\n",
                 (unsigned long)(ticks * per_tick), (unsigned long)per_tick);
    if (g_app.mav.n.signed_ok != 1u) {
        fail("the signed MAV_CMD_ASE_ENGAGE did not pass the signature check");
    }
    /* parse what came back; the image's CRC_EXTRA table (fw_mav.h) has only what it
       receives, so the ACK's checksum is checked here with the dialect's CRC_EXTRA */
    mavlink_message_t in;
    mavlink_status_t ist;
    memset(&ist, 0, sizeof ist);
    bool acked = false;
    for (size_t i = 0u; i < g_n_mav_out; ++i) {
        const uint8_t got = mavlink_frame_char_buffer(&in, &ist, g_mav_out[i], NULL, NULL);
        if (got == MAVLINK_FRAMING_BAD_CRC && in.msgid == MAVLINK_MSG_ID_COMMAND_ACK) {
            uint16_t crc = in.checksum; /* header and payload, without CRC_EXTRA */
            crc_accumulate(MAVLINK_MSG_ID_COMMAND_ACK_CRC, &crc);
            mavlink_command_ack_t a;
            mavlink_msg_command_ack_decode(&in, &a);
            acked = crc == (uint16_t)(in.ck[0] | (in.ck[1] << 8)) &&
                    a.command == MAV_CMD_ASE_ENGAGE && a.result == MAV_RESULT_ACCEPTED &&
                    a.target_system == 255u && a.target_component == 190u;
        }
    }
    if (!acked) {
        fail("no COMMAND_ACK ACCEPTED for MAV_CMD_ASE_ENGAGE");
    }
}

#define PAINT 0xC0FFEE5Au
extern uint32_t tgt_stack_bottom[];
static uintptr_t g_paint_top;

__attribute__((noinline)) static void stack_paint(void)
{
    uintptr_t sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    g_paint_top = sp - 256u;
    for (uint32_t *p = tgt_stack_bottom; (uintptr_t)p < g_paint_top; ++p) {
        *p = PAINT;
    }
}

static uint32_t stack_used(void)
{
    const uint32_t *p = tgt_stack_bottom;
    while ((uintptr_t)p < g_paint_top && *p == PAINT) {
        ++p;
    }
    return (uint32_t)(g_paint_top + 256u - (uintptr_t)p);
}

static const rp_trace *host_trace(const char *name)
{
    for (unsigned i = 0u; i < rp_host_trace_count; ++i) {
        if (strcmp(rp_host_trace[i].name, name) == 0) {
            return &rp_host_trace[i];
        }
    }
    return NULL;
}

/* Check one period's frames against the host replay's sample k. */
static void check_period(uint16_t k, const rp_trace *t, double *dmax)
{
    if (g_n_sent != 2u || g_sent[0].id != ASE_HIL_CAN_CTRL_STATUS_FRAME_ID ||
        g_sent[1].id != ASE_HIL_CAN_SURFACE_CMD_FRAME_ID) {
        (void)printf("  sample %u: %u frames, first id 0x%lx\n", k, g_n_sent,
                     g_n_sent ? (unsigned long)g_sent[0].id : 0ul);
        fail("a period must send CTRL_STATUS then SURFACE_CMD");
        return;
    }
    struct ase_hil_can_ctrl_status_t s;
    struct ase_hil_can_surface_cmd_t c;
    if (ase_hil_can_ctrl_status_unpack(&s, g_sent[0].data, 8) != 0 ||
        ase_hil_can_surface_cmd_unpack(&c, g_sent[1].data, 8) != 0) {
        fail("frames do not unpack");
        return;
    }
    if (s.mode != t->mode[k]) {
        (void)printf("  sample %u: CTRL_STATUS mode %u, host replay %u\n", k, s.mode, t->mode[k]);
        fail("mode on the wire differs from the host replay");
    }
    if (c.echo_counter != (uint8_t)k) {
        fail("SURFACE_CMD does not echo the sample counter");
    }
    const double got[4] = {ase_hil_can_surface_cmd_ail_cmd_decode(c.ail_cmd),
                           ase_hil_can_surface_cmd_tef_cmd_decode(c.tef_cmd),
                           ase_hil_can_surface_cmd_ilef_cmd_decode(c.ilef_cmd),
                           ase_hil_can_surface_cmd_olef_cmd_decode(c.olef_cmd)};
    for (unsigned i = 0u; i < 4u; ++i) {
        bool clipped;
        const double want = cmd_clip_deg((double)t->u[k][i], &clipped);
        const double d = fabs(got[i] - want);
        *dmax = d > *dmax ? d : *dmax;
        if (!(d <= 0.5 * SURFACE_LSB_DEG + WIRE_TOL_DEG)) {
            (void)printf("  sample %u: surface %u on the wire %.4f deg, host replay %.6f deg\n", k,
                         i, got[i], want);
            fail("command on the wire differs from the host replay by more than half a step");
        }
    }
}

int main(void)
{
    const rv_vector *v = NULL;
    for (unsigned i = 0u; i < rv_vector_count; ++i) {
        v = strcmp(rv_vectors[i].name, "rac_lco_case1") == 0 ? &rv_vectors[i] : v;
    }
    const rp_trace *t = host_trace("auto_rac_lco_case1");
    if (v == NULL || t == NULL || t->n != v->n) {
        fail("rac_lco_case1 vector or its host replay missing");
        return 1;
    }
    (void)printf("fw_app replay on the M7 (%s): rac_lco_case1 through CAN frames, FW_CASE \"%s\"\n",
                 sizeof(rac_real) == 4u ? "single precision, as flown" : "double", FW_CASE);
    (void)printf("RAM of the application: rac_controller %u bytes, fw_app %u bytes\n",
                 (unsigned)sizeof(rac_controller), (unsigned)sizeof(fw_app));
    stack_paint();
    rac_params prm;
    v->params(&prm);
    const rac_design *d0 = NULL;
    for (unsigned i = 0u; d0 == NULL && i < rac_design_count; ++i) {
        d0 = rac_design_table[i].p == 2u ? &rac_design_table[i] : NULL;
    }
    if (d0 == NULL || rac_init(&g_c, d0, &prm) != RAC_OK ||
        rac_set_database(&g_c, rac_design_table, (uint16_t)rac_design_count) != RAC_OK) {
        fail("controller init");
        return 1;
    }
    static const fw_io io = {NULL, fake_can_send, fake_mav_write, NULL, 0u};
    fw_app_init(&g_app, &g_c, &io);
    gcs_engage();
    double dmax = 0.0;
    for (uint16_t k = 0u; k < v->n; ++k) {
        const link_can_frame ft = tip(k, (double)v->y[k][0], (double)v->y[k][1]);
        const link_can_frame ff = fus(k);
        fw_app_can_frame(&g_app, &ft);
        fw_app_can_frame(&g_app, &ff);
        g_n_sent = 0u;
        fw_app_period(&g_app, 0u);
        check_period(k, t, &dmax);
        if (g_failures > 5u) {
            break;
        }
    }
    const uint32_t stack = stack_used();
    const unsigned want_hb = (v->n + FW_HEARTBEAT_PERIODS - 1u) / FW_HEARTBEAT_PERIODS;
    (void)printf("%u periods: max |u_wire - u_host| %.5f deg (half step %.5f), %u heartbeats "
                 "(expected %u), %lu MAVLink bytes sent, guard accepted %lu, steps %lu\n",
                 v->n, dmax, 0.5 * SURFACE_LSB_DEG, g_heartbeats, want_hb,
                 (unsigned long)g_mav_bytes, (unsigned long)g_app.loop.guard.n.accepted,
                 (unsigned long)g_app.loop.n.steps);
    if (g_heartbeats != want_hb) {
        fail("CTRL_HEARTBEAT not at 1 Hz");
    }
    if (g_app.loop.n.steps != v->n || g_app.loop.guard.n.accepted != v->n) {
        fail("not every sample accepted and stepped on");
    }
    if (rac_get_report(&g_c)->selected != t->selected) {
        fail("block 5 picked another design than in the host replay");
    }
    (void)printf("stack: main path below main %lu bytes (limit %u = the image's %u minus the "
                 "exception frames)\n",
                 (unsigned long)stack, RP_MAIN_STACK_MAX, RP_STACK_BYTES);
    if (stack > RP_MAIN_STACK_MAX) {
        fail("the flight image's main path needs more stack than it reserves");
    }
    (void)printf(g_failures == 0u ? "fw_app replay: PASS\n" : "fw_app replay: FAILED\n");
    return g_failures == 0u ? 0 : 1;
}

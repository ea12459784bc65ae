/*
 * main.c - the flight image: the RAC controller on a NUCLEO-H743ZI. Board bring-up, the
 * controller for FW_CASE, then a loop that sleeps until the 80 Hz tick and runs one
 * control period (fw_app.c) per tick; the UART is served between ticks.
 * The same core sources as the Linux process (firmware_c/src/core, one CMake glob).
 */
#include <stddef.h>
#include <string.h>

#include "board.h"
#include "fw_app.h"
#include "fw_config.h"
#include "rac/rac_controller.h"
#include "rac_design_table.h"

void TIM6_DAC_IRQHandler(void);
void USART3_IRQHandler(void);

/* Static: the controller is ~30 KB; the stack is kept for the call chain. */
static rac_controller g_ctrl;
static fw_app g_app;
static board g_board;

void TIM6_DAC_IRQHandler(void)
{
    h7_tim_irq(&g_board.tim);
}

void USART3_IRQHandler(void)
{
    h7_uart_irq(&g_board.uart);
}

static bool can_send(void *ctx, const link_can_frame *f)
{
    return h7_fdcan_send(&((board *)ctx)->can, f);
}

static bool mav_write(void *ctx, const uint8_t *buf, size_t len)
{
    return h7_uart_write(&((board *)ctx)->uart, buf, len);
}

static uint32_t cycles(void *ctx)
{
    (void)ctx;
    return board_cycles();
}

static void serve_uart(void)
{
    uint8_t buf[32];
    size_t n;
    while ((n = h7_uart_read(&g_board.uart, buf, sizeof buf)) > 0u) {
        fw_app_mav_bytes(&g_app, buf, n);
    }
}

/* The design for FW_CASE: "auto" starts from the first p = 2 design, block 5 picks. */
static bool controller_init(void)
{
    rac_params prm;
    rac_params_default(&prm);
    const bool auto_case = strcmp(FW_CASE, "auto") == 0;
    const rac_design *d = NULL;
    for (unsigned i = 0u; auto_case && d == NULL && i < rac_design_count; ++i) {
        d = (rac_design_table[i].p == 2u) ? &rac_design_table[i] : NULL;
    }
    if (!auto_case) {
        d = rac_design_find(FW_CASE);
    }
    if (d == NULL || rac_init(&g_ctrl, d, &prm) != RAC_OK) {
        return false;
    }
    if (auto_case &&
        rac_set_database(&g_ctrl, rac_design_table, (uint16_t)rac_design_count) != RAC_OK) {
        return false;
    }
    rac_engage(&g_ctrl, FW_ENGAGE_AT_BOOT != 0);
    return true;
}

int main(void)
{
    if (board_init(&g_board) != 0 || !controller_init()) {
        board_halt();
    }
    static fw_io io;
    io = (fw_io){&g_board, can_send, mav_write, cycles, g_board.clocks.sysclk_hz};
    fw_app_init(&g_app, &g_ctrl, &io);

    uint32_t last = g_board.tim.ticks;
    for (;;) {
        const uint32_t now = g_board.tim.ticks;
        if (now == last) {
            serve_uart();
            board_wait();
            continue;
        }
        const uint32_t missed = now - last - 1u;
        last = now;
        link_can_frame f;
        while (h7_fdcan_receive(&g_board.can, &f)) {
            fw_app_can_frame(&g_app, &f);
        }
        h7_fdcan_events ev;
        h7_fdcan_poll(&g_board.can, &ev);
        if (ev.entered_bus_off || ev.entered_error_passive) {
            fw_app_can_error(&g_app);
        }
        serve_uart();
        fw_app_period(&g_app, missed);
    }
}

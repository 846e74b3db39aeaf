/* SMART head motor controller, ATmega128 at 16 MHz: the main loop parses frames from the ZigBee
 * UART, executes them and replies; control runs in the 1 kHz interrupt (control.c). */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <avr/wdt.h>

#include "avr_mcu_section.h"
#include "control.h"
#include "encoders.h"
#include "motors.h"
#include "smart_board.h"
#include "smart_head_constants.h"
#include "smart_protocol.h"
#include "uart.h"

#ifndef SMART_FW_BAUD
#define SMART_FW_BAUD 57600UL
#endif

/* The ELF names its MCU, clock and supplies, so simavr needs no flags (not flashed: own section).
 */
AVR_MCU(SMART_BOARD_F_CPU, "atmega128");
AVR_MCU_VOLTAGES(5000, 5000, SMART_BOARD_ADC_REF_MV);

static smart_parser parser;

static void reply(const smart_frame* request, const uint8_t* payload, uint8_t length) {
  uint8_t frame[SMART_MAX_FRAME];
  const uint8_t size = (uint8_t)smart_encode_frame((uint8_t)(request->type | SMART_REPLY),
                                                   request->seq, payload, length, frame);
  uart_write(frame, size); /* a full ring drops the reply; the host retries */
}

static void reply_ack(const smart_frame* request, uint8_t status, uint8_t rejected) {
  const smart_ack ack = {status, rejected};
  uint8_t payload[SMART_ACK_SIZE];
  reply(request, payload, smart_pack_ack(&ack, payload));
}

/* Every request type answers with its own type | SMART_REPLY and the request's sequence number. */
static void on_frame(const smart_frame* f, void* context) {
  (void)context;
  if (f->type & SMART_REPLY) return; /* our own echo or noise: not a request */
  control_link_alive();
  uint8_t payload[SMART_MAX_PAYLOAD];
  smart_targets targets;
  switch (f->type) {
    case SMART_MSG_PING: {
      if (f->length != 0) break;
      const smart_pong pong = {SMART_STATUS_OK, SMART_PROTOCOL_VERSION,    SMART_FIRMWARE_VERSION,
                               SMART_JOINTS,    SMART_HEAD_COUNTS_PER_REV, SMART_FW_BAUD};
      reply(f, payload, smart_pack_pong(&pong, payload));
      return;
    }
    case SMART_MSG_SET_TARGETS:
    case SMART_MSG_CALIBRATE: {
      if (!smart_unpack_targets(f, &targets)) break;
      const uint8_t rejected = f->type == SMART_MSG_SET_TARGETS
                                   ? control_set_targets(targets.counts)
                                   : control_calibrate(targets.counts);
      reply_ack(f, rejected ? SMART_STATUS_BEYOND_LIMIT : SMART_STATUS_OK, rejected);
      return;
    }
    case SMART_MSG_MOVE: {
      /* SET_TARGETS and READ_STATE in one exchange: the per-frame command. */
      if (!smart_unpack_targets(f, &targets)) break;
      const uint8_t rejected = control_set_targets(targets.counts);
      smart_state state;
      control_snapshot(&state);
      smart_motion motion;
      motion.status = rejected ? SMART_STATUS_BEYOND_LIMIT : SMART_STATUS_OK;
      motion.rejected_mask = rejected;
      motion.uptime_ms = state.uptime_ms;
      for (uint8_t j = 0; j < SMART_JOINTS; ++j) {
        motion.position[j] = state.position[j];
        motion.velocity[j] = state.velocity[j];
      }
      motion.fault_flags = state.fault_flags;
      motion.tilt_adc = state.tilt_adc;
      reply(f, payload, smart_pack_motion(&motion, payload));
      return;
    }
    case SMART_MSG_READ_STATE: {
      if (f->length != 0) break;
      smart_state state;
      state.status = SMART_STATUS_OK;
      control_snapshot(&state);
      state.rx_bad_frames = (uint16_t)parser.frames_bad;
      reply(f, payload, smart_pack_state(&state, payload));
      return;
    }
    case SMART_MSG_HOME:
    case SMART_MSG_STOP:
      if (f->length != 0) break;
      if (f->type == SMART_MSG_HOME)
        control_home();
      else
        control_stop();
      reply_ack(f, SMART_STATUS_OK, 0);
      return;
    default:
      reply_ack(f, SMART_STATUS_UNKNOWN_TYPE, 0);
      return;
  }
  reply_ack(f, SMART_STATUS_BAD_LENGTH, 0);
}

int main(void) {
  const uint8_t reset_cause = MCUCSR;
  MCUCSR = 0;
  wdt_enable(WDTO_120MS); /* the main loop must come round; a hang resets with motors off */
  motors_init();
  encoders_init();
  uart_init();
  smart_parser_init(&parser);
  control_init((reset_cause & _BV(WDRF)) ? SMART_FAULT_RESET_WDT : 0);
  set_sleep_mode(SLEEP_MODE_IDLE);
  sei();
  for (;;) {
    /* The hardware watchdog is fed only when both the main loop and the control tick run. */
    if (control_take_tick()) wdt_reset();
    uint8_t byte;
    while (uart_read(&byte)) smart_parser_push(&parser, byte, on_frame, 0);
    /* Sleep until the next interrupt; interrupts are re-enabled by the instruction before
     * SLEEP, so a byte arriving between the check and the sleep still wakes us. */
    cli();
    if (!uart_read_pending()) {
      sleep_enable();
      sei();
      sleep_cpu();
      sleep_disable();
    }
    sei();
  }
}

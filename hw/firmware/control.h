/* Position control of the four joints in the 1 kHz Timer0 interrupt: trapezoidal setpoint,
 * PID with feed-forward, joint limits, link watchdog, velocity estimate, tilt ADC.
 * In: targets (encoder counts) from commands. Out: motor duties, the state for READ_STATE. */
#ifndef SMART_FW_CONTROL_H
#define SMART_FW_CONTROL_H

#include <stdint.h>

#include "smart_protocol.h"

/* Link watchdog: motors stop when no valid frame came for this long. */
#define SMART_FW_LINK_TIMEOUT_MS 250u

void control_init(uint16_t initial_faults);
/* Each returns the mask of joints whose value is beyond its limit; nothing changes unless 0. */
uint8_t control_set_targets(const int32_t targets[4]);
uint8_t control_calibrate(const int32_t counts_now[4]);
void control_home(void);
void control_stop(void);
/* A valid frame arrived: feeds the link watchdog. */
void control_link_alive(void);
void control_snapshot(smart_state* out);
/* 1 when a control tick ran since the last call (then cleared). */
uint8_t control_take_tick(void);

#endif

/* The four motor drivers: PWM duty and direction per joint (smart_board.h).
 * In: a signed duty -SMART_BOARD_PWM_TOP..+SMART_BOARD_PWM_TOP per joint. Out: OC1A/B/C, OC3A,
 * PC0..3. */
#ifndef SMART_FW_MOTORS_H
#define SMART_FW_MOTORS_H

#include <stdint.h>

void motors_init(void);
/* Positive duty drives towards positive counts. */
void motors_drive(uint8_t joint, int16_t duty);
/* Every motor off, one joint at a time (callable from the main loop while the tick runs). */
void motors_off(void);

#endif

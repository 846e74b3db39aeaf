/* Quadrature decoding of the four joint encoders on INT0..INT7 (smart_board.h).
 * In: edges on channels A/B. Out: signed counts per joint, an error flag for skipped states. */
#ifndef SMART_FW_ENCODERS_H
#define SMART_FW_ENCODERS_H

#include <stdint.h>

void encoders_init(void);
/* Counts of all joints, copied atomically. */
void encoders_read(int32_t counts[4]);
/* Sets the counts the joints are at now (calibration). */
void encoders_set(const int32_t counts[4]);
/* 1 when a transition skipped a quadrature state since the last call (then cleared). */
uint8_t encoders_take_error(void);

#endif

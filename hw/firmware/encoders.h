/* x2 quadrature decoding of the four joint encoders, A on INT0/2/4/6 (smart_board.h).
 * In: edges on channel A, levels of B. Out: signed counts per joint, an error flag for an edge
 * served too late. */
#ifndef SMART_FW_ENCODERS_H
#define SMART_FW_ENCODERS_H

#include <stdint.h>

void encoders_init(void);
/* Counts of all joints, copied atomically. */
void encoders_read(int32_t counts[4]);
/* Sets the count joint j is at now (calibration). */
void encoders_set_joint(uint8_t j, int32_t count);
/* 1 when an A interrupt found A back at its level with B changed (two A edges and motion
 * between them in one service: the count is ambiguous by 4) since the last call (then cleared). */
uint8_t encoders_take_error(void);

#endif

/* Controller tuning per joint (neck_pan, neck_tilt, left_eye_pan, right_eye_pan), and the speed
 * cap of the interrupt-driven quadrature decoding. Tuned against the bench's motor models. */
#ifndef SMART_FW_CONTROL_GAINS_H
#define SMART_FW_CONTROL_GAINS_H

/* Duty (0..799) per unit, times 256. u = KFF*v_ref + KP*e + KD*(v_ref - v) + KI*sum(e), where
 * e is in counts and velocities in counts per 1 ms tick. */
#define SMART_FW_KFF_Q8 {6400L, 6400L, 3200L, 3200L}
#define SMART_FW_KP_Q8 {1536L, 1536L, 1024L, 1024L}
#define SMART_FW_KD_Q8 {5120L, 5120L, 2560L, 2560L}
#define SMART_FW_KI_Q8 {16L, 16L, 16L, 16L}

/* Each encoder edge costs an interrupt (50 to 90 cycles): at these speeds (0.75 rad/s neck,
 * 1.5 rad/s eyes) all four joints together take about a third of the CPU, and even motors
 * running away at full duty (bench: 1 and 2 rad/s) leave the main loop alive. The model's
 * smart_velocity_limit is capped to them (docs/HARDWARE.md). */
#define SMART_FW_DECODER_MAX_COUNTS_PER_S {11937L, 11937L, 23873L, 23873L}

#endif

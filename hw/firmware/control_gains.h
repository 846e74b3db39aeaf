/* Controller tuning per joint (neck_pan, neck_tilt, left_eye_pan, right_eye_pan), and the speed
 * cap of the interrupt-driven quadrature decoding. Tuned against the bench's motor models. */
#ifndef SMART_FW_CONTROL_GAINS_H
#define SMART_FW_CONTROL_GAINS_H

/* Duty (0..799) per unit, times 256. u = KFF*v_ref + KP*e + KD*(v_ref - v) + KI*sum(e), where
 * e is in counts and velocities in counts per 1 ms tick. */
#define SMART_FW_KFF_Q8 {8043L, 8043L, 4826L, 4826L}
#define SMART_FW_KP_Q8 {3072L, 3072L, 1024L, 1024L}
#define SMART_FW_KD_Q8 {5120L, 5120L, 2560L, 2560L}
#define SMART_FW_KI_Q8 {64L, 64L, 16L, 16L}
/* Acceleration feed-forward, duty per count/tick^2, times 256: KFF times the motor's time
 * constant in ticks. */
#define SMART_FW_KA_Q8 {241290L, 241290L, 48260L, 48260L}

/* Acceleration limit of the setpoint, counts/s^2: 12 rad/s^2 neck, 50 rad/s^2 eyes. */
#define SMART_FW_ACCEL_COUNTS_PER_S2 {190986L, 190986L, 795775L, 795775L}

/* Each encoder edge costs an interrupt (50 to 120 cycles), and x4 decoding loses a count when
 * an edge waits longer than one count period for its interrupt. At these speeds (0.6 rad/s
 * neck, 1.2 rad/s eyes) an eye count lasts 840 cycles, well above the worst latency of all
 * other interrupts together, and all four joints take under a quarter of the CPU. The model's
 * smart_velocity_limit is capped to them (docs/HARDWARE.md). */
#define SMART_FW_DECODER_MAX_COUNTS_PER_S {19099L, 19099L, 31831L, 31831L}

#endif

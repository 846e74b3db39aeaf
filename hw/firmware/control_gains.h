/* Controller tuning per joint (neck_pan, neck_tilt, left_eye_pan, right_eye_pan), and the speed
 * caps of the interrupt-driven quadrature decoding. Tuned against the bench's motor models
 * (hw/bench/head_bench.cc) with smart_hw_steps. */
#ifndef SMART_FW_CONTROL_GAINS_H
#define SMART_FW_CONTROL_GAINS_H

/* Duty (0..799) per unit, times 256. u = KFF*v_ref + KA*a_ref + KP*e + KD*(v_ref - v) +
 * KI*sum(e), where e is in counts, velocities in counts per 1 ms tick, accelerations in counts
 * per tick^2. KFF = 256 x 800 / (the motor's no-load speed in counts per tick): 1.6 rad/s neck,
 * 2.67 rad/s eyes. */
#define SMART_FW_KFF_Q8 {8043L, 8043L, 4826L, 4826L}
#define SMART_FW_KP_Q8 {3072L, 3072L, 1024L, 1024L}
#define SMART_FW_KD_Q8 {5120L, 5120L, 2560L, 2560L}
#define SMART_FW_KI_Q8 {64L, 64L, 16L, 16L}
/* Acceleration feed-forward, duty per count/tick^2, times 256: KFF times the motor's time
 * constant in ticks. */
#define SMART_FW_KA_Q8 {241290L, 241290L, 48260L, 48260L}

/* Acceleration limit of the setpoint, counts/s^2: 12 rad/s^2 neck, 50 rad/s^2 eyes. */
#define SMART_FW_ACCEL_COUNTS_PER_S2 {190986L, 190986L, 795775L, 795775L}

/* Speed caps of the interrupt-driven x2 decoding (encoders.c), from cycles measured in simavr
 * (smart_hw_steps --profile). An A edge must be served before B's next edge, one count later.
 * The A interrupts cost 87 cycles (eyes, INT4/6) and 106/125 (neck, INT0/2, which flip their
 * edge sense); the right eye's INT6 has the lowest priority, so at worst it waits for the
 * longest interrupt lock while joints are driven (the UART's RX interrupt, 63 cycles; the
 * longer locks of STOP, CALIBRATE and a restart run with the motors off) and INT0, INT2 and INT4 (318),
 * then 33 cycles to its pin read: 414 cycles. At 2.0 rad/s an eye count lasts 503 cycles
 * (2.4 rad/s would give 419: no margin); the longest wait measured is 341 + 33. The neck waits
 * at most 63 + 106 + 33 = 202 cycles against 838 at 1.2 rad/s: its cap is set by CPU load. All
 * four at their caps: 2 x 15915 x 87 + 9549 x (106 + 125) = 4.97 M cycles/s of A interrupts,
 * 31 % of the CPU, and the 1 kHz tick about 6500 cycles (41 %): a quarter is left for the main
 * loop. The model's smart_velocity_limit is capped to these (docs/HARDWARE.md). */
#define SMART_FW_DECODER_MAX_COUNTS_PER_S {19099L, 19099L, 31831L, 31831L}

#endif

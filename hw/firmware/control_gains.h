/* Controller tuning per joint (neck_pan, neck_tilt, left_eye_pan, right_eye_pan), and the speed
 * caps of the interrupt-driven quadrature decoding. Tuned against the bench's motor models
 * (hw/bench/head_bench.cc) with smart_hw_steps. */
#ifndef SMART_FW_CONTROL_GAINS_H
#define SMART_FW_CONTROL_GAINS_H

/* Duty (0..799) per unit, times 256. u = KFF*v_ref + KA*a_ref + KP*e + KD*(v_ref - v) +
 * KI*sum(e), where e is in counts, velocities in counts per 1 ms tick, accelerations in counts
 * per tick^2. KFF = 256 x 800 / (the motor's no-load speed in counts per tick): 1.6 rad/s neck,
 * 2.4 rad/s eyes. */
#define SMART_FW_KFF_Q8 \
  { 8043L, 8043L, 5362L, 5362L }
#define SMART_FW_KP_Q8 \
  { 3072L, 3072L, 1024L, 1024L }
#define SMART_FW_KD_Q8 \
  { 5120L, 5120L, 2560L, 2560L }
#define SMART_FW_KI_Q8 \
  { 64L, 64L, 16L, 16L }
/* Acceleration feed-forward, duty per count/tick^2, times 256: KFF times the motor's time
 * constant in ticks. */
#define SMART_FW_KA_Q8 \
  { 241290L, 241290L, 53620L, 53620L }

/* Acceleration limit of the setpoint, counts/s^2: 12 rad/s^2 neck, 50 rad/s^2 eyes. At its cap
 * the motor's back EMF leaves it a quarter of its torque (no-load speed a third above the cap),
 * less friction and, on neck_tilt, gravity: the neck could reach 53 x 0.17 = 9 rad/s^2 there,
 * the eyes 240 x 0.22 = 53 (no-load speed / time constant x the torque left). */
#define SMART_FW_ACCEL_COUNTS_PER_S2 \
  { 190986L, 190986L, 795775L, 795775L }
/* Deceleration limit, counts/s^2: 20 rad/s^2 neck, 50 rad/s^2 eyes. Braking, the back EMF
 * helps (full reverse duty gives at least 53 and 240 rad/s^2): 20 for the neck took a 13-degree
 * tilt from 306 to 274 ms (smart_hw_steps); 100 for the eyes left them 8-11 counts past the
 * target, to settle 50-70 ms later, so they brake as they accelerate. */
#define SMART_FW_DECEL_COUNTS_PER_S2 \
  { 318310L, 318310L, 795775L, 795775L }

/* Speed caps of the interrupt-driven x2 decoding (encoders.c), from cycles measured in simavr
 * (smart_hw_steps --profile, the bench's "profile"). An A edge must be served before B's next
 * edge, one count later. The A interrupts cost 87 cycles (eyes, INT4/6) and 106/125 (neck,
 * INT0/2, which flip their edge sense; about 45 more when an edge comes during the flip and
 * they go round again). The right eye's INT6 has the lowest priority: at worst it waits for the
 * longest interrupt lock while joints are driven (the UART's RX interrupt, 63 cycles; the
 * longer locks of STOP, CALIBRATE and a restart run with the motors off), then INT0, INT2 and
 * INT4 (318), then 33 cycles to its pin read: 414 cycles, about 500 if both neck interrupts go
 * round twice. That worst case happens: at a 1.8 rad/s cap (an eye count 558 cycles, 530 at
 * the 1.9 rad/s the eyes reached) the right eye waited 502 + 33 cycles once in 300 runs of the
 * HIL reach test and lost 4 counts. At 1.5 rad/s a count lasts 670 cycles (620 at the 1.62
 * the eyes reach): 85 cycles to spare over the worst case. 2.0 rad/s (503) passed every
 * test of its session, 2.4 (419) has no margin even without the second rounds. The neck waits
 * at most 63 + 150 + 33 = 246 cycles against 838 at 1.2 rad/s: its cap is set by CPU load. All
 * four at their caps: 2 x 11937 x 87 + 9549 x (106 + 125) = 4.3 M cycles/s of A interrupts,
 * 27 % of the CPU,
 * and the 1 kHz tick about 6700 cycles (42 %): more than a quarter is left for the main loop.
 * The model's smart_velocity_limit is capped to these (docs/HARDWARE.md). */
#define SMART_FW_DECODER_MAX_COUNTS_PER_S \
  { 19099L, 19099L, 23873L, 23873L }

#endif

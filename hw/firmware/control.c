/* The 1 kHz control tick (Timer0 compare, CTC, 16 MHz / 64 / 250). It runs with interrupts
 * enabled so that encoder edges are never held back for the length of a PID pass. */
#include "control.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#include "control_gains.h"
#include "encoders.h"
#include "motors.h"
#include "smart_board.h"
#include "smart_head_constants.h"

#define TOP ((int32_t)SMART_BOARD_PWM_TOP)
#define VELOCITY_WINDOW_TICKS 10u

static const int32_t kLower[4] = SMART_HEAD_LOWER_LIMIT_COUNTS;
static const int32_t kUpper[4] = SMART_HEAD_UPPER_LIMIT_COUNTS;
static const int32_t kModelSpeed[4] = SMART_HEAD_VELOCITY_LIMIT_COUNTS_PER_S;
static const int32_t kDecoderSpeed[4] = SMART_FW_DECODER_MAX_COUNTS_PER_S;
static const int32_t kFF[4] = SMART_FW_KFF_Q8, kP[4] = SMART_FW_KP_Q8;
static const int32_t kD[4] = SMART_FW_KD_Q8, kI[4] = SMART_FW_KI_Q8;
static const int32_t kA[4] = SMART_FW_KA_Q8;
static const int32_t kAccel[4] = SMART_FW_ACCEL_COUNTS_PER_S2;
static const int32_t kDecel[4] = SMART_FW_DECEL_COUNTS_PER_S2;

/* Written by commands (main loop, interrupts off) and by the tick. */
static volatile int32_t target_[4];
static volatile uint8_t running_; /* 0: motors off until new targets */
static volatile uint16_t faults_;
static volatile uint16_t since_frame_ms_;
/* Tick-only state. */
static int32_t setpoint_q8_[4]; /* ramped setpoint, counts * 256 */
static int32_t step_q8_[4];     /* setpoint speed limit, counts * 256 per tick */
static int32_t accel_q8_[4];    /* setpoint acceleration limit, counts * 256 per tick^2 */
static int32_t decel_q8_[4];    /* setpoint deceleration limit, counts * 256 per tick^2 */
static int32_t v_ref_q8_[4];    /* setpoint velocity, counts * 256 per tick */
static int32_t integral_[4];
static int32_t previous_[4];
static int32_t window_start_[4];
static uint8_t window_ticks_;
static uint8_t in_tick_;
static volatile uint8_t ticked_;
/* Published by the tick for READ_STATE. */
static volatile uint32_t uptime_ms_;
static volatile int32_t position_[4], velocity_[4];
static volatile uint16_t tilt_adc_;

static uint8_t beyond_limits(const int32_t counts[4]) {
  uint8_t mask = 0;
  for (uint8_t j = 0; j < 4; ++j)
    if (counts[j] < kLower[j] || counts[j] > kUpper[j]) mask |= (uint8_t)_BV(j);
  return mask;
}

/* Targets and setpoints := where the joints are; integrators cleared. Interrupts off (the
 * tick's watchdog). */
static void hold_joint(uint8_t j, int32_t pos);
static void hold_here(const int32_t pos[4]) {
  for (uint8_t j = 0; j < 4; ++j) hold_joint(j, pos[j]);
}

void control_init(uint16_t initial_faults) {
  int32_t pos[4];
  encoders_read(pos);
  for (uint8_t j = 0; j < 4; ++j) {
    const int32_t speed = kModelSpeed[j] < kDecoderSpeed[j] ? kModelSpeed[j] : kDecoderSpeed[j];
    step_q8_[j] = speed * 256 / 1000;
    accel_q8_[j] = kAccel[j] * 256 / 1000000;
    decel_q8_[j] = kDecel[j] * 256 / 1000000;
    previous_[j] = window_start_[j] = pos[j];
  }
  hold_here(pos);
  running_ = 0; /* nothing moves before the host sends targets */
  faults_ = initial_faults;
  ADMUX = _BV(REFS0);                                                    /* AVCC reference, ADC0 */
  ADCSRA = _BV(ADEN) | _BV(ADSC) | _BV(ADPS2) | _BV(ADPS1) | _BV(ADPS0); /* 125 kHz */
  OCR0 = 249;
  TCCR0 = _BV(WGM01) | _BV(CS02); /* CTC, clk/64 */
  TIMSK |= _BV(OCIE0);
}

/* Commands lock one joint at a time: a lock over all four would hold the encoders' A
 * interrupts for longer than an eye count lasts at the speed cap (control_gains.h), and joints
 * may still be moving (coasting after STOP). The tick cannot be preempted by the main loop, so
 * it sees each joint either before or after its update. */
static void hold_joint(uint8_t j, int32_t pos) { /* interrupts off */
  target_[j] = pos;
  setpoint_q8_[j] = pos * 256;
  v_ref_q8_[j] = 0;
  integral_[j] = 0;
}

uint8_t control_set_targets(const int32_t targets[4]) {
  const uint8_t mask = beyond_limits(targets);
  if (mask) {
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { faults_ |= SMART_FAULT_LIMIT_REJECTED; }
    return mask;
  }
  /* Only the tick's watchdog clears running_, and this frame has just fed it. */
  const uint8_t restart = !running_;
  for (uint8_t j = 0; j < 4; ++j) {
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
      if (restart) { /* from where the joint is, not from a stale setpoint */
        setpoint_q8_[j] = position_[j] * 256;
        v_ref_q8_[j] = 0;
      }
      target_[j] = targets[j];
    }
  }
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    running_ = 1;
    faults_ &=
        (uint16_t) ~(SMART_FAULT_LIMIT_REJECTED | SMART_FAULT_WATCHDOG | SMART_FAULT_STOPPED);
  }
  return mask;
}

uint8_t control_calibrate(const int32_t counts_now[4]) {
  const uint8_t mask = beyond_limits(counts_now);
  if (mask) {
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { faults_ |= SMART_FAULT_LIMIT_REJECTED; }
    return mask;
  }
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { running_ = 0; }
  motors_off();
  for (uint8_t j = 0; j < 4; ++j) {
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
      encoders_set_joint(j, counts_now[j]);
      position_[j] = previous_[j] = window_start_[j] = counts_now[j];
      velocity_[j] = 0;
      hold_joint(j, counts_now[j]);
    }
  }
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { faults_ &= (uint16_t)~SMART_FAULT_LIMIT_REJECTED; }
  return mask;
}

void control_home(void) {
  const int32_t zero[4] = {0, 0, 0, 0};
  control_set_targets(zero);
}

void control_stop(void) {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    running_ = 0; /* from the next tick on, duty 0 */
    faults_ |= SMART_FAULT_STOPPED;
  }
  motors_off();
  int32_t pos[4];
  encoders_read(pos);
  for (uint8_t j = 0; j < 4; ++j) {
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { hold_joint(j, pos[j]); }
  }
}

void control_link_alive(void) {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { since_frame_ms_ = 0; }
}

/* One joint per interrupt lock: a long lock would delay encoder edges past a count period. */
void control_snapshot(smart_state* out) {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    out->uptime_ms = uptime_ms_;
    out->fault_flags = faults_;
    out->tilt_adc = tilt_adc_;
  }
  for (uint8_t j = 0; j < 4; ++j) {
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
      out->position[j] = position_[j];
      out->velocity[j] = velocity_[j];
      out->target[j] = target_[j];
    }
  }
}

uint8_t control_take_tick(void) {
  uint8_t t;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    t = ticked_;
    ticked_ = 0;
  }
  return t;
}

/* Trapezoidal setpoint: the velocity moves towards the speed cap (signed towards the target) by
 * at most the acceleration limit per tick, and slows down by at most the deceleration limit
 * (higher: back EMF helps a braking motor), towards 0 once the target is within braking
 * distance. Near the target, at a speed of at most 2d, a step lands on it. A
 * target moved inside the braking distance is passed and approached again from the far side,
 * within the limits: the motor could not follow a sharper stop. Returns the acceleration
 * (counts * 256 per tick^2). */
static int32_t ramp_setpoint(uint8_t j) {
  const int32_t e = target_[j] * 256 - setpoint_q8_[j];
  const int32_t up = accel_q8_[j], down = decel_q8_[j];
  int32_t v = v_ref_q8_[j];
  const int32_t v_before = v;
  int32_t want = e > 0 ? step_q8_[j] : (e < 0 ? -step_q8_[j] : 0);
  const int32_t distance = (e < 0 ? -e : e) >> 8; /* counts */
  const int32_t speed = v < 0 ? -v : v;
  /* Braking distances at the caps are under 2000 counts: farther, no test (and no overflow). */
  /* Braking from the next tick covers about (v^2 + v d) / 2d after this tick's v: brake now
   * when that would pass the target. */
  if (speed && (v > 0) == (e > 0) && distance < 4096 &&
      speed * (speed + 3 * down) >= 2 * down * distance * 256)
    want = 0;
  if (v < want) {
    const int32_t step = v < 0 ? down : up;
    v = v + step < want ? v + step : want;
  } else if (v > want) {
    const int32_t step = v > 0 ? down : up;
    v = v - step > want ? v - step : want;
  }
  /* Landing: only from a speed of at most 2d, so that it stays within the limits. */
  const int32_t reach = e < 0 ? -e : e, speed_now = v < 0 ? -v : v;
  if ((e >= 0) == (v >= 0) && speed_now >= reach && speed_now <= 2 * down) v = e;
  v_ref_q8_[j] = v;
  setpoint_q8_[j] += v;
  return v - v_before;
}

/* One joint's PID with velocity and acceleration feed-forward; returns the duty. */
static int16_t control_joint(uint8_t j, int32_t pos) {
  const int32_t a_ref_q8 = ramp_setpoint(j);
  const int32_t v_ref_q8 = v_ref_q8_[j];

  int32_t error = ((setpoint_q8_[j] + 128) >> 8) - pos;
  if (error > 20000) error = 20000;
  if (error < -20000) error = -20000;
  const int32_t velocity = pos - previous_[j];
  int32_t u_q8 = (kFF[j] * v_ref_q8 >> 8) + (kA[j] * a_ref_q8 >> 8) + kP[j] * error +
                 (kD[j] * (v_ref_q8 - velocity * 256) >> 8) + integral_[j];
  int32_t u = u_q8 >> 8;
  /* Integrate only while unsaturated (anti-windup). */
  if (u > -TOP && u < TOP) {
    integral_[j] += kI[j] * error;
    const int32_t limit = (TOP / 4) << 8;
    if (integral_[j] > limit) integral_[j] = limit;
    if (integral_[j] < -limit) integral_[j] = -limit;
  }
  if (u > TOP) u = TOP;
  if (u < -TOP) u = -TOP;
  /* Past a limit (pushed there, or calibrated wrongly) the motor may only drive back inside. */
  if ((pos > kUpper[j] && u > 0) || (pos < kLower[j] && u < 0)) {
    u = 0;
    faults_ |= SMART_FAULT_AT_LIMIT;
  }
  return (int16_t)u;
}

ISR(TIMER0_COMP_vect, ISR_NOBLOCK) {
  if (in_tick_) return; /* a tick overran: skip rather than nest */
  in_tick_ = 1;
  int32_t pos[4];
  encoders_read(pos);
  uint16_t faults = 0;
  if (encoders_take_error()) faults |= SMART_FAULT_ENCODER;

  /* Commands run in the main loop, which cannot preempt this interrupt: no locking needed for
   * the control state; only the encoder counts (changed by the edge interrupts) are copied. */
  uptime_ms_++;
  ticked_ = 1;
  if (since_frame_ms_ < 0xFFFFu) since_frame_ms_++;
  if (running_ && since_frame_ms_ > SMART_FW_LINK_TIMEOUT_MS) {
    hold_here(pos);
    running_ = 0;
    faults |= SMART_FAULT_WATCHDOG | SMART_FAULT_STOPPED;
  }
  const uint8_t running = running_;
  faults_ |= faults;

  for (uint8_t j = 0; j < 4; ++j) {
    motors_drive(j, running ? control_joint(j, pos[j]) : 0);
    previous_[j] = pos[j];
  }

  int32_t velocity[4];
  const uint8_t window_done = ++window_ticks_ >= VELOCITY_WINDOW_TICKS;
  if (window_done) {
    window_ticks_ = 0;
    for (uint8_t j = 0; j < 4; ++j) {
      velocity[j] = (pos[j] - window_start_[j]) * (1000 / VELOCITY_WINDOW_TICKS);
      window_start_[j] = pos[j];
    }
  }
  uint16_t tilt = 0;
  const uint8_t tilt_done = !(ADCSRA & _BV(ADSC));
  if (tilt_done) {
    tilt = ADC;
    ADCSRA |= _BV(ADSC);
  }
  for (uint8_t j = 0; j < 4; ++j) {
    position_[j] = pos[j];
    if (window_done) velocity_[j] = velocity[j];
  }
  if (tilt_done) tilt_adc_ = tilt;
  in_tick_ = 0;
}

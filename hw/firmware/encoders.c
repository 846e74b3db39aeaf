/* x4 quadrature decoding in the external interrupts: each edge of A or B reads both channels and
 * steps the count by the transition table. Eyes on INT4..7 (any edge), neck on INT0..3, whose
 * edge sense is flipped after every edge because the ATmega128 has no any-edge mode there. */
#include "encoders.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

/* Channel state s = A<<1 | B. Forward (positive counts): 0 -> 2 -> 3 -> 1 -> 0 (A leads B).
 * Index old<<2 | new; 2 marks a skipped state (both channels changed between two reads). */
static const int8_t kStep[16] = {0, -1, +1, 2, +1, 0, 2, -1, -1, 2, 0, +1, 2, +1, -1, 0};

static volatile int32_t counts_[4];
static uint8_t state_[4];
static volatile uint8_t error_;

static inline __attribute__((always_inline)) void step(uint8_t joint, uint8_t state) {
  const int8_t d = kStep[(uint8_t)(state_[joint] << 2) | state];
  state_[joint] = state;
  if (d == 2)
    error_ = 1;
  else
    counts_[joint] += d;
}

/* Joint j has A on bit 2j and B on bit 2j+1 of its port: PIND for the neck (j = 0, 1), PINE for
 * the eyes (j = 2, 3). */
static inline __attribute__((always_inline)) uint8_t channel_state(uint8_t pins, uint8_t joint) {
  const uint8_t shift = (uint8_t)(2u * joint);
  return (uint8_t)((((pins >> shift) & 1u) << 1) | ((pins >> (shift + 1u)) & 1u));
}

/* INT0..3: decode, then arm the edge opposite to the pin's level (ISCn1:0 = 10 falling,
 * 11 rising). Re-read after arming so an edge between the read and the arming is not lost. */
static inline __attribute__((always_inline)) void neck_edge(uint8_t joint, uint8_t pin) {
  for (;;) {
    const uint8_t pins = PIND;
    step(joint, channel_state(pins, joint));
    const uint8_t level = (uint8_t)(pins & _BV(pin));
    const uint8_t shift = (uint8_t)(2u * pin);
    EICRA = (uint8_t)((EICRA & ~(3u << shift)) | ((level ? 2u : 3u) << shift));
    EIFR = _BV(pin); /* changing the sense may set the flag */
    if ((uint8_t)(PIND & _BV(pin)) == level) break;
  }
}

ISR(INT0_vect) { neck_edge(0, 0); }
ISR(INT1_vect) { neck_edge(0, 1); }
ISR(INT2_vect) { neck_edge(1, 2); }
ISR(INT3_vect) { neck_edge(1, 3); }
ISR(INT4_vect) { step(2, channel_state(PINE, 2)); }
ISR(INT5_vect, ISR_ALIASOF(INT4_vect));
ISR(INT6_vect) { step(3, channel_state(PINE, 3)); }
ISR(INT7_vect, ISR_ALIASOF(INT6_vect));

void encoders_init(void) {
  DDRD &= (uint8_t)~0x0Fu; /* PD0..3 inputs */
  DDRE &= (uint8_t)~0xF0u; /* PE4..7 inputs */
  const uint8_t pd = PIND, pe = PINE;
  state_[0] = channel_state(pd, 0);
  state_[1] = channel_state(pd, 1);
  state_[2] = channel_state(pe, 2);
  state_[3] = channel_state(pe, 3);
  uint8_t eicra = 0;
  for (uint8_t pin = 0; pin < 4; ++pin) eicra |= (uint8_t)(((pd & _BV(pin)) ? 2u : 3u) << (2u * pin));
  EICRA = eicra;
  EICRB = 0x55u; /* ISC4..7 = 01: any edge */
  EIFR = 0xFFu;
  EIMSK = 0xFFu;
}

void encoders_read(int32_t counts[4]) {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    for (uint8_t j = 0; j < 4; ++j) counts[j] = counts_[j];
  }
}

void encoders_set(const int32_t counts[4]) {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    for (uint8_t j = 0; j < 4; ++j) counts_[j] = counts[j];
  }
}

uint8_t encoders_take_error(void) {
  uint8_t e;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    e = error_;
    error_ = 0;
  }
  return e;
}

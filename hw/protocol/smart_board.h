/* Wiring of the SMART head's ATmega128 motor controller, shared by the firmware, the simavr bench
 * (which drives the same pins) and the host (tilt sensor scale). Pins, PWM, tilt sensor. */
#ifndef SMART_BOARD_H
#define SMART_BOARD_H

/* Clock: external 16 MHz crystal. */
#define SMART_BOARD_F_CPU 16000000UL

/* Link: USART0 (PE0 RXD0, PE1 TXD0) to the ZigBee module. USART1 would collide with the
 * encoder interrupts INT2/INT3 on PD2/PD3. */

/* Motors, joint j in HeadJoint order (neck_pan, neck_tilt, left_eye_pan, right_eye_pan):
 * PWM on OC1A (PB5), OC1B (PB6), OC1C (PB7), OC3A (PE3), 20 kHz fast PWM, TOP = ICR = 799;
 * direction on PC0..PC3 (1 = positive counts). */
#define SMART_BOARD_PWM_TOP 799u
#define SMART_BOARD_DIR_PORT_LETTER 'C'

/* Quadrature encoders, channel A and B of each joint on an external interrupt pin.
 * The eyes move fastest: they get INT4..INT7 (PE4..PE7), which fire on any edge; the neck gets
 * INT0..INT3 (PD0..PD3), which on the ATmega128 only fire on one chosen edge. The firmware
 * decodes x2 (encoders.c): only A's interrupts (INT0/2/4/6) are enabled, B's pins are read. */
#define SMART_BOARD_ENCODER_PORTS "DDDDEEEE" /* A0 B0 A1 B1 A2 B2 A3 B3 */
#define SMART_BOARD_ENCODER_PINS \
  { 0, 1, 2, 3, 4, 5, 6, 7 }

/* Tilt sensor: a one-axis analog accelerometer on the head plate along the head's forward axis,
 * on ADC0 (PF0), AREF = AVCC = 5 V, 10 bits. Vout = 2.5 V + 1 V/g * a_forward, and a still head
 * pitched down by theta (positive neck_tilt) reads a_forward = -g sin(theta). */
#define SMART_BOARD_ADC_REF_MV 5000
#define SMART_BOARD_TILT_ZERO_MV 2500
#define SMART_BOARD_TILT_MV_PER_G 1000

#endif /* SMART_BOARD_H */

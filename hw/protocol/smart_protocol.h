/* SMART head link protocol, shared by the ATmega128 firmware and the host (C, no allocation):
 * frames bytes <-> messages (ping, set targets, read state, home, calibrate, stop) with CRC-16. */
#ifndef SMART_PROTOCOL_H
#define SMART_PROTOCOL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Frame on the wire (docs/PROTOCOL.md):
 *   0xA5 0x5A | LEN | TYPE | SEQ | PAYLOAD[LEN] | CRC_LO CRC_HI
 * CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final xor) over LEN..PAYLOAD.
 * Multi-byte payload fields are little-endian (both the AVR and x86 are). */
#define SMART_START0 0xA5u
#define SMART_START1 0x5Au
#define SMART_HEADER_SIZE 5u
#define SMART_CRC_SIZE 2u
#define SMART_MAX_PAYLOAD 64u
#define SMART_MAX_FRAME (SMART_HEADER_SIZE + SMART_MAX_PAYLOAD + SMART_CRC_SIZE)
#define SMART_JOINTS 4u

#define SMART_PROTOCOL_VERSION 2u      /* 2: MOVE */
#define SMART_FIRMWARE_VERSION 0x0100u /* 1.0 */

/* Requests from the host; the reply has the same SEQ and TYPE | SMART_REPLY. */
enum smart_message_type {
  SMART_MSG_PING = 0x01,        /* -> smart_pong */
  SMART_MSG_SET_TARGETS = 0x02, /* smart_targets -> smart_ack */
  SMART_MSG_READ_STATE = 0x03,  /* -> smart_state */
  SMART_MSG_HOME = 0x04,        /* -> smart_ack; targets := 0 counts */
  SMART_MSG_CALIBRATE = 0x05,   /* smart_targets (counts the joints are at now) -> smart_ack */
  SMART_MSG_STOP = 0x06,        /* -> smart_ack; targets := positions, motors off */
  SMART_MSG_MOVE = 0x07,        /* smart_targets -> smart_motion: SET_TARGETS and the state
                                 * right after, in one exchange (the per-frame command) */
  SMART_REPLY = 0x80
};

/* First byte of every reply. */
enum smart_status {
  SMART_STATUS_OK = 0,
  SMART_STATUS_BAD_LENGTH = 1,   /* payload length wrong for the request type */
  SMART_STATUS_BEYOND_LIMIT = 2, /* a joint target outside the firmware's limits: nothing done */
  SMART_STATUS_UNKNOWN_TYPE = 3
};

/* Bits of smart_state.fault_flags. */
enum smart_fault {
  SMART_FAULT_WATCHDOG = 1u << 0,       /* no valid frame for 250 ms: motors stopped */
  SMART_FAULT_LIMIT_REJECTED = 1u << 1, /* the last SET_TARGETS/CALIBRATE was refused */
  SMART_FAULT_ENCODER = 1u << 2,        /* the decoder saw it was served too late (encoders.c) */
  SMART_FAULT_AT_LIMIT = 1u << 3,       /* a joint is past a limit: drive only back inside */
  SMART_FAULT_RESET_WDT = 1u << 4,      /* the MCU was reset by its hardware watchdog */
  SMART_FAULT_STOPPED = 1u << 5         /* STOP or watchdog: motors off until new targets */
};

typedef struct {
  uint8_t type;
  uint8_t seq;
  uint8_t length;
  uint8_t payload[SMART_MAX_PAYLOAD];
} smart_frame;

typedef struct {
  uint8_t status;
  uint8_t protocol_version;
  uint16_t firmware_version;
  uint8_t joints;
  uint32_t counts_per_rev;
  uint32_t baud;
} smart_pong;
#define SMART_PONG_SIZE 13u

typedef struct {
  int32_t counts[SMART_JOINTS];
} smart_targets;
#define SMART_TARGETS_SIZE 16u

typedef struct {
  uint8_t status;
  uint8_t rejected_mask; /* bit j: joint j's value was beyond its limit */
} smart_ack;
#define SMART_ACK_SIZE 2u

typedef struct {
  uint8_t status;
  uint32_t uptime_ms;             /* firmware clock: 1 kHz control ticks since reset */
  int32_t position[SMART_JOINTS]; /* encoder counts */
  int32_t velocity[SMART_JOINTS]; /* counts per second, over the last 10 ms */
  int32_t target[SMART_JOINTS];   /* the targets being executed */
  uint16_t fault_flags;           /* smart_fault bits */
  uint16_t tilt_adc;              /* 10-bit ADC reading of the tilt sensor (smart_board.h) */
  uint16_t rx_bad_frames;         /* frames the firmware's parser dropped (wraps) */
} smart_state;
#define SMART_STATE_SIZE 59u

/* MOVE's reply: the targets' verdict and what a control frame reads of the state, sampled
 * when the targets were taken (without READ_STATE's targets and bad-frame count). */
typedef struct {
  uint8_t status;        /* as SET_TARGETS' ack: OK, or BEYOND_LIMIT (nothing done) */
  uint8_t rejected_mask; /* bit j: joint j's target was beyond its limit */
  uint32_t uptime_ms;
  int32_t position[SMART_JOINTS];
  int32_t velocity[SMART_JOINTS];
  uint16_t fault_flags;
  uint16_t tilt_adc;
} smart_motion;
#define SMART_MOTION_SIZE 42u

/* CRC-16/CCITT-FALSE; check value of "123456789" is 0x29B1. Pass 0xFFFF as crc to start. */
uint16_t smart_crc16_update(uint16_t crc, const uint8_t* data, size_t length);
uint16_t smart_crc16(const uint8_t* data, size_t length);

/* Writes a frame into out (at least SMART_HEADER_SIZE + length + SMART_CRC_SIZE bytes).
 * Returns the frame size, or 0 when length > SMART_MAX_PAYLOAD. */
size_t smart_encode_frame(uint8_t type, uint8_t seq, const uint8_t* payload, uint8_t length,
                          uint8_t* out);

/* Payload packing: each returns the payload size written. Unpacking returns 1 when the frame
 * has the right type and length for the message, else 0 (and leaves out untouched). */
uint8_t smart_pack_pong(const smart_pong* m, uint8_t* payload);
uint8_t smart_pack_targets(const smart_targets* m, uint8_t* payload);
uint8_t smart_pack_ack(const smart_ack* m, uint8_t* payload);
uint8_t smart_pack_state(const smart_state* m, uint8_t* payload);
uint8_t smart_pack_motion(const smart_motion* m, uint8_t* payload);
int smart_unpack_pong(const smart_frame* f, smart_pong* out);
int smart_unpack_targets(const smart_frame* f, smart_targets* out);
int smart_unpack_ack(const smart_frame* f, smart_ack* out);
int smart_unpack_state(const smart_frame* f, smart_state* out);
int smart_unpack_motion(const smart_frame* f, smart_motion* out);

/* Streaming parser: bytes in, whole frames out through a callback. A frame whose start bytes,
 * length or CRC are wrong is dropped and its bytes after the first start byte are scanned
 * again, so a corrupt length or a partial frame never hides the frames that follow it. */
typedef void (*smart_frame_handler)(const smart_frame* frame, void* context);

typedef struct {
  uint8_t buffer[SMART_MAX_FRAME];
  uint8_t used;
  uint32_t bytes_in;      /* every byte pushed */
  uint32_t bytes_framed;  /* bytes of valid frames */
  uint32_t bytes_dropped; /* bytes that belonged to no valid frame */
  uint32_t frames_ok;
  uint32_t frames_bad; /* candidates (start bytes seen) rejected by length or CRC */
} smart_parser;

void smart_parser_init(smart_parser* p);
void smart_parser_push(smart_parser* p, uint8_t byte, smart_frame_handler handler, void* context);
/* Bytes held for a frame not yet complete. bytes_in = bytes_framed + bytes_dropped + pending. */
uint8_t smart_parser_pending(const smart_parser* p);

#ifdef __cplusplus
}
#endif

#endif /* SMART_PROTOCOL_H */

/* SMART head link protocol: CRC-16, frame encoding, payload packing and the streaming parser
 * (see smart_protocol.h). Plain C99, no allocation, so that the ATmega128 runs the same code. */
#include "smart_protocol.h"

#include <string.h>

/* Bitwise CRC: 2 KiB of flash saved on the AVR against a table; frames are short. */
uint16_t smart_crc16_update(uint16_t crc, const uint8_t* data, size_t length) {
  for (size_t i = 0; i < length; ++i) {
    crc ^= (uint16_t)((uint16_t)data[i] << 8);
    for (uint8_t bit = 0; bit < 8; ++bit)
      crc = (crc & 0x8000u) ? (uint16_t)((crc << 1) ^ 0x1021u) : (uint16_t)(crc << 1);
  }
  return crc;
}

uint16_t smart_crc16(const uint8_t* data, size_t length) {
  return smart_crc16_update(0xFFFFu, data, length);
}

size_t smart_encode_frame(uint8_t type, uint8_t seq, const uint8_t* payload, uint8_t length,
                          uint8_t* out) {
  if (length > SMART_MAX_PAYLOAD) return 0;
  out[0] = SMART_START0;
  out[1] = SMART_START1;
  out[2] = length;
  out[3] = type;
  out[4] = seq;
  if (length) memcpy(out + SMART_HEADER_SIZE, payload, length);
  const uint16_t crc = smart_crc16(out + 2, 3u + length);
  out[SMART_HEADER_SIZE + length] = (uint8_t)(crc & 0xFFu);
  out[SMART_HEADER_SIZE + length + 1] = (uint8_t)(crc >> 8);
  return SMART_HEADER_SIZE + length + SMART_CRC_SIZE;
}

/* Little-endian field access, byte by byte so that alignment and host order never matter. */
static uint8_t* put_u16(uint8_t* p, uint16_t v) {
  p[0] = (uint8_t)v;
  p[1] = (uint8_t)(v >> 8);
  return p + 2;
}
static uint8_t* put_u32(uint8_t* p, uint32_t v) {
  p[0] = (uint8_t)v;
  p[1] = (uint8_t)(v >> 8);
  p[2] = (uint8_t)(v >> 16);
  p[3] = (uint8_t)(v >> 24);
  return p + 4;
}
static uint16_t get_u16(const uint8_t* p) { return (uint16_t)(p[0] | ((uint16_t)p[1] << 8)); }
static uint32_t get_u32(const uint8_t* p) {
  return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

uint8_t smart_pack_pong(const smart_pong* m, uint8_t* payload) {
  uint8_t* p = payload;
  *p++ = m->status;
  *p++ = m->protocol_version;
  p = put_u16(p, m->firmware_version);
  *p++ = m->joints;
  p = put_u32(p, m->counts_per_rev);
  p = put_u32(p, m->baud);
  return (uint8_t)(p - payload);
}

uint8_t smart_pack_targets(const smart_targets* m, uint8_t* payload) {
  uint8_t* p = payload;
  for (uint8_t j = 0; j < SMART_JOINTS; ++j) p = put_u32(p, (uint32_t)m->counts[j]);
  return (uint8_t)(p - payload);
}

uint8_t smart_pack_ack(const smart_ack* m, uint8_t* payload) {
  payload[0] = m->status;
  payload[1] = m->rejected_mask;
  return SMART_ACK_SIZE;
}

uint8_t smart_pack_state(const smart_state* m, uint8_t* payload) {
  uint8_t* p = payload;
  *p++ = m->status;
  p = put_u32(p, m->uptime_ms);
  for (uint8_t j = 0; j < SMART_JOINTS; ++j) p = put_u32(p, (uint32_t)m->position[j]);
  for (uint8_t j = 0; j < SMART_JOINTS; ++j) p = put_u32(p, (uint32_t)m->velocity[j]);
  for (uint8_t j = 0; j < SMART_JOINTS; ++j) p = put_u32(p, (uint32_t)m->target[j]);
  p = put_u16(p, m->fault_flags);
  p = put_u16(p, m->tilt_adc);
  p = put_u16(p, m->rx_bad_frames);
  return (uint8_t)(p - payload);
}

uint8_t smart_pack_motion(const smart_motion* m, uint8_t* payload) {
  uint8_t* p = payload;
  *p++ = m->status;
  *p++ = m->rejected_mask;
  p = put_u32(p, m->uptime_ms);
  for (uint8_t j = 0; j < SMART_JOINTS; ++j) p = put_u32(p, (uint32_t)m->position[j]);
  for (uint8_t j = 0; j < SMART_JOINTS; ++j) p = put_u32(p, (uint32_t)m->velocity[j]);
  p = put_u16(p, m->fault_flags);
  p = put_u16(p, m->tilt_adc);
  return (uint8_t)(p - payload);
}

int smart_unpack_pong(const smart_frame* f, smart_pong* out) {
  if (f->type != (SMART_MSG_PING | SMART_REPLY) || f->length != SMART_PONG_SIZE) return 0;
  const uint8_t* p = f->payload;
  out->status = p[0];
  out->protocol_version = p[1];
  out->firmware_version = get_u16(p + 2);
  out->joints = p[4];
  out->counts_per_rev = get_u32(p + 5);
  out->baud = get_u32(p + 9);
  return 1;
}

/* Targets travel in SET_TARGETS, CALIBRATE and MOVE requests. */
int smart_unpack_targets(const smart_frame* f, smart_targets* out) {
  if ((f->type != SMART_MSG_SET_TARGETS && f->type != SMART_MSG_CALIBRATE &&
       f->type != SMART_MSG_MOVE) ||
      f->length != SMART_TARGETS_SIZE)
    return 0;
  for (uint8_t j = 0; j < SMART_JOINTS; ++j) out->counts[j] = (int32_t)get_u32(f->payload + 4 * j);
  return 1;
}

/* An ack answers SET_TARGETS, HOME, CALIBRATE and STOP; a short reply carries only a status. */
int smart_unpack_ack(const smart_frame* f, smart_ack* out) {
  if (!(f->type & SMART_REPLY) || f->length < 1 || f->length > SMART_ACK_SIZE) return 0;
  out->status = f->payload[0];
  out->rejected_mask = f->length == SMART_ACK_SIZE ? f->payload[1] : 0;
  return 1;
}

int smart_unpack_state(const smart_frame* f, smart_state* out) {
  if (f->type != (SMART_MSG_READ_STATE | SMART_REPLY) || f->length != SMART_STATE_SIZE) return 0;
  const uint8_t* p = f->payload;
  out->status = *p++;
  out->uptime_ms = get_u32(p);
  p += 4;
  for (uint8_t j = 0; j < SMART_JOINTS; ++j, p += 4) out->position[j] = (int32_t)get_u32(p);
  for (uint8_t j = 0; j < SMART_JOINTS; ++j, p += 4) out->velocity[j] = (int32_t)get_u32(p);
  for (uint8_t j = 0; j < SMART_JOINTS; ++j, p += 4) out->target[j] = (int32_t)get_u32(p);
  out->fault_flags = get_u16(p);
  out->tilt_adc = get_u16(p + 2);
  out->rx_bad_frames = get_u16(p + 4);
  return 1;
}

int smart_unpack_motion(const smart_frame* f, smart_motion* out) {
  if (f->type != (SMART_MSG_MOVE | SMART_REPLY) || f->length != SMART_MOTION_SIZE) return 0;
  const uint8_t* p = f->payload;
  out->status = p[0];
  out->rejected_mask = p[1];
  p += 2;
  out->uptime_ms = get_u32(p);
  p += 4;
  for (uint8_t j = 0; j < SMART_JOINTS; ++j, p += 4) out->position[j] = (int32_t)get_u32(p);
  for (uint8_t j = 0; j < SMART_JOINTS; ++j, p += 4) out->velocity[j] = (int32_t)get_u32(p);
  out->fault_flags = get_u16(p);
  out->tilt_adc = get_u16(p + 2);
  return 1;
}

void smart_parser_init(smart_parser* p) { memset(p, 0, sizeof *p); }

uint8_t smart_parser_pending(const smart_parser* p) { return p->used; }

enum candidate { NEED_MORE, COMPLETE, BAD };

/* Judges the bytes held so far as the start of a frame. */
static enum candidate judge(const smart_parser* p, uint8_t* frame_size) {
  const uint8_t* b = p->buffer;
  const uint8_t n = p->used;
  if (n >= 1 && b[0] != SMART_START0) return BAD;
  if (n >= 2 && b[1] != SMART_START1) return BAD;
  if (n >= 3 && b[2] > SMART_MAX_PAYLOAD) return BAD;
  if (n < SMART_HEADER_SIZE) return NEED_MORE;
  const uint8_t size = (uint8_t)(SMART_HEADER_SIZE + b[2] + SMART_CRC_SIZE);
  if (n < size) return NEED_MORE;
  const uint16_t crc = smart_crc16(b + 2, 3u + b[2]);
  if (b[size - 2] != (uint8_t)(crc & 0xFFu) || b[size - 1] != (uint8_t)(crc >> 8)) return BAD;
  *frame_size = size;
  return COMPLETE;
}

/* Removes count bytes from the front of the buffer. */
static void consume(smart_parser* p, uint8_t count) {
  memmove(p->buffer, p->buffer + count, (size_t)(p->used - count));
  p->used = (uint8_t)(p->used - count);
}

void smart_parser_push(smart_parser* p, uint8_t byte, smart_frame_handler handler, void* context) {
  p->bytes_in++;
  p->buffer[p->used++] = byte;
  /* A rejected candidate leaves bytes that may hold the real frames: judge them again. */
  while (p->used > 0) {
    uint8_t size = 0;
    const enum candidate verdict = judge(p, &size);
    if (verdict == NEED_MORE) return;
    if (verdict == COMPLETE) {
      smart_frame frame;
      frame.length = p->buffer[2];
      frame.type = p->buffer[3];
      frame.seq = p->buffer[4];
      memcpy(frame.payload, p->buffer + SMART_HEADER_SIZE, frame.length);
      p->frames_ok++;
      p->bytes_framed += size;
      consume(p, size);
      if (handler) handler(&frame, context);
      continue;
    }
    /* Only a real candidate (both start bytes) counts as a bad frame; noise is dropped bytes. */
    if (p->used >= 2 && p->buffer[0] == SMART_START0 && p->buffer[1] == SMART_START1)
      p->frames_bad++;
    uint8_t skip = 1;
    while (skip < p->used && p->buffer[skip] != SMART_START0) ++skip;
    p->bytes_dropped += skip;
    consume(p, skip);
  }
}

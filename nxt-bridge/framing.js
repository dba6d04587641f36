'use strict';
// Bluetooth framing (§1.1): every telegram, both ways, is preceded by its length as u16 LE.
// USB (§1.2) carries unframed telegrams, one per bulk transfer. Pure code, no I/O.

const MAX_FRAME = 60000; // MAX_BT_MSG_SIZE: nothing longer is a telegram

/** `LL HH telegram...` as one buffer (write it with one write, §9.1). */
function frame(telegram) {
  if (telegram.length > MAX_FRAME) throw new RangeError(`telegram of ${telegram.length} bytes exceeds ${MAX_FRAME}`);
  const out = new Uint8Array(telegram.length + 2);
  out[0] = telegram.length & 0xff;
  out[1] = telegram.length >> 8;
  out.set(telegram, 2);
  return out;
}

/**
 * Reassembles telegrams from a byte stream that arrives in arbitrary chunks.
 * push(chunk) returns the complete telegrams found; zero-length frames are skipped (§1.1).
 */
function createDeframer() {
  let pending = new Uint8Array(0);
  return {
    push(chunk) {
      const joined = new Uint8Array(pending.length + chunk.length);
      joined.set(pending);
      joined.set(chunk, pending.length);
      const telegrams = [];
      let offset = 0;
      while (joined.length - offset >= 2) {
        const length = joined[offset] | (joined[offset + 1] << 8);
        if (joined.length - offset - 2 < length) break;
        if (length > 0) telegrams.push(joined.slice(offset + 2, offset + 2 + length));
        offset += 2 + length;
      }
      pending = joined.slice(offset);
      return telegrams;
    },
    /** Bytes of an incomplete frame still waiting for the rest. */
    get buffered() {
      return pending.length;
    },
    reset() {
      pending = new Uint8Array(0);
    },
  };
}

/** USB framing: a telegram is its own transfer, at most 64 bytes (§1.2). */
const USB_MAX_TRANSFER = 64;
function usbTransfer(telegram) {
  if (telegram.length > USB_MAX_TRANSFER) {
    throw new RangeError(`USB telegrams are at most ${USB_MAX_TRANSFER} bytes, got ${telegram.length}`);
  }
  return Uint8Array.from(telegram);
}

module.exports = { frame, createDeframer, usbTransfer, USB_MAX_TRANSFER, MAX_FRAME };

'use strict';
// Hex strings as in the protocol spec ("0C 00 80 04 ...") to bytes and back.
function bytes(text) {
  const clean = text.trim();
  return clean ? Uint8Array.from(clean.split(/\s+/).map((h) => parseInt(h, 16))) : new Uint8Array(0);
}
function hex(data) {
  return Array.from(data, (b) => b.toString(16).toUpperCase().padStart(2, '0')).join(' ');
}
module.exports = { bytes, hex };

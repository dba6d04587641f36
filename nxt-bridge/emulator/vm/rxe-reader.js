'use strict';
// Reads an NXT executable (.rxe) in the stock firmware's format (c_cmd.c cCmdReadFileHeader and
// cCmdActivateProgram): a 16-byte header with the version, eleven 16-bit counts, the dataspace
// table of contents (DSTOC), the dataspace defaults (static, then the dynamic part: the dope
// vectors and the initial array contents), the clump records with their dependent lists, and the
// code space. Every field is checked; a bad file gets an RxeError naming what is wrong.
const { Type, TYPE_SIZE } = require('./constants');

const FORMAT = 'MindstormsNXT';
const HEADER_BYTES = 16;
const OLDEST_VERSION = 0x0004; // VM_OLDEST_COMPATIBLE_VERSION
const FIRMWARE_MAJOR = 1; // 1.29
const DEFAULT_DEFAULT = 1; // DSTOC flag: no default in the file, the entry starts at zero
const CLUMP_RECORD_BYTES = 4;
const MAX_CLUMPS = 0xff;

class RxeError extends Error {
  constructor(message) {
    super(message);
    this.name = 'RxeError';
    this.userFacing = true;
  }
}

const even = (offset) => offset + (offset % 2);

function header(bytes, view) {
  if (bytes.length < HEADER_BYTES + 22) throw new RxeError(`not an NXT executable: ${bytes.length} bytes is shorter than the header`);
  const format = String.fromCharCode(...bytes.subarray(0, FORMAT.length));
  if (format !== FORMAT || bytes[FORMAT.length] !== 0) throw new RxeError(`not an NXT executable: the file does not start with "${FORMAT}"`);
  const major = bytes[14];
  const minor = bytes[15];
  if (major < OLDEST_VERSION >> 8 || minor < (OLDEST_VERSION & 0xff) || major > FIRMWARE_MAJOR) {
    throw new RxeError(`executable format version ${major}.${minor} is not one firmware 1.29 runs (4 to ${FIRMWARE_MAJOR}.x)`);
  }
  const u16 = (i) => view.getUint16(HEADER_BYTES + 2 * i, true);
  return {
    version: { major, minor },
    dsCount: u16(0), dsSize: u16(1), dsStaticSize: u16(2), defaultsSize: u16(3), dynamicDefaults: u16(4),
    dynamicDefaultsSize: u16(5), memHead: u16(6), memTail: u16(7), dopeVectorOffset: u16(8), clumpCount: u16(9),
    codeWords: u16(10),
  };
}

/** @returns {{version, toc, dsSize, dsStaticSize, image: Uint8Array, dopeVectorOffset, clumps, code: Int16Array}} */
function readRxe(data) {
  const bytes = data instanceof Uint8Array ? data : Uint8Array.from(data);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const h = header(bytes, view);
  if (h.clumpCount === 0 || h.clumpCount >= MAX_CLUMPS) throw new RxeError(`bad clump count ${h.clumpCount} (1 to ${MAX_CLUMPS - 1})`);
  if (h.codeWords === 0) throw new RxeError('the executable has no code');
  let at = even(HEADER_BYTES + 22);
  const tocAt = at;
  at += 4 * h.dsCount;
  const defaultsAt = even(at);
  at = defaultsAt + h.defaultsSize;
  const clumpsAt = even(at);
  at = clumpsAt + CLUMP_RECORD_BYTES * h.clumpCount;
  if (at > bytes.length) throw new RxeError('the file ends inside its clump records');
  const clumps = [];
  for (let i = 0; i < h.clumpCount; i++) {
    const r = clumpsAt + CLUMP_RECORD_BYTES * i;
    clumps.push({ fireCount: bytes[r], dependentCount: bytes[r + 1], codeStart: view.getUint16(r + 2, true) });
  }
  for (const clump of clumps) {
    clump.dependents = Array.from(bytes.subarray(at, at + clump.dependentCount));
    at += clump.dependentCount;
  }
  const codeAt = even(at);
  if (codeAt !== bytes.length - 2 * h.codeWords) {
    throw new RxeError(`the file is ${bytes.length} bytes but its header describes ${codeAt + 2 * h.codeWords}`);
  }
  const code = new Int16Array(h.codeWords);
  for (let i = 0; i < h.codeWords; i++) code[i] = view.getInt16(codeAt + 2 * i, true);
  clumps.forEach((clump, i) => {
    clump.codeEnd = i + 1 < clumps.length ? clumps[i + 1].codeStart : h.codeWords; // exclusive
    if (clump.codeStart >= clump.codeEnd) throw new RxeError(`clump ${i} has no code`);
    for (const d of clump.dependents) if (d >= clumps.length) throw new RxeError(`clump ${i} names a dependent ${d} that does not exist`);
  });
  const toc = [];
  for (let i = 0; i < h.dsCount; i++) {
    const e = tocAt + 4 * i;
    const type = bytes[e];
    if (type > Type.FLOAT) throw new RxeError(`dataspace entry ${i} has an unknown type code ${type}`);
    toc.push({ type, flags: bytes[e + 1], offset: view.getUint16(e + 2, true) });
  }
  const image = dataspaceImage(h, toc, bytes.subarray(defaultsAt, defaultsAt + h.defaultsSize));
  return {
    version: h.version, toc, dsSize: h.dsSize, dsStaticSize: h.dsStaticSize, image,
    dopeVectorOffset: h.dopeVectorOffset, clumps, code,
  };
}

/** The next top-level entry after `id` (an array spans its element type, a cluster its members). */
function nextEntry(toc, id) {
  const type = toc[id].type;
  let next = id + 1;
  if (type === Type.ARRAY) next = nextEntry(toc, next);
  else if (type === Type.CLUSTER) for (let i = 0; i < toc[id].offset; i++) next = nextEntry(toc, next);
  return next;
}

// The dataspace as activation leaves it: static entries from the defaults stream in DSTOC order
// (cCmdInflateDSDefaults), then the dynamic defaults copied behind the static part.
function dataspaceImage(h, toc, defaults) {
  const image = new Uint8Array(h.dsSize);
  let read = 0;
  const inflate = (id) => {
    const entry = toc[id];
    if (entry.type === Type.CLUSTER) {
      let member = id + 1;
      for (let i = 0; i < entry.offset; i++) {
        inflate(member);
        member = nextEntry(toc, member);
      }
      return;
    }
    const size = TYPE_SIZE[entry.type];
    if (entry.offset + size > h.dsStaticSize) throw new RxeError(`dataspace entry ${id} lies outside the static dataspace`);
    if (entry.flags & DEFAULT_DEFAULT) return; // already zero
    image.set(defaults.subarray(read, read + size), entry.offset);
    read += size;
  };
  for (let id = 0; id < toc.length; id = nextEntry(toc, id)) inflate(id);
  if (read !== h.dynamicDefaults || read + h.dynamicDefaultsSize !== h.defaultsSize) {
    throw new RxeError(`the dataspace defaults do not add up (${read} static bytes read, ${h.dynamicDefaults} declared)`);
  }
  if (h.dsStaticSize + h.dynamicDefaultsSize > h.dsSize) throw new RxeError('the dynamic defaults do not fit the dataspace');
  image.set(defaults.subarray(read, read + h.dynamicDefaultsSize), h.dsStaticSize);
  return image;
}

module.exports = { readRxe, nextEntry, RxeError };

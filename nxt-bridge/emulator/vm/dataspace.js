'use strict';
// The running program's dataspace, laid out as the firmware lays it out (c_cmd.c): one byte pool
// whose static part holds every scalar at its DSTOC offset, and whose dynamic part holds arrays,
// each described by a dope vector (offset, element size, count). An array's slot in the static
// part (or inside an array element) holds its 16-bit dope-vector index. Values are read and
// written with the firmware's conversions: integers as 32-bit words (cCmdGetVal/cCmdSetVal, a
// float read as an integer rounds half away from zero) and floats in single precision
// (cCmdGetValFlt/cCmdSetValFlt, a float stored into an integer truncates).
const { Type, TYPE_SIZE, LAST_INT_SCALAR, Status } = require('./constants');
const { nextEntry } = require('./rxe-reader');

const POOL_LIMIT = 32768; // POOL_MAX_SIZE: the firmware's whole memory pool
const DOPE_VECTOR_BYTES = 10;
const ALIGN = 4;

class VmFault extends Error {
  constructor(status, message) {
    super(message);
    this.name = 'VmFault';
    this.status = status;
  }
}

const align = (n) => (n % ALIGN ? n + ALIGN - (n % ALIGN) : n);

function createDataspace(program) {
  const { toc } = program;
  let pool = new Uint8Array(Math.max(align(program.dsSize), ALIGN));
  pool.set(program.image);
  let view = new DataView(pool.buffer);
  let end = align(program.dsSize); // the first free byte of the dynamic part
  const dopeVectors = readDopeVectors(view, program.dopeVectorOffset);

  const type = (id) => {
    const entry = toc[id];
    if (!entry) throw new VmFault(Status.ERR_ARG, `dataspace entry ${id} does not exist (the program has ${toc.length})`);
    return entry.type;
  };

  function ensure(bytes) {
    if (end + bytes <= pool.length) return;
    if (end + bytes > POOL_LIMIT) compact();
    if (end + bytes > POOL_LIMIT) throw new VmFault(Status.ERR_MEM, `out of memory: the program needs more than the brick's ${POOL_LIMIT}-byte pool`);
    const grown = new Uint8Array(Math.min(POOL_LIMIT, Math.max(align(end + bytes), 2 * pool.length)));
    grown.set(pool);
    pool = grown;
    view = new DataView(pool.buffer);
  }

  // Moves every live array to the front of the dynamic part (cCmdDSCompact's job).
  function compact() {
    const live = dopeVectors.filter((dv, i) => i > 0 && dv && dv.capacity > 0);
    const copies = live.map((dv) => pool.slice(dv.offset, dv.offset + dv.count * dv.elemSize));
    end = align(program.dsStaticSize);
    live.forEach((dv, i) => {
      dv.offset = end;
      dv.capacity = dv.count * dv.elemSize;
      pool.set(copies[i], end);
      end = align(end + dv.capacity);
    });
  }

  // ---- scalars

  function readRaw(t, at) {
    switch (t) {
      case Type.UBYTE: return view.getUint8(at);
      case Type.SBYTE: return view.getInt8(at);
      case Type.UWORD: return view.getUint16(at, true);
      case Type.SWORD: return view.getInt16(at, true);
      case Type.ULONG: return view.getUint32(at, true);
      case Type.SLONG: return view.getInt32(at, true);
      case Type.FLOAT: return view.getFloat32(at, true);
      case Type.MUTEX: return view.getUint32(at, true);
      default: throw new VmFault(Status.ERR_ARG, `a ${typeName(t)} is not a scalar`);
    }
  }

  /** cCmdGetVal: the value as a 32-bit word (a JS number 0..2^32-1, signed types sign-extended). */
  function getInt(id, offset = 0) {
    const t = type(id);
    const v = readRaw(t, toc[id].offset + offset);
    if (t === Type.FLOAT) return (v >= 0 ? Math.trunc(v + 0.5) : Math.trunc(v - 0.5)) >>> 0;
    return v >>> 0;
  }

  /** cCmdGetValFlt: the value as a number (single precision for floats). */
  function getFloat(id, offset = 0) {
    return readRaw(type(id), toc[id].offset + offset);
  }

  /** cCmdSetVal: a 32-bit word stored into the entry's type (truncating). */
  function setInt(id, offset, word) {
    const t = type(id);
    const at = toc[id].offset + offset;
    switch (t) {
      case Type.UBYTE: case Type.SBYTE: view.setUint8(at, word & 0xff); break;
      case Type.UWORD: case Type.SWORD: view.setUint16(at, word & 0xffff, true); break;
      case Type.ULONG: case Type.SLONG: case Type.MUTEX: view.setUint32(at, word >>> 0, true); break;
      case Type.FLOAT: view.setFloat32(at, word | 0, true); break; // the firmware leaves this undefined
      default: throw new VmFault(Status.ERR_ARG, `cannot store a number into a ${typeName(t)} (entry ${id})`);
    }
  }

  /** cCmdSetValFlt: a number stored into the entry's type (C conversion: truncation toward zero). */
  function setFloat(id, offset, value) {
    const t = type(id);
    const at = toc[id].offset + offset;
    if (t === Type.FLOAT) {
      view.setFloat32(at, value, true);
      return;
    }
    const whole = Number.isFinite(value) ? Math.trunc(value) : 0;
    if (t <= LAST_INT_SCALAR && t !== Type.VOID) setInt(id, offset, whole >>> 0);
    else throw new VmFault(Status.ERR_ARG, `cannot store a number into a ${typeName(t)} (entry ${id})`);
  }

  // ---- arrays

  function dopeVectorOf(id, offset = 0) {
    if (type(id) !== Type.ARRAY) throw new VmFault(Status.ERR_ARG, `dataspace entry ${id} is a ${typeName(type(id))}, not an array`);
    const index = view.getUint16(toc[id].offset + offset, true);
    const dv = dopeVectors[index];
    if (!dv || index === 0) throw new VmFault(Status.ERR_BAD_PTR, `array entry ${id} points at dope vector ${index}, which does not exist`);
    return dv;
  }

  /** Resizes the array at (id, offset) to count elements, keeping its contents (cCmdDSArrayAlloc). */
  function resize(id, offset, count) {
    const dv = dopeVectorOf(id, offset);
    resizeVector(dv, id + 1, count);
    return dv;
  }

  function resizeVector(dv, elementId, count) {
    const old = dv.count;
    if (count === old) return;
    const bytes = count * dv.elemSize;
    if (bytes > dv.capacity) {
      ensure(bytes);
      pool.copyWithin(end, dv.offset, dv.offset + old * dv.elemSize);
      dv.offset = end;
      dv.capacity = bytes;
      end = align(end + bytes);
    }
    if (count > old) pool.fill(0, dv.offset + old * dv.elemSize, dv.offset + bytes);
    dv.count = count;
    if (isAggregate(type(elementId))) {
      for (let i = old; i < count; i++) allocateNested(elementId, dv.offset + i * dv.elemSize);
    }
  }

  // Every array inside a new element gets its own empty dope vector (cCmdAllocSubArrayDopeVectors).
  function allocateNested(id, offset) {
    const t = type(id);
    if (t === Type.ARRAY) {
      const index = dopeVectors.length;
      dopeVectors.push({ offset: end, elemSize: elementSize(id), count: 0, capacity: 0 });
      view.setUint16(toc[id].offset + offset, index, true);
    } else if (t === Type.CLUSTER) {
      let member = id + 1;
      for (let i = 0; i < toc[id].offset; i++) {
        allocateNested(member, offset);
        member = nextEntry(toc, member);
      }
    }
  }

  /** cCmdCalcArrayElemSize: an element's bytes, members aligned to their size. */
  function elementSize(arrayId) {
    let size = 0;
    let alignment = 0;
    let remaining = 1;
    for (let id = arrayId + 1; remaining > 0; id++) {
      remaining -= 1;
      const t = type(id);
      if (t === Type.CLUSTER) {
        remaining += toc[id].offset;
        continue;
      }
      const s = TYPE_SIZE[t];
      if (s > 0 && size % s) size += s - (size % s);
      size += s;
      alignment = Math.max(alignment, s);
      if (t === Type.ARRAY) id = nextEntry(toc, id) - 1; // an array's element type belongs to it
    }
    if (alignment > 0 && size % alignment) size += alignment - (size % alignment);
    return size;
  }

  const count = (id, offset = 0) => dopeVectorOf(id, offset).count;
  const elementOffset = (dv, i) => dv.offset + i * dv.elemSize;

  /** The bytes of a byte array (a string keeps its NUL). */
  function bytesOf(id, offset = 0) {
    const dv = dopeVectorOf(id, offset);
    return pool.slice(dv.offset, dv.offset + dv.count * dv.elemSize);
  }

  /** Replaces a byte array's contents. */
  function setBytes(id, offset, data) {
    const dv = resize(id, offset, data.length);
    pool.set(data, dv.offset);
  }

  function copyWithinPool(to, from, length) {
    pool.copyWithin(to, from, from + length);
  }

  return {
    toc, type, getInt, getFloat, setInt, setFloat,
    dopeVectorOf, resize, count, elementOffset, bytesOf, setBytes, copyWithinPool,
  };
}

function readDopeVectors(view, at) {
  const count = view.getUint16(at + 4, true);
  const vectors = [];
  for (let i = 0; i < count; i++) {
    const p = at + i * DOPE_VECTOR_BYTES;
    const elemSize = view.getUint16(p + 2, true);
    const n = view.getUint16(p + 4, true);
    vectors.push({ offset: view.getUint16(p, true), elemSize, count: n, capacity: n * elemSize });
  }
  return vectors;
}

const isAggregate = (t) => t === Type.ARRAY || t === Type.CLUSTER;
const TYPE_NAMES = ['void', 'ubyte', 'sbyte', 'uword', 'sword', 'ulong', 'slong', 'array', 'cluster', 'mutex', 'float'];
const typeName = (t) => TYPE_NAMES[t] || `type ${t}`;

module.exports = { createDataspace, VmFault, isAggregate };

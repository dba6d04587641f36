'use strict';
// Shared pieces of the fuzz targets: a seeded random source per input, and mutations of text,
// bytes and JSON values that reach the odd corners (huge and tiny numbers, wrong types, control
// and bidi characters, deep nesting, truncation).

/** mulberry32 over a seed: floats in [0, 1). */
function createRandom(seed) {
  let state = seed >>> 0;
  const next = () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  next.int = (n) => Math.floor(next() * n);
  next.pick = (list) => list[next.int(list.length)];
  next.chance = (p) => next() < p;
  return next;
}

const ODD_STRINGS = ['', ' ', '\u0000', '\u001b[31m', '\u202e', 'İ', '—', '_', '::', 'x'.repeat(300), '💥', '\ud800', '<', '>', '|', "'", '"', '\\', '\n', '#', 'GE_RANGE:3', 'ROBOT::', '__proto__', 'constructor', 'NaN'];
const ODD_NUMBERS = [0, -0, 1, -1, 0.5, 1e-6, 1e-300, 255, 256, 1000, 1001, 65535, 65536, 2147483647, 2 ** 53, 1e7, 1e9, 1e300, -1e300, 3.5];

function oddValue(random, depth = 0) {
  const r = random.int(depth > 2 ? 5 : 8);
  if (r === 0) return random.pick(ODD_NUMBERS);
  if (r === 1) return random.pick(ODD_STRINGS);
  if (r === 2) return random.pick([true, false, null]);
  if (r === 3) return random.int(400) - 100;
  if (r === 4) return random.pick(['red', 'green', '#ff0000', 'gray', 'mauve', 'A', 'B', 'Z', 'S1', 'S4', 'rect', 'polygon', 'grid', 'continuous']);
  if (r === 5) return Array.from({ length: random.int(4) }, () => oddValue(random, depth + 1));
  if (r === 6) return { [random.pick(['x', 'y', 'w', 'h', 'shape', 'colour', 'points', 'name'])]: oddValue(random, depth + 1) };
  return random.int(2) ? [random.int(300), random.int(300)] : String(random.int(10));
}

/** A copy of a JSON value with a few fields replaced, removed or added at random depths. */
function mutateJson(value, random, edits = 1 + random.int(3)) {
  const copy = JSON.parse(JSON.stringify(value));
  for (let e = 0; e < edits; e++) {
    let node = copy;
    for (let depth = 0; depth < 6; depth++) {
      const keys = node && typeof node === 'object' ? Object.keys(node) : [];
      if (!keys.length) break;
      const key = random.pick(keys);
      const child = node[key];
      if (child && typeof child === 'object' && random.chance(0.6)) { node = child; continue; }
      const action = random.int(10);
      if (action === 0 && !Array.isArray(node)) delete node[key];
      else if (action === 1 && Array.isArray(node)) node.push(...Array.from({ length: random.pick([1, 10, 300]) }, () => JSON.parse(JSON.stringify(node[0] === undefined ? 0 : node[0]))));
      else if (action === 2 && !Array.isArray(node)) node[random.pick(ODD_STRINGS)] = oddValue(random);
      else node[key] = oddValue(random);
      break;
    }
  }
  return copy;
}

/** Text with a few characters inserted, removed, duplicated or truncated. */
function mutateText(text, random, edits = random.int(4)) {
  let out = text;
  for (let e = 0; e < edits; e++) {
    const at = random.int(out.length + 1);
    const action = random.int(6);
    if (action === 0) out = out.slice(0, at) + random.pick(ODD_STRINGS) + out.slice(at);
    else if (action === 1) out = out.slice(0, at) + out.slice(at + 1 + random.int(5));
    else if (action === 2) out = out.slice(0, at);
    else if (action === 3) out = out.slice(0, at) + out.slice(at, at + 20).repeat(random.chance(0.05) ? 200 : random.pick([2, 10])) + out.slice(at);
    else if (action === 4) out = out.slice(0, at) + String.fromCharCode(random.int(0x3000)) + out.slice(at);
    else out = out.slice(0, at) + random.pick(['[', ']', '(', ')', '{', '}', ',', ':', '"', '0', '-', '9e999']) + out.slice(at);
  }
  return out;
}

/** Bytes 0..255 of a given length. */
function randomBytes(random, length) {
  return Uint8Array.from({ length }, () => random.int(256));
}

/** The error is one the reader means (a message for the user), not a crash. */
const isUserFacing = (err) => Boolean(err && err.userFacing);

module.exports = { createRandom, mutateJson, mutateText, randomBytes, oddValue, isUserFacing, ODD_STRINGS, ODD_NUMBERS };

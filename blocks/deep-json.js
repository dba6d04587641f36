'use strict';
// JSON.stringify without recursion. Blockly's workspace JSON nests one level per statement in
// a stack (`next: {block: ...}`), so a program of a few thousand statements in a row overflows
// V8's recursive JSON.stringify. Same output as JSON.stringify(value, null, indent) for plain
// data (objects, arrays, strings, finite numbers, booleans, null; undefined members skipped).

function scalar(value) {
  if (value === null || typeof value === 'number' || typeof value === 'boolean' || typeof value === 'string') return JSON.stringify(value);
  return undefined;
}

/**
 * @param {*} value plain data
 * @param {number} [indent] spaces per level (0: one line)
 */
function stringifyDeep(value, indent = 0) {
  const pad = (depth) => (indent ? `\n${' '.repeat(indent * depth)}` : '');
  const colon = indent ? ': ' : ':';
  const parts = [];
  // Each frame is a container being written: its entries and how far it has got.
  const stack = [];
  const open = (v, depth) => {
    const text = scalar(v);
    if (text !== undefined) { parts.push(text); return; }
    const isArray = Array.isArray(v);
    const entries = isArray ? v.map((item, i) => [i, item]) : Object.entries(v).filter(([, item]) => item !== undefined && typeof item !== 'function');
    if (entries.length === 0) { parts.push(isArray ? '[]' : '{}'); return; }
    parts.push(isArray ? '[' : '{');
    stack.push({ isArray, entries, next: 0, depth });
  };
  open(value, 0);
  while (stack.length) {
    const frame = stack[stack.length - 1];
    if (frame.next === frame.entries.length) {
      stack.pop();
      parts.push(pad(frame.depth) + (frame.isArray ? ']' : '}'));
      continue;
    }
    const [key, item] = frame.entries[frame.next];
    parts.push((frame.next > 0 ? ',' : '') + pad(frame.depth + 1) + (frame.isArray ? '' : JSON.stringify(key) + colon));
    frame.next += 1;
    // Arrays write undefined as null, as JSON.stringify does.
    open(item === undefined ? null : item, frame.depth + 1);
  }
  return parts.join('');
}

module.exports = { stringifyDeep };

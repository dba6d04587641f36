'use strict';
// A minimal event emitter usable in the browser and in Node (no `events` module).
function createEmitter() {
  const listeners = new Map();
  return {
    on(event, fn) {
      if (!listeners.has(event)) listeners.set(event, new Set());
      listeners.get(event).add(fn);
      return () => listeners.get(event).delete(fn);
    },
    emit(event, payload) {
      for (const fn of Array.from(listeners.get(event) || [])) fn(payload);
    },
  };
}
module.exports = { createEmitter };

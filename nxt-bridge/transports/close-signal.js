'use strict';
// "This transport has closed", said once to every listener, whichever way the closing came.
function createCloseSignal() {
  const listeners = [];
  let closed = false;
  return {
    onClose: (fn) => listeners.push(fn),
    notify(why) {
      if (closed) return;
      closed = true;
      listeners.forEach((fn) => fn(why));
    },
    get closed() { return closed; },
  };
}
module.exports = { createCloseSignal };

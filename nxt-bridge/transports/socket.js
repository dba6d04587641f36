'use strict';
// A transport over a WebSocket (the browser's, or `ws` in Node) whose far end pipes bytes to a
// brick: how the app's renderer reaches a serial port through the Node web host
// (nxt-bridge/socket-bridge-node.js is that far end). Pure: no Node built-ins.
const { createCloseSignal } = require('./close-signal');

/**
 * Waits for the bridge's status line, then resolves with a transport for createLink.
 * @param {WebSocket} socket a WebSocket to the bridge, open or opening
 */
function openSocketTransport(socket) {
  return new Promise((resolve, reject) => {
    let transport = null;
    const fail = (message) => {
      const err = new Error(`NXT bridge: ${message}`);
      err.userFacing = true;
      reject(err);
    };
    socket.binaryType = 'arraybuffer';
    socket.onmessage = (event) => {
      if (typeof event.data !== 'string' || transport) return;
      let status;
      try {
        status = JSON.parse(event.data);
      } catch {
        fail(`unreadable status line ${JSON.stringify(String(event.data).slice(0, 80))}`);
        return;
      }
      if (status.error) fail(status.error);
      else {
        transport = createSocketTransport(socket);
        resolve(transport);
      }
    };
    socket.onclose = (event) => { if (!transport) fail((event && event.reason) || 'closed before connecting'); };
    socket.onerror = () => { if (!transport) fail('cannot reach the bridge'); };
  });
}

/** @param {WebSocket} socket an open WebSocket past the status line (binary messages are raw bytes) */
function createSocketTransport(socket) {
  socket.binaryType = 'arraybuffer';
  const dataListeners = [];
  const signal = createCloseSignal();
  const notifyClosed = signal.notify;
  socket.onmessage = (event) => {
    const d = event.data;
    if (typeof d === 'string') return; // text frames are the bridge's status lines, not brick bytes
    const bytes = d instanceof ArrayBuffer ? new Uint8Array(d) : new Uint8Array(d.buffer, d.byteOffset, d.byteLength);
    dataListeners.forEach((fn) => fn(bytes));
  };
  socket.onclose = (event) => notifyClosed(event && event.reason ? event.reason : 'the bridge closed the connection');
  socket.onerror = () => notifyClosed('the connection to the bridge failed');
  return {
    write(bytes) {
      socket.send(bytes);
    },
    onData: (fn) => dataListeners.push(fn),
    onClose: signal.onClose,
    close() {
      notifyClosed('closed');
      socket.close();
    },
  };
}

module.exports = { openSocketTransport, createSocketTransport };

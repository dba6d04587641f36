'use strict';
// The renderer's one door to the host: call(method, params) and on(event, fn).
// In Electron the preload script provides window.evobotHost; in a browser the web host
// offers the same handler table over a WebSocket at /host.
const { createEmitter } = require('../../nxt-bridge/emitter');

class HostCallError extends Error {
  constructor({ message, code }) {
    super(message);
    this.name = 'HostCallError';
    this.code = code;
    this.userFacing = true;
  }
}

/** A host over a WebSocket-like object (open/message/close events, send()). */
function createSocketHost(openSocket) {
  const hub = createEmitter();
  const pending = new Map();
  let nextId = 1;
  let socket = null;
  let ready = null;

  function fail(message) {
    for (const { reject } of pending.values()) reject(new HostCallError({ message, code: 'disconnected' }));
    pending.clear();
  }

  function connect() {
    if (ready) return ready;
    ready = new Promise((resolve, reject) => {
      socket = openSocket();
      socket.addEventListener('open', () => resolve(socket));
      socket.addEventListener('message', (e) => {
        let msg;
        try {
          msg = JSON.parse(e.data);
        } catch {
          return;
        }
        if (msg.event) {
          hub.emit(msg.event, msg.data);
          return;
        }
        const call = pending.get(msg.id);
        if (!call) return;
        pending.delete(msg.id);
        if (msg.error) call.reject(new HostCallError(msg.error));
        else call.resolve(msg.result);
      });
      socket.addEventListener('close', () => {
        ready = null;
        fail('The connection to Evobot Studio\'s host was lost. Is `npm run web` still running?');
        hub.emit('disconnected');
        reject(new HostCallError({ message: 'Could not connect to the Evobot Studio host.', code: 'disconnected' }));
      });
    });
    return ready;
  }

  return {
    async call(method, params = {}) {
      const open = await connect();
      const id = nextId++;
      return new Promise((resolve, reject) => {
        pending.set(id, { resolve, reject });
        open.send(JSON.stringify({ id, method, params }));
      });
    },
    on: hub.on,
  };
}

/** A host over the preload bridge (Electron): errors arrive as {error} payloads. */
function createBridgeHost(bridge) {
  const hub = createEmitter();
  bridge.onEvent((msg) => hub.emit(msg.event, msg.data));
  return {
    async call(method, params = {}) {
      const reply = await bridge.call(method, params);
      if (reply && reply.error) throw new HostCallError(reply.error);
      return reply.result;
    },
    on: hub.on,
  };
}

function createHostClient(win = window) {
  if (win.evobotHost) return createBridgeHost(win.evobotHost);
  const url = `${win.location.protocol === 'https:' ? 'wss' : 'ws'}://${win.location.host}/host`;
  return createSocketHost(() => new win.WebSocket(url));
}

module.exports = { createHostClient, createSocketHost, createBridgeHost, HostCallError };

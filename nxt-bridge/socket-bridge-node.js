'use strict';
// The Node end of transports/socket.js: pipes one WebSocket (`ws`) to a brick's serial port, so the
// renderer can run the whole bridge itself. The first text message from us is a JSON status line:
// {"connected": path} or {"error": message}; after that, binary messages are raw bytes both ways.
const { openSerialTransport } = require('./transports/serial-node');
const { findBrickPath } = require('./connect-node');

/**
 * @param {import('ws').WebSocket} ws
 * @param {{port?: string, name?: string}} target
 */
async function pipeSocketToBrick(ws, target) {
  let transport;
  try {
    const path = target.port || (await findBrickPath(target.name));
    transport = await openSerialTransport(path);
    ws.send(JSON.stringify({ connected: path }));
  } catch (err) {
    ws.send(JSON.stringify({ error: err.message }));
    ws.close(1011, err.message.slice(0, 120));
    return;
  }
  transport.onData((bytes) => { if (ws.readyState === ws.OPEN) ws.send(bytes); });
  transport.onClose((why) => { if (ws.readyState === ws.OPEN) ws.close(1011, String(why).slice(0, 120)); });
  ws.on('message', (data, isBinary) => { if (isBinary) transport.write(new Uint8Array(data)).catch(() => {}); });
  ws.on('close', () => transport.close());
}

module.exports = { pipeSocketToBrick };

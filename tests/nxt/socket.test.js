'use strict';
// The renderer's way to a brick: a WebSocket to the Node host, piped to the serial device.
const { haveSocat: socatInstalled } = require('./support/socat');
const { WebSocketServer, WebSocket } = require('ws');
const { startPtyEmulator } = require('../../nxt-bridge/emulator/pty-host-node');
const { pipeSocketToBrick } = require('../../nxt-bridge/socket-bridge-node');
const { openSocketTransport } = require('../../nxt-bridge/transports/socket');
const { createLink } = require('../../nxt-bridge/link');

jest.setTimeout(30000);
const haveSocat = socatInstalled();
// pty.test.js fails loudly in CI when socat is missing; here the pty is only a means.
const withPty = haveSocat ? describe : describe.skip;

withPty('WebSocket bridge', () => {
  let emulator;
  let server;
  let url;
  beforeAll(async () => {
    emulator = await startPtyEmulator({ firmwareOptions: { name: 'WEB' } });
    server = new WebSocketServer({ host: '127.0.0.1', port: 0 });
    await new Promise((r) => server.on('listening', r));
    url = `ws://127.0.0.1:${server.address().port}`;
    server.on('connection', (ws, req) => {
      const port = new URL(req.url, url).searchParams.get('port');
      pipeSocketToBrick(ws, { port });
    });
  });
  afterAll(async () => {
    await new Promise((r) => server.close(r));
    await emulator.stop();
  });

  test('a link over the socket talks to the brick behind the serial port', async () => {
    const transport = await openSocketTransport(new WebSocket(`${url}/?port=${encodeURIComponent(emulator.path)}`));
    const link = createLink(transport, { sendSpacingMs: 0 });
    expect((await link.call('getDeviceInfo')).name).toBe('WEB');
    expect(await link.call('getBatteryLevel')).toEqual({ millivolts: 7800 });
    await link.close();
  });

  test('a port that cannot be opened is a clear error', async () => {
    await expect(openSocketTransport(new WebSocket(`${url}/?port=/nonexistent/tty`)))
      .rejects.toThrow(/NXT bridge: cannot open serial port \/nonexistent\/tty/);
  });
});

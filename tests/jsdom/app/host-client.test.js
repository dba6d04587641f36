'use strict';
const { createSocketHost, createBridgeHost } = require('../../../app/renderer/host-client');

/** A WebSocket double: records sends, lets the test play the server. */
function fakeSocket() {
  const listeners = {};
  const socket = {
    sent: [],
    addEventListener: (type, fn) => { (listeners[type] = listeners[type] || []).push(fn); },
    send: (text) => socket.sent.push(JSON.parse(text)),
    emit: (type, event = {}) => (listeners[type] || []).forEach((fn) => fn(event)),
  };
  return socket;
}

describe('host client', () => {
  test('matches replies to calls by id and turns errors into user-facing errors', async () => {
    const socket = fakeSocket();
    const host = createSocketHost(() => socket);
    const first = host.call('projects.list');
    const second = host.call('projects.read', { name: 'x.evobot' });
    socket.emit('open');
    await Promise.resolve();
    await Promise.resolve();
    expect(socket.sent.map((m) => m.method)).toEqual(['projects.list', 'projects.read']);
    const [a, b] = socket.sent;
    socket.emit('message', { data: JSON.stringify({ id: b.id, error: { message: 'nope', code: 'not-found' } }) });
    socket.emit('message', { data: JSON.stringify({ id: a.id, result: [] }) });
    await expect(first).resolves.toEqual([]);
    await expect(second).rejects.toMatchObject({ message: 'nope', code: 'not-found', userFacing: true });
  });

  test('a lost connection fails the waiting calls and tells the page', async () => {
    const socket = fakeSocket();
    const host = createSocketHost(() => socket);
    const lost = jest.fn();
    host.on('disconnected', lost);
    const call = host.call('app.info');
    socket.emit('open');
    await Promise.resolve();
    socket.emit('close');
    await expect(call).rejects.toMatchObject({ code: 'disconnected' });
    expect(lost).toHaveBeenCalled();
  });

  test('passes events to listeners', async () => {
    const socket = fakeSocket();
    const host = createSocketHost(() => socket);
    const seen = [];
    host.on('menu', (command) => seen.push(command));
    host.call('app.info');
    socket.emit('message', { data: JSON.stringify({ event: 'menu', data: 'save' }) });
    expect(seen).toEqual(['save']);
  });

  test('the Electron bridge unwraps {result} and {error}', async () => {
    const replies = { ok: { result: 42 }, bad: { error: { message: 'refused', code: 'forbidden' } } };
    let onEvent;
    const host = createBridgeHost({ call: async (method) => replies[method], onEvent: (fn) => { onEvent = fn; } });
    await expect(host.call('ok')).resolves.toBe(42);
    await expect(host.call('bad')).rejects.toMatchObject({ message: 'refused', code: 'forbidden' });
    const seen = jest.fn();
    host.on('menu', seen);
    onEvent({ event: 'menu', data: 'open' });
    expect(seen).toHaveBeenCalledWith('open');
  });
});
